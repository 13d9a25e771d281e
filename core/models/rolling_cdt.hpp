#pragma once
// Rolling resistance "cdt": constant directional torque (EDEM type A / RVD,
// Ai et al. 2011; LIGGGHTS rolling_model_cdt.h):
//
//   omega_r = omega_i - omega_j          (wall: omega_i)
//   tau     = mu_r F_el R* omega_r / |omega_r|, then its component along n removed
//   torque on i: -tau,  on j: +tau
//
// F_el is the elastic Hertz force (LIGGGHTS uses k_n delta only). Known
// behaviour: the torque flips sign with omega_r, so a resting pile jitters.
#include "../types.hpp"
#include "lanes.hpp"

namespace ricecal::core::models {

struct RollingTorque {
  Vec3 torque_on_i = Vec3::Zero();
  double dissipated_power = 0.0;
};

// The law for one contact (double) or four (Pack); branch-free.
template <class R>
[[gnu::always_inline]] inline V3<R> rolling_cdt_law(const R& mu_r, const R& r_star, const R& elastic_normal_force,
                                                    const V3<R>& n, const V3<R>& omega_rel, R& dissipated_power) {
  const R w = sqrt_of(dot(omega_rel, omega_rel));
  const auto turning = both(w > 0.0, mu_r > 0.0);
  const R factor = select(turning, mu_r * elastic_normal_force * r_star / select(turning, w, R(1.0)), R(0.0));
  V3<R> tau = factor * omega_rel;
  tau = tau - dot(tau, n) * n;
  dissipated_power = dot(tau, omega_rel);
  return -tau;
}

inline RollingTorque rolling_cdt(double mu_r, double r_star, double elastic_normal_force, const Vec3& n,
                                 const Vec3& omega_rel) {
  RollingTorque out;
  out.torque_on_i =
      vec3(rolling_cdt_law<double>(mu_r, r_star, elastic_normal_force, v3(n), v3(omega_rel), out.dissipated_power));
  return out;
}

}  // namespace ricecal::core::models
