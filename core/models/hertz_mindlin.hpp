#pragma once
// Hertz-Mindlin no-slip contact, as EDEM and LIGGGHTS define it
// (EDEM "Hertz-Mindlin (no slip)"; LIGGGHTS normal_model_hertz.h +
// tangential_model_history.h; damping after Tsuji, Tanaka & Ishida 1992):
//
//   1/E* = (1-nu_i^2)/E_i + (1-nu_j^2)/E_j      1/G* = 2(2-nu_i)(1+nu_i)/E_i + 2(2-nu_j)(1+nu_j)/E_j
//   1/R* = 1/R_i + 1/R_j                         1/m* = 1/m_i + 1/m_j      (wall: R* = R_i, m* = m_i)
//   beta = ln e / sqrt(ln^2 e + pi^2)
//   F_n  = 4/3 E* sqrt(R*) delta^{3/2}  - gamma_n v_n,   S_n = 2 E* sqrt(R* delta)
//   gamma_n = -2 sqrt(5/6) beta sqrt(S_n m*)
//   s   += v_t dt, projected on the tangent plane;  S_t = 8 G* sqrt(R* delta)
//   F_t  = -S_t s - gamma_t v_t,  gamma_t = -2 sqrt(5/6) beta sqrt(S_t m*)
//   if S_t |s| > mu |F_n|: F_t = -mu |F_n| s/|s|, s = -F_t/S_t (sliding, no damping)
#include <cmath>

#include "../material.hpp"
#include "../types.hpp"

namespace ricecal::core::models {

// Pair constants mixed once per pair of spheres (or sphere and wall).
struct HertzMindlinPair {
  double e_star = 0.0;    // E* [Pa]
  double g_star = 0.0;    // G* [Pa]
  double r_star = 0.0;    // R* [m]
  double m_star = 0.0;    // m* [kg]
  double beta = 0.0;      // from the restitution coefficient, <= 0
  double friction = 0.0;  // mu_s
  double damping_ratio_t = 0.0;  // gamma_t / gamma_n = sqrt(S_t / S_n) = 2 sqrt(G*/E*) (saves a sqrt per contact)
};

// Mixes the constants; pass radius_j = mass_j = 0 for a wall.
HertzMindlinPair mix_hertz_mindlin(const Material& mi, const Material& mj, double radius_i, double radius_j,
                                   double mass_i, double mass_j, const PairProperties& pair);

// The outcome of one contact evaluation. Forces act on i; j gets the opposite.
struct HertzMindlinForce {
  Vec3 normal_force = Vec3::Zero();      // (F_el - gamma_n v_n) n
  Vec3 tangential_force = Vec3::Zero();
  double elastic_normal_force = 0.0;     // F_el = 4/3 E* sqrt(R*) delta^{3/2} (used by rolling laws)
  double tangential_stiffness = 0.0;     // S_t (used by epsd)
  double elastic_energy = 0.0;           // 8/15 E* sqrt(R*) delta^{5/2} + |F_t,spring|^2 / (2 S_t)
  double dissipated_power = 0.0;         // >= 0: damping and sliding
};

// n: unit normal from j to i; delta > 0: overlap; v_rel: velocity of i relative
// to j at the contact point over the step (x(t+dt) - x(t) = v_rel dt: it
// increments the spring); v_damp: the same at the end of the step (predicted),
// used by the dashpots -- a half-step velocity there makes the restitution
// coefficient first-order in dt (6 % low at e = 0.1 with dt = 0.1 Rayleigh).
// shear: the tangential spring (history), updated.
[[gnu::always_inline]] inline HertzMindlinForce hertz_mindlin(const HertzMindlinPair& p, double delta, const Vec3& n, const Vec3& v_rel,
                                       const Vec3& v_damp, double dt, Vec3& shear) {
  constexpr double kDampingFactor = -1.8257418583505538;  // -2 sqrt(5/6)
  HertzMindlinForce out;
  const double sqrt_rd = std::sqrt(p.r_star * delta);
  const double s_n = 2.0 * p.e_star * sqrt_rd;
  const double s_t = 8.0 * p.g_star * sqrt_rd;
  const double gamma_n = kDampingFactor * p.beta * std::sqrt(s_n * p.m_star);
  const double gamma_t = gamma_n * p.damping_ratio_t;  // = -2 sqrt(5/6) beta sqrt(S_t m*)

  const double v_n = v_damp.dot(n);          // > 0: separating
  const Vec3 v_t_damp = v_damp - v_n * n;
  const Vec3 v_t = v_rel - v_rel.dot(n) * n;
  out.elastic_normal_force = (2.0 / 3.0) * s_n * delta;  // = 4/3 E* sqrt(R*) delta^{3/2}
  const double f_n = out.elastic_normal_force - gamma_n * v_n;
  out.normal_force = f_n * n;
  out.tangential_stiffness = s_t;

  shear += v_t * dt;
  shear -= shear.dot(n) * n;                 // keep the spring in the tangent plane (LIGGGHTS)
  Vec3 f_t = -s_t * shear;
  const double f_t_spring2 = f_t.squaredNorm();
  const double f_t_max = p.friction * std::abs(f_n);
  double power = gamma_n * v_n * v_n;
  if (f_t_spring2 > f_t_max * f_t_max) {     // Coulomb limit (squared: no sqrt while sticking): slide, spring shortened to the limit
    const double f_t_spring = std::sqrt(f_t_spring2);
    f_t = f_t_spring > 0.0 ? Vec3(f_t * (f_t_max / f_t_spring)) : Vec3::Zero();
    shear = s_t > 0.0 ? Vec3(-f_t / s_t) : Vec3::Zero();
    power += -f_t.dot(v_t);
    out.tangential_force = f_t;
  } else {
    power += gamma_t * v_t_damp.squaredNorm();
    out.tangential_force = f_t - gamma_t * v_t_damp;
  }
  out.elastic_energy = 0.4 * out.elastic_normal_force * delta +
                       (s_t > 0.0 ? 0.5 * s_t * shear.squaredNorm() : 0.0);
  out.dissipated_power = power;
  return out;
}

}  // namespace ricecal::core::models
