#pragma once
// Rolling resistance "epsd": elastic-plastic spring-dashpot (Ai, Chen, Rotter
// & Ooi 2011, "Assessment of rolling resistance models in DEM", Powder Tech.
// 206, 269, eqs. 13-19; LIGGGHTS rolling_model_epsd / epsd2):
//
//   k_r   = S_t R*^2                              (Iwashita & Oda 1998)
//   M_k  += -k_r omega_r,t dt                     (omega_r,t: omega_i - omega_j without its normal part)
//   |M_k| <= M_max = mu_r R* F_el                 (spring scaled back to the plastic limit)
//   M_d   = -eta_r 2 sqrt(I_r k_r) omega_r,t      only while |M_k| < M_max (Ai et al. f = 0 when mobilised)
//   torque on i: M_k + M_d,  on j: the opposite
//
// I_r: 1/I_r = 1/(I_i + m_i r_i^2) + 1/(I_j + m_j r_j^2) (Ai et al. eq. 18).
// eta_r = 0 gives LIGGGHTS epsd2 (no viscous rolling damping).
#include <cmath>

#include "../types.hpp"
#include "rolling_cdt.hpp"

namespace ricecal::core::models {

inline RollingTorque rolling_epsd(double mu_r, double r_star, double elastic_normal_force, double tangential_stiffness,
                                  double rolling_inertia, double eta_r, const Vec3& n, const Vec3& omega_rel, double dt,
                                  Vec3& spring_moment) {
  RollingTorque out;
  const Vec3 w_t = omega_rel - omega_rel.dot(n) * n;
  const double k_r = tangential_stiffness * r_star * r_star;
  spring_moment -= spring_moment.dot(n) * n;  // keep the spring in the tangent plane
  const Vec3 before = spring_moment;
  spring_moment -= k_r * dt * w_t;
  const double m_max = mu_r * r_star * elastic_normal_force;
  const double m_k = spring_moment.norm();
  if (m_k >= m_max) {
    if (m_k > 0.0) spring_moment *= m_max / m_k;
    out.torque_on_i = spring_moment;
    // plastic rolling: the work of the capped spring is lost
    out.dissipated_power = -spring_moment.dot(w_t) - (spring_moment.squaredNorm() - before.squaredNorm()) /
                                                         (2.0 * k_r * dt > 0.0 ? 2.0 * k_r * dt : 1.0);
  } else {
    const double c_r = eta_r * 2.0 * std::sqrt(rolling_inertia * k_r);
    out.torque_on_i = spring_moment - c_r * w_t;
    out.dissipated_power = c_r * w_t.squaredNorm();
  }
  return out;
}

}  // namespace ricecal::core::models
