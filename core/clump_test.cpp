// Rigid clumps: mass properties of a union of spheres, and the torque-free
// asymmetric top (energy and angular momentum over 1e5 steps).
#include <catch2/catch.hpp>

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <numbers>
#include <vector>

#include "clump.hpp"
#include "simulation.hpp"

using namespace ricecal::core;

namespace {}

TEST_CASE("The mass properties of one sphere are exact to 0.2 % (volume) and 0.5 % (inertia)", "[core]") {
  const double r = 1e-3, rho = 1000;
  const MassProperties mp = union_mass_properties({{{0.1, 0.2, 0.3}, r}}, rho);
  const double v = 4.0 / 3.0 * std::numbers::pi * r * r * r;
  CHECK(mp.volume_m3 == Approx(v).epsilon(0.002));
  CHECK((mp.centre_of_mass - Vec3(0.1, 0.2, 0.3)).norm() < 1e-3 * r);
  for (int k = 0; k < 3; ++k) CHECK(mp.principal_inertia[k] == Approx(0.4 * rho * v * r * r).epsilon(0.005));
}

TEST_CASE("Overlapping spheres are counted once: a two-sphere union matches the exact lens volume", "[core]") {
  const double r = 1e-3, d = 1.2e-3, rho = 1000;
  const MassProperties mp = union_mass_properties({{{0, 0, 0}, r}, {{d, 0, 0}, r}}, rho);
  const double lens = std::numbers::pi * (4 * r + d) * (2 * r - d) * (2 * r - d) / 12.0;
  const double exact = 2 * 4.0 / 3.0 * std::numbers::pi * r * r * r - lens;
  CHECK(mp.volume_m3 == Approx(exact).epsilon(0.002));
  CHECK(mp.volume_m3 < 0.95 * 2 * 4.0 / 3.0 * std::numbers::pi * r * r * r);  // clearly not double counted
  CHECK(std::abs(mp.centre_of_mass.x() - 0.5 * d) < 1e-3 * r);
}

TEST_CASE("Two separate spheres have the parallel-axis inertia within 0.5 %", "[core]") {
  const double r = 1e-3, d = 3e-3, rho = 1000;
  const MassProperties mp = union_mass_properties({{{0, 0, 0}, r}, {{d, 0, 0}, r}}, rho);
  const double m = rho * 4.0 / 3.0 * std::numbers::pi * r * r * r;
  // smallest: about the line of centres; the two others: + 2 m (d/2)^2
  CHECK(mp.principal_inertia[0] == Approx(2 * 0.4 * m * r * r).epsilon(0.005));
  CHECK(mp.principal_inertia[1] == Approx(2 * 0.4 * m * r * r + 2 * m * 0.25 * d * d).epsilon(0.005));
  CHECK(mp.principal_inertia[2] == Approx(2 * 0.4 * m * r * r + 2 * m * 0.25 * d * d).epsilon(0.005));
}

TEST_CASE("A torque-free asymmetric clump conserves energy and angular momentum to 1e-6 over 1e5 steps", "[core]") {
  Scene scene;
  const MaterialId m = scene.add_material({"grain", 1e6, 0.3, 1000});
  scene.set_pair(m, m, {});
  const ClumpTemplate shape =
      make_clump_template({{{0, 0, 0}, 1e-3}, {{2e-3, 0, 0}, 0.8e-3}, {{0, 1.5e-3, 0.3e-3}, 0.6e-3}}, 1000);
  REQUIRE(shape.principal_inertia[0] < 0.9 * shape.principal_inertia[1]);
  REQUIRE(shape.principal_inertia[1] < 0.9 * shape.principal_inertia[2]);
  // spin mostly about the intermediate axis: the body tumbles (Dzhanibekov), a hard case
  const Vec3 omega(15.0, 60.0, 15.0);
  scene.add_clump(shape, Vec3::Zero(), Quat::Identity(), m, Vec3::Zero(), omega);
  Simulation sim(std::move(scene), {.gravity = Vec3::Zero(), .time_step_s = 1e-6});
  const double e0 = sim.energies().kinetic;
  const Vec3 l0 = sim.clump_angular_momentum(0);
  const Vec3 body0 = sim.clump_orientation(0).conjugate() * l0;
  double e_err = 0.0, l_err = 0.0, body_change = 0.0;
  for (int k = 0; k < 100; ++k) {
    sim.run_steps(1000);
    const Vec3 l = sim.clump_angular_momentum(0);
    e_err = std::max(e_err, std::abs(sim.energies().kinetic / e0 - 1.0));
    l_err = std::max(l_err, (l - l0).norm() / l0.norm());
    body_change = std::max(body_change, (sim.clump_orientation(0).conjugate() * l - body0).norm() / l0.norm());
  }
  CHECK(sim.step_count() == 100000);
  CHECK(e_err < 1e-6);
  CHECK(l_err < 1e-6);
  CHECK(body_change > 0.2);  // the momentum really moved through the body frame
}

namespace {
// The grid integration as first written: every sphere tested on every cell (clump.cpp's midpoint rule).
MassProperties every_cell_every_sphere(const std::vector<ClumpSphere>& spheres, double density, int cells) {
  Vec3 lo = Vec3::Constant(1e300), hi = -lo;
  double r_min = 1e300;
  for (const auto& s : spheres) {
    lo = lo.cwiseMin(s.centre - Vec3::Constant(s.radius_m));
    hi = hi.cwiseMax(s.centre + Vec3::Constant(s.radius_m));
    r_min = std::min(r_min, s.radius_m);
  }
  const double h = 2.0 * r_min / cells;
  const Eigen::Vector3i n = ((hi - lo) / h).array().ceil().cast<int>().cwiseMax(1);
  double count = 0.0;
  Vec3 first = Vec3::Zero();
  Mat3 second = Mat3::Zero();
  for (int ix = 0; ix < n.x(); ++ix) {
    double c_slab = 0.0;
    Vec3 f_slab = Vec3::Zero();
    Mat3 s_slab = Mat3::Zero();
    for (int iy = 0; iy < n.y(); ++iy)
      for (int iz = 0; iz < n.z(); ++iz) {
        const Vec3 p(lo.x() + (ix + 0.5) * h, lo.y() + (iy + 0.5) * h, lo.z() + (iz + 0.5) * h);
        bool inside = false;
        for (const auto& s : spheres) inside = inside || (p - s.centre).squaredNorm() <= s.radius_m * s.radius_m;
        if (!inside) continue;
        c_slab += 1.0;
        f_slab += p;
        s_slab += p * p.transpose();
      }
    count += c_slab;
    first += f_slab;
    second += s_slab;
  }
  MassProperties mp;
  const double cell_volume = h * h * h;
  mp.volume_m3 = count * cell_volume;
  mp.mass_kg = density * mp.volume_m3;
  mp.centre_of_mass = first / count;
  const Mat3 cov = second / count - mp.centre_of_mass * mp.centre_of_mass.transpose() + Mat3::Identity() * (h * h / 12.0);
  const Mat3 inertia = mp.mass_kg * (cov.trace() * Mat3::Identity() - cov);
  Eigen::SelfAdjointEigenSolver<Mat3> eig(inertia);
  mp.principal_inertia = eig.eigenvalues();
  return mp;
}
}  // namespace

TEST_CASE("The mass integration gives bit for bit the sums of testing every sphere on every cell", "[core]") {
  // A stalk ring (13 spheres of 0.2 mm on a 0.8 mm circle, as the article's primary stalk), a lens, a cluster
  // of unequal overlapping spheres off the grid's axes.
  std::vector<std::vector<ClumpSphere>> shapes(3);
  for (int k = 0; k < 13; ++k) {
    const double a = 2 * 3.141592653589793 * k / 13;
    shapes[0].push_back({{8e-4 * std::cos(a), 8e-4 * std::sin(a), 1e-5 * k}, 2e-4});
  }
  shapes[1] = {{{0, 0, 0}, 1e-3}, {{1.3e-3, 0, 0}, 1e-3}};
  for (int k = 0; k < 7; ++k)
    shapes[2].push_back({{3.1e-4 * k, 1.7e-4 * (k % 3), -2.3e-4 * (k % 2)}, 2.0e-4 + 4e-5 * (k % 4)});
  for (std::size_t k = 0; k < shapes.size(); ++k)
    for (int cells : {12, 40}) {
      INFO("shape " << k << ", " << cells << " cells per diameter");
      const MassProperties a = union_mass_properties(shapes[k], 1000, {cells});
      const MassProperties b = every_cell_every_sphere(shapes[k], 1000, cells);
      CHECK(a.volume_m3 == b.volume_m3);
      CHECK(a.centre_of_mass == b.centre_of_mass);
      CHECK(a.principal_inertia == b.principal_inertia);
    }
}
