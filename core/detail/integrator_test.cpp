// The free rotation of a rigid body (NO_SQUISH, integrator.cpp) against a
// reference written here from the paper's sub-rotations with std::sin,
// std::cos and Eigen::AngleAxisd, and against Euler's equations: a
// symmetric top's body-frame momentum precesses at L3 (1/I3 - 1/I1).
#include <catch2/catch.hpp>
#include <algorithm>
#include <cmath>
#include <cstring>
#include <numbers>
#include <vector>

#include "../scene.hpp"
#include "../simulation.hpp"
#include "rotation_packed.hpp"
#include "state.hpp"

using namespace ricecal::core;

namespace {

// Miller et al. 2002 (J. Chem. Phys. 116, 8649) eq. 20: the body turns by
// phi = pi_k tau / I_k about e_k and its body-frame momentum by -phi.
void reference_rotation(int k, double tau, Quat& q, Vec3& pi, const Vec3& inertia) {
  const double phi = pi[k] * tau / inertia[k];
  const int a = (k + 1) % 3, b = (k + 2) % 3;
  const double pa = pi[a], pb = pi[b];
  pi[a] = std::cos(phi) * pa + std::sin(phi) * pb;
  pi[b] = -std::sin(phi) * pa + std::cos(phi) * pb;
  q = q * Quat(Eigen::AngleAxisd(phi, Vec3::Unit(k)));
}
void reference_step(Quat& q, Vec3& pi, const Vec3& inertia, double dt) {
  for (auto [k, tau] : {std::pair{2, 0.5 * dt}, {1, 0.5 * dt}, {0, dt}, {1, 0.5 * dt}, {2, 0.5 * dt}})
    reference_rotation(k, tau, q, pi, inertia);
  q.normalize();
}

double energy(const Vec3& pi, const Vec3& inertia) { return 0.5 * pi.cwiseProduct(pi).cwiseQuotient(inertia).sum(); }

}  // namespace

TEST_CASE("One free-rotation step equals the AngleAxis reference to round-off at small and large angles",
          "[core]") {
  const Vec3 inertia(2e-9, 3e-9, 5e-9);
  const Quat q0 = Quat(Eigen::AngleAxisd(0.7, Vec3(1, 2, 3).normalized())).normalized();
  // step angles pi_k dt / I_k from 1e-7 rad (a DEM step) to 0.3 rad (the libm branch)
  for (double dt : {1e-10, 1e-7, 1e-5, 3e-4}) {
    Quat q = q0, q_ref = q0;
    Vec3 pi = Vec3(0.3e-6, 1.1e-6, -0.5e-6), pi_ref = pi;
    detail::rotate_free_rigid_body(q, pi, inertia, dt);
    reference_step(q_ref, pi_ref, inertia, dt);
    INFO("dt = " << dt << ": largest angle " << pi.cwiseQuotient(inertia).cwiseAbs().maxCoeff() * dt << " rad");
    CHECK((q.coeffs() - q_ref.coeffs()).cwiseAbs().maxCoeff() < 1e-15);
    CHECK((pi - pi_ref).norm() < 1e-15 * pi_ref.norm());
  }
}

TEST_CASE("A free symmetric top keeps |L| and its energy and precesses at L3 (1/I3 - 1/I1) in the body frame",
          "[core]") {
  const double i1 = 2e-9, i3 = 5e-9;
  const Vec3 inertia(i1, i1, i3);
  for (double dt : {2e-5, 2e-4}) {  // 0.005 to 0.1 rad per sub-rotation: series and libm branches
    Quat q = Quat::Identity();
    Vec3 pi(0.4e-6, 0.0, 1.0e-6);
    const Vec3 l0 = q * pi;
    const double e0 = energy(pi, inertia);
    const double rate = pi[2] * (1.0 / i3 - 1.0 / i1);  // Euler: d(pi1 + i pi2)/dt = -i rate (pi1 + i pi2)
    const int steps = 20000;
    double l_err = 0.0, e_err = 0.0;
    for (int k = 0; k < steps; ++k) {
      detail::rotate_free_rigid_body(q, pi, inertia, dt);
      l_err = std::max(l_err, (q * pi - l0).norm() / l0.norm());
      e_err = std::max(e_err, std::abs(energy(pi, inertia) / e0 - 1.0));
    }
    const double turned = std::remainder(std::atan2(pi[1], pi[0]) + rate * steps * dt, 2.0 * std::numbers::pi);
    INFO("dt = " << dt << ": |L| drift " << l_err << ", energy " << e_err << ", phase error " << turned << " rad of "
                 << std::abs(rate) * steps * dt);
    CHECK(l_err < 1e-12);  // each sub-rotation is exact: only round-off accumulates
    // the splitting's errors are O(dt^2) and bounded (measured 7e-6 / 7e-4 in energy, 4e-6 / 4e-4 in phase)
    const double order = (dt / 2e-5) * (dt / 2e-5);
    CHECK(e_err < 2e-5 * order);
    CHECK(std::abs(turned) < 1e-5 * order * std::abs(rate) * steps * dt);
  }
}

TEST_CASE("Four clumps' free rotations side by side give bit for bit what one clump at a time gives", "[core]") {
  // rotation_packed.hpp, lane by lane against rotate_free_rigid_body (the normalisation is the caller's,
  // as in integrator.cpp); angles from a DEM step's to the libm branch's, mixed in one pack, 1 to 4 lanes.
  detail::ClumpStore cl;
  const std::vector<Vec3> inertia{{2e-9, 3e-9, 5e-9}, {1e-12, 4e-12, 4e-12}, {7e-10, 7e-10, 9e-10}, {3e-8, 1e-8, 2e-8}};
  const std::vector<Vec3> pi0{{0.3e-6, 1.1e-6, -0.5e-6}, {2e-12, -1e-12, 3e-12}, {-4e-9, 1e-9, 6e-9},
                              {1e-5, -2e-5, 4e-6}};
  for (int k = 0; k < 4; ++k) {
    cl.q.push_back(Quat(Eigen::AngleAxisd(0.4 + k, Vec3(1, 2 - k, 3).normalized())));
    cl.inertia.push_back(inertia[k]);
  }
  for (double dt : {1e-7, 1e-5, 3e-4})
    for (int count = 1; count <= 4; ++count) {
      const int list[4] = {3, 0, 2, 1};
      std::vector<Quat> q_one;
      std::vector<Vec3> pi_one, pi(count);
      for (int m = 0; m < count; ++m) {
        Quat q = cl.q[list[m]];
        Vec3 p = pi0[list[m]];
        detail::rotate_free_rigid_body(q, p, cl.inertia[list[m]], dt);
        q_one.push_back(q), pi_one.push_back(p);
        pi[m] = pi0[list[m]];
      }
      detail::ClumpStore packed = cl;
      detail::rotate_four_clumps(packed, list, count, pi.data(), dt);
      for (int m = 0; m < count; ++m) {
        packed.q[list[m]].normalize();
        INFO("dt " << dt << ", lane " << m << " of " << count << ", angle "
                   << pi0[list[m]].cwiseQuotient(cl.inertia[list[m]]).cwiseAbs().maxCoeff() * dt << " rad");
        CHECK(std::memcmp(packed.q[list[m]].coeffs().data(), q_one[m].coeffs().data(), 4 * sizeof(double)) == 0);
        CHECK(std::memcmp(pi[m].data(), pi_one[m].data(), 3 * sizeof(double)) == 0);
      }
      for (int k = 0; k < 4; ++k)  // clumps not in the list are left alone
        if (std::find(list, list + count, k) == list + count) CHECK(packed.q[k].coeffs() == cl.q[k].coeffs());
    }
}

namespace {
// Tumbling three-sphere clumps colliding in a box (one of them fixed), spins up to a few 1e4 rad/s so that some
// step angles take the libm branch; every clump's pose and momentum after the run.
std::vector<double> run_tumbling_clumps(bool packed) {
  Scene scene;
  const MaterialId m = scene.add_material({"grain", 1e7, 0.3, 1200});
  scene.set_pair(m, m, {.restitution = 0.5, .friction = 0.4});
  const double r = 1e-3;
  const ClumpTemplate rod = make_clump_template({{{-r, 0, 0}, r}, {{0, 0, 0}, 0.8 * r}, {{1.2 * r, 0.3 * r, 0}, r}}, 1200);
  int n = 0;
  for (int ix = 0; ix < 5; ++ix)
    for (int iy = 0; iy < 4; ++iy)
      for (int iz = 0; iz < 2; ++iz, ++n) {
        const Vec3 x(5 * r * ix, 5 * r * iy, 3 * r + 5 * r * iz);
        const Quat q(Eigen::AngleAxisd(0.37 * n, Vec3(1, 0.5 * iy, 0.2 * iz + 0.1).normalized()));
        const Vec3 v(0.3 * (iy - 1.5), -0.2 * (ix - 2), -0.4), w(400.0 * (iz + 1) * (ix - 2), -300.0 * iy, 3e4 * (n % 7 == 0));
        if (n == 11)
          scene.add_fixed_clump(rod, x, q, m);
        else
          scene.add_clump(rod, x, q, m, v, w);
      }
  scene.add_wall({.name = "floor", .shape = Plane{.point = {0, 0, 0}, .normal = {0, 0, 1}}, .material = m});
  Simulation sim(std::move(scene), {.time_step_s = 2e-6, .threads = 1, .packed_rotations = packed});
  sim.run_steps(4000);
  std::vector<double> out;
  for (int c = 0; c < sim.clump_count(); ++c) {
    const Quat q = sim.clump_orientation(c);
    out.insert(out.end(), q.coeffs().data(), q.coeffs().data() + 4);
    for (const Vec3& v : {sim.clump_position(c), sim.clump_velocity(c), sim.clump_angular_momentum(c)})
      out.insert(out.end(), v.data(), v.data() + 3);
  }
  return out;
}
}  // namespace

TEST_CASE("Clump rotations four at a time (AVX2) give bit-identical runs to one at a time", "[core]") {
  // 39 free clumps: a chunk of 32 and one of 7 (a partial pack). Without AVX2 both runs take the one-at-a-time path.
  const auto packed = run_tumbling_clumps(true);
  const auto single = run_tumbling_clumps(false);
  REQUIRE(packed.size() == single.size());
  std::size_t first = 0;
  while (first < packed.size() && std::memcmp(&packed[first], &single[first], sizeof(double)) == 0) ++first;
  INFO("first difference at " << first << " of " << packed.size());
  CHECK(std::memcmp(packed.data(), single.data(), packed.size() * sizeof(double)) == 0);
}
