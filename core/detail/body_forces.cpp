// Body forces: the spheres' sums finished (finish_sphere.hpp: pairs naming
// the sphere, bonds, gravity, damping, kick) where the contact pass could not,
// then per clump in sphere order and per wall in entry order -- so the sums
// are the same for any thread count -- and the step's dissipation.
#include <cmath>

#include "finish_sphere.hpp"
#include "parallel.hpp"
#include "state.hpp"

namespace ricecal::core::detail {

void apply_body_forces(State& s, bool kick_free_spheres) {
  auto& sp = s.sp;
  const auto& w = s.wc;
  const bool local = s.damping == models::DampingKind::local;
  const double alpha = s.opt.local_damping;
  const Vec3 g = s.opt.gravity;

  // the spheres the contact pass could not finish (their pairs were not all done there)
  const std::vector<int>& todo = s.all_unfinished ? sp.active : s.unfinished;
  for_each_index(s.threads, static_cast<int>(todo.size()), [&](int a) {
    const int i = todo[a];
    finish_sphere(s, i, sp.f[i], sp.t[i], sp.power[i], kick_free_spheres);
  });
  // dissipation summed per fixed chunk of sphere ids (not of the active list, which changes with the
  // neighbour rebuilds: the sum must not depend on the skin), then the chunks in order: the same sum for any
  // thread count. Spheres left out of the active list carry zero power.
  const int n_spheres = sp.size();
  constexpr int kChunk = 512;
  std::vector<double> chunk_power((n_spheres + kChunk - 1) / kChunk, 0.0);
  for_each_chunk(s.threads, n_spheres, kChunk, [&](int i0, int i1) {
    double chunk_sum = 0.0;
    for (int i = i0; i < i1; ++i) chunk_sum += sp.power[i];
    chunk_power[i0 / kChunk] = chunk_sum;
  });

  auto& cl = s.cl;
  std::vector<double> clump_power(cl.size(), 0.0);
  for_each_index(s.threads, cl.size(), [&](int c) {
    Vec3 f = cl.m[c] * g + cl.f_ext[c], t = cl.t_ext[c];
    for (int e = cl.live_offsets[c]; e < cl.live_offsets[c + 1]; ++e) {  // the others carry no force
      const int k = cl.live_sphere[e];
      f += sp.f[k];
      t += (sp.x[k] - cl.x[c]).cross(sp.f[k]) + sp.t[k];
    }
    if (local) {
      const Mat3 rot = cl.q[c].toRotationMatrix();
      const Vec3 omega = rot * (rot.transpose() * cl.L[c]).cwiseQuotient(cl.inertia[c]);
      clump_power[c] = local_damping(f, cl.v[c], alpha) + local_damping(t, omega, alpha);
    }
    cl.f[c] = f;
    cl.t[c] = t;
  });

  for (auto& wall : s.walls) wall.force.setZero(), wall.torque.setZero();
  for (int k = 0; k < w.size(); ++k) {
    if (!w.touching[k]) continue;
    auto& wall = s.walls[w.wall_part[k] / 8];
    wall.force -= w.force[k];
    wall.torque += w.wall_torque[k];
  }
  for (std::size_t h = 0; h < s.hinged.size(); ++h) {
    auto& hb = s.hinged[h];
    Vec3 torque = Vec3::Zero();
    for (WallId id : s.scene.hinged_walls()[h]) torque += s.walls[id].torque;
    hb.contact_torque = torque.dot(hb.body.axis);
    const Vec3 arm = Eigen::AngleAxisd(hb.theta, hb.body.axis) * (hb.body.centre_of_mass - hb.body.hinge_point);
    const double gravity_torque = arm.cross(hb.body.mass_kg * g).dot(hb.body.axis);
    hb.alpha = (gravity_torque + hb.contact_torque + hb.external_torque) / hb.inertia;
  }

  double power = 0.0;
  for (double cp : chunk_power) power += cp;
  for (double cp : clump_power) power += cp;
  s.dissipated += power * s.dt;
}

}  // namespace ricecal::core::detail
