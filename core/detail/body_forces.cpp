// Body forces: the stored per-pair and per-bond results summed per sphere in
// a fixed order (user load, own pairs and walls -- summed by the contact pass
// -- then pairs naming it, then bonds),
// per clump in sphere order and per wall in entry order -- so the sums are
// the same for any thread count. Then gravity, loads and damping.
#include <cmath>

#include "parallel.hpp"
#include "state.hpp"

namespace ricecal::core::detail {

namespace {

// PFC local damping (Cundall 1987; Itasca PFC manual): each component of the
// force is reduced by alpha |F| against the velocity. Returns the power removed.
double damp(Vec3& f, const Vec3& v, double alpha) {
  double power = 0.0;
  for (int c = 0; c < 3; ++c) {
    if (v[c] == 0.0) continue;
    const double df = alpha * std::abs(f[c]) * (v[c] > 0.0 ? 1.0 : -1.0);
    f[c] -= df;
    power += df * v[c];
  }
  return power;
}

}  // namespace

void apply_body_forces(State& s, bool kick_free_spheres) {
  const double half = 0.5 * s.dt;
  auto& sp = s.sp;
  const auto& p = s.pairs;
  const auto& w = s.wc;
  const auto& b = s.bonds;
  const bool local = s.damping == models::DampingKind::local;
  const double alpha = s.opt.local_damping;
  const Vec3 g = s.opt.gravity;
  const bool has_bonds = !b.sphere_offsets.empty();

  // continues the sums of the contact pass (user load, own pairs, walls): pairs naming i, then bonds
  const int* active = sp.active.data();
  const int n_active = static_cast<int>(sp.active.size());
  // one sphere: returns its dissipated power of the step
  auto one = [&](int i) {
    Vec3 f = sp.f[i], t = sp.t[i];
    double power = sp.power[i];
    for (int e = p.rev_offsets[i]; e < p.rev_offsets[i + 1]; ++e) {  // stored at reverse slots: contiguous
      f -= p.force[e];
      t += p.torque_j[e];
    }
    if (has_bonds)
      for (int e = b.sphere_offsets[i]; e < b.sphere_offsets[i + 1]; ++e) {
        const int k = b.sphere_entry[e] / 2;
        if (b.sphere_entry[e] % 2 == 0) {
          f += b.force[k];
          t += b.torque_i[k];
        } else {
          f -= b.force[k];
          t += b.torque_j[k];
        }
      }
    if (sp.clump[i] < 0 && !sp.fixed[i]) {
      f += sp.mass[i] * g;
      if (local) power += damp(f, sp.v[i], alpha) + damp(t, sp.w[i], alpha);
    }
    sp.f[i] = f;
    sp.t[i] = t;
    if (kick_free_spheres && sp.clump[i] < 0 && !sp.fixed[i]) {  // as integrate_second_half would
      sp.v[i] += (half / sp.mass[i]) * f;
      sp.w[i] += (half * sp.inv_inertia[i]) * t;
    }
    return power;
  };
  // dissipation summed per fixed chunk of spheres, then the chunks in order: the same sum for any thread count
  constexpr int kChunk = 512;
  std::vector<double> chunk_power((n_active + kChunk - 1) / kChunk, 0.0);
  for_each_chunk(s.threads, n_active, kChunk, [&](int a0, int a1) {
    double chunk_sum = 0.0;
    for (int a = a0; a < a1; ++a) chunk_sum += one(active[a]);
    chunk_power[a0 / kChunk] = chunk_sum;
  });

  auto& cl = s.cl;
  std::vector<double> clump_power(cl.size(), 0.0);
  for_each_index(s.threads, cl.size(), [&](int c) {
    Vec3 f = cl.m[c] * g, t = Vec3::Zero();
    for (int e = cl.live_offsets[c]; e < cl.live_offsets[c + 1]; ++e) {  // the others carry no force
      const int k = cl.live_sphere[e];
      f += sp.f[k];
      t += (sp.x[k] - cl.x[c]).cross(sp.f[k]) + sp.t[k];
    }
    if (local) {
      const Mat3 rot = cl.q[c].toRotationMatrix();
      const Vec3 omega = rot * (rot.transpose() * cl.L[c]).cwiseQuotient(cl.inertia[c]);
      clump_power[c] = damp(f, cl.v[c], alpha) + damp(t, omega, alpha);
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
    hb.alpha = (gravity_torque + hb.contact_torque) / hb.inertia;
  }

  double power = 0.0;
  for (double cp : chunk_power) power += cp;
  for (double cp : clump_power) power += cp;
  s.dissipated += power * s.dt;
}

}  // namespace ricecal::core::detail
