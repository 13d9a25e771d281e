// Worked example: build a small DEM scene in C++ and look at it in ParaView.
//
// A bonded beam of 21 spheres rests on two cylinder supports in a box; 300
// spheres and 40 three-sphere clumps rain onto it; a probe then descends into the
// pile on the beam's middle and retracts. Writes VTK frames (spheres, bonds, walls) and a CSV time
// series into the folder given as argument (default: pour_on_beam_out/).
//
//   cmake --build build/core --target core_example_pour_on_beam
//   build/core/core/core_example_pour_on_beam /tmp/pob
//   paraview /tmp/pob/pob_spheres_..vtk   (then see core/README.md, "ParaView")
#include <core/output.hpp>
#include <core/simulation.hpp>

#include <algorithm>
#include <cstdio>
#include <cstdlib>
#include <filesystem>

using namespace ricecal::core;

int main(int argc, char** argv) {
  const std::string folder = argc > 1 ? argv[1] : "pour_on_beam_out";
  // Optional: the last frame (default 55, the whole pour); the install check runs a few only.
  const int last_frame = argc > 2 ? std::clamp(std::atoi(argv[2]), 0, 55) : 55;
  std::filesystem::create_directories(folder);

  // 1. materials and the pair table (every pair that can meet)
  Scene scene;
  const MaterialId grain = scene.add_material({"grain", 5e6, 0.3, 1200});
  const MaterialId steel = scene.add_material({"steel", 2e11, 0.3, 7800});
  scene.set_pair(grain, grain, {.restitution = 0.4, .friction = 0.5, .rolling_friction = 0.05});
  scene.set_pair(grain, steel, {.restitution = 0.5, .friction = 0.3, .rolling_friction = 0.05});

  // 2. a bonded beam (bonds made by proximity between touching spheres)
  const double r = 1e-3;
  std::vector<SphereId> beam;
  for (int k = 0; k < 21; ++k) beam.push_back(scene.add_sphere({-0.02 + 2 * r * k, 0, 0.01}, r, grain));
  scene.add_bonds_by_proximity(1e-7,
                               {.normal_stiffness_pa_per_m = 2e10,
                                .shear_stiffness_pa_per_m = 1e10,
                                .critical_normal_stress_pa = 3e6,
                                .critical_shear_stress_pa = 3e6},
                               beam);

  // 3. falling spheres and clumps (a 3-sphere "grain", mass of the union)
  const ClumpTemplate rod =
      make_clump_template({{{-0.8e-3, 0, 0}, 0.7e-3}, {{0, 0, 0}, 0.8e-3}, {{0.8e-3, 0, 0}, 0.7e-3}}, 1200);
  int placed = 0;
  for (int iz = 0; iz < 10; ++iz)
    for (int iy = 0; iy < 6; ++iy)
      for (int ix = 0; ix < 6; ++ix, ++placed) {
        const Vec3 x(-0.009 + 3.6e-3 * ix, -0.009 + 3.6e-3 * iy, 0.02 + 3.6e-3 * iz);
        if (placed % 9 == 0)
          scene.add_clump(rod, x, Quat(Eigen::AngleAxisd(0.3 * placed, Vec3::UnitZ())), grain);
        else
          scene.add_sphere(x, 0.9e-3, grain, {0, 0, -0.3});
      }

  // 4. walls: a box container, two supports, a probe that waits, descends, retracts
  scene.add_wall({.name = "box",
                  .shape = Box{.centre = {0, 0, 0.03}, .half_extents_m = {0.025, 0.012, 0.03}, .inside = true},
                  .material = steel});
  for (double x : {-0.017, 0.017})
    scene.add_wall(
        {.name = "support",
         .shape = Cylinder{.base = {x, -0.012, 0.008}, .axis = {0, 1, 0}, .length_m = 0.024, .radius_m = 1e-3},
         .material = steel});
  const WallId probe = scene.add_wall(
      {.name = "probe",
       .shape = Cylinder{.base = {0, -0.012, 0.062}, .axis = {0, 1, 0}, .length_m = 0.024, .radius_m = 2e-3},
       .material = steel,
       .motion = {{{0.15, {0, 0, -0.15}}, {0.485, {0, 0, 0.15}}, {0.535, {0, 0, 0}}}}});

  // 5. run, writing a frame every 10 ms
  Simulation sim(std::move(scene), {.rolling_model = "cdt"});
  std::printf("%s\ntime step %.3g s\n", sim.time_step_estimate().brief_report().c_str(), sim.time_step());
  TimeSeriesCsv csv(folder + "/pob_series.csv", sim);
  double peak = 0.0;  // largest probe force since the last frame
  for (int frame = 0; frame <= last_frame; ++frame) {
    write_vtk(sim, folder + "/pob", frame);
    csv.record(sim);
    std::printf(
        "t = %.3f s  contacts %d  intact bonds %d  probe at z %.4f m, peak force %.3g N, beam middle z %.4f m\n",
        sim.time(), sim.contact_count(), sim.intact_bond_count(), std::get<Cylinder>(sim.wall_shape(probe)).base.z(),
        peak, sim.position(beam[10]).z());
    peak = 0.0;
    const double until = sim.time() + 0.01;
    while (sim.time() < until) {
      sim.step();
      peak = std::max(peak, sim.wall_force(probe).norm());
    }
  }
  csv.commit();  // the series is complete: only now does pob_series.csv replace an earlier one
  std::printf("%s\nwrote %s/pob_{spheres,bonds,walls}_0000..0055.vtk and pob_series.csv\n",
              sim.summary().brief_report().c_str(), folder.c_str());
  return 0;
}
