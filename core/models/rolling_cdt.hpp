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

namespace ricecal::core::models {

struct RollingTorque {
  Vec3 torque_on_i = Vec3::Zero();
  double dissipated_power = 0.0;
};

inline RollingTorque rolling_cdt(double mu_r, double r_star, double elastic_normal_force, const Vec3& n,
                                 const Vec3& omega_rel) {
  RollingTorque out;
  const double w = omega_rel.norm();
  if (w <= 0.0 || mu_r <= 0.0) return out;
  Vec3 tau = (mu_r * elastic_normal_force * r_star / w) * omega_rel;
  tau -= tau.dot(n) * n;
  out.torque_on_i = -tau;
  out.dissipated_power = tau.dot(omega_rel);
  return out;
}

}  // namespace ricecal::core::models
