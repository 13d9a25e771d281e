#pragma once
// The end of one sphere's force sum and its closing half kick. The contact
// pass has summed the user load, the sphere's own pairs and its walls into
// (f, t, power); this adds the pairs naming it (stored at its reverse slots),
// its bonds, gravity and local damping, in that fixed order, then kicks a
// free sphere by the new force (velocity Verlet's second half).
//
// It runs inside the contact pass for every sphere whose pairs have all been
// evaluated by then -- its reverse partners are lower spheres of the same
// thread's range -- while its data is still in cache, and in
// apply_body_forces for the rest (body_forces.cpp). The arithmetic is the same
// in both places, so where it ran never changes a result.
#include <cmath>

#include "state.hpp"

namespace ricecal::core::detail {

// PFC local damping (Cundall 1987; Itasca PFC manual): each component of the
// force is reduced by alpha |F| against the velocity. Returns the power removed.
inline double local_damping(Vec3& f, const Vec3& v, double alpha) {
  double power = 0.0;
  for (int c = 0; c < 3; ++c) {
    if (v[c] == 0.0) continue;
    const double df = alpha * std::abs(f[c]) * (v[c] > 0.0 ? 1.0 : -1.0);
    f[c] -= df;
    power += df * v[c];
  }
  return power;
}

// Sphere i from its partial sums (f, t, power) to its totals; kick: also the
// closing half kick of a free sphere. Writes only sphere i's entries.
[[gnu::always_inline]] inline void finish_sphere(State& s, int i, Vec3 f, Vec3 t, double power, bool kick) {
  auto& sp = s.sp;
  const auto& p = s.pairs;
  const auto& b = s.bonds;
  const Vec3* __restrict force_j = p.force.data();
  const Vec3* __restrict torque_j = p.torque_j.data();
  for (int e = p.rev_offsets[i], e_end = p.rev_offsets[i + 1]; e < e_end; ++e) {  // contiguous
    f -= force_j[e];
    t += torque_j[e];
  }
  if (!b.sphere_offsets.empty())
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
  const bool free = sp.clump[i] < 0 && !sp.fixed[i];
  if (free) {
    f += sp.mass[i] * s.opt.gravity;
    if (s.damping == models::DampingKind::local)
      power += local_damping(f, sp.v[i], s.opt.local_damping) + local_damping(t, sp.w[i], s.opt.local_damping);
  }
  sp.f[i] = f;
  sp.t[i] = t;
  sp.power[i] = power;
  if (kick && free) {
    const double half = 0.5 * s.dt;
    sp.v[i] += (half * sp.inv_mass[i]) * f;
    sp.w[i] += (half * sp.inv_inertia[i]) * t;
  }
}

}  // namespace ricecal::core::detail
