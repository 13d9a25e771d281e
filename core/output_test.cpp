// Output files: whole or absent (a temporary file renamed when complete), and no NaN in them.
#include <catch2/catch.hpp>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "error.hpp"
#include "output.hpp"
#include "simulation.hpp"

using namespace ricecal::core;
namespace fs = std::filesystem;

namespace {

struct Folder {
  fs::path path;
  explicit Folder(const std::string& name) {
    path = fs::temp_directory_path() / ("ricecal_output_test." + std::to_string(::getpid()) + "." + name);
    fs::remove_all(path);
    fs::create_directories(path);
  }
  ~Folder() {
    std::error_code ec;
    fs::remove_all(path, ec);
  }
  std::size_t files() const {
    std::size_t n = 0;
    for (const auto& e : fs::directory_iterator(path)) n += e.is_regular_file();
    return n;
  }
};

std::string text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// Two bonded spheres above a floor.
Simulation two_spheres() {
  Scene scene;
  const MaterialId m = scene.add_material({"grain", 5e6, 0.3, 1200});
  scene.set_pair(m, m, {.restitution = 0.5, .friction = 0.3});
  const SphereId a = scene.add_sphere({0, 0, 0.01}, 1e-3, m);
  const SphereId b = scene.add_sphere({2e-3, 0, 0.01}, 1e-3, m);
  scene.add_bond(a, b,
                 {.normal_stiffness_pa_per_m = 1e10,
                  .shear_stiffness_pa_per_m = 5e9,
                  .critical_normal_stress_pa = 1e7,
                  .critical_shear_stress_pa = 1e7});
  scene.add_wall({.name = "floor", .shape = Plane{.point = {0, 0, 0}, .normal = {0, 0, 1}}, .material = m});
  return Simulation(std::move(scene), {});
}

}  // namespace

TEST_CASE("A VTK frame is three complete files and no temporary one", "[core][output]") {
  Folder f("vtk");
  Simulation sim = two_spheres();
  sim.run_steps(10);
  const auto names = write_vtk(sim, (f.path / "frame").string(), 3);
  REQUIRE(names.size() == 3);
  CHECK(f.files() == 3);  // the temporaries were renamed, none is left
  const std::string spheres = text(names[0]);
  CHECK(spheres.rfind("# vtk DataFile Version 3.0\nricecal spheres t=", 0) == 0);
  CHECK(spheres.find("POINTS 2 double\n") != std::string::npos);
  CHECK(spheres.find("VECTORS force double\n") != std::string::npos);
  CHECK(text(names[1]).find("LINES 1 3\n2 0 1\n") != std::string::npos);
  CHECK(text(names[2]).find("POLYGONS 1 5\n4 0 1 3 2\n") != std::string::npos);
}

TEST_CASE("A time series becomes the file at commit(), without it the previous file stays", "[core][output]") {
  Folder f("series");
  const fs::path path = f.path / "series.csv";
  std::ofstream(path) << "the previous run's series\n";
  Simulation sim = two_spheres();
  {
    TimeSeriesCsv csv(path.string(), sim);
    for (int i = 0; i < 3; ++i) {
      sim.run_steps(5);
      csv.record(sim);
    }
    // destroyed without commit(): an interrupted run
  }
  CHECK(text(path) == "the previous run's series\n");
  CHECK(f.files() == 1);
  {
    TimeSeriesCsv csv(path.string(), sim);
    csv.record(sim);
    csv.record(sim);
    csv.commit();
  }
  const std::string series = text(path);
  CHECK(series.rfind("time_s,kinetic_j,elastic_j,gravitational_j,dissipated_j,contacts,intact_bonds,wall0_fx_n,", 0) ==
        0);
  CHECK(std::count(series.begin(), series.end(), '\n') == 3);
  CHECK(f.files() == 1);
}

TEST_CASE("A state that is not finite is refused by both writers, naming the file, and nothing is written",
          "[core][output]") {
  Folder f("nan");
  Simulation sim = two_spheres();
  const fs::path path = f.path / "series.csv";
  TimeSeriesCsv csv(path.string(), sim);
  csv.record(sim);
  // A NaN load makes the step's force and velocity NaN (the position follows on the next
  // step, where the engine's own check of the state stops the run); the writers see it first.
  sim.set_external_force(0, {std::nan(""), 0, 0});
  sim.step();
  try {
    write_vtk(sim, (f.path / "frame").string(), 0);
    FAIL("write_vtk wrote a NaN");
  } catch (const Error& e) {
    CHECK(e.id() == "core.output.403");
    CHECK(e.location() == (f.path / "frame_spheres_0000.vtk").string());
    CHECK_THAT(e.message(), Catch::StartsWith("velocity of sphere 0 is not finite"));
  }
  CHECK_THROWS_WITH(csv.record(sim), Catch::Contains("[core.output.403]") && Catch::Contains("series.csv") &&
                                         Catch::Contains("is not finite"));
  CHECK(f.files() == 1);  // the series' temporary file; no VTK file and no series.csv
  CHECK_FALSE(fs::exists(path));
}
