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
#include "lanes.hpp"

namespace ricecal::core::models {

// Pair constants mixed once per pair of spheres (or sphere and wall); R is
// double for one contact or Pack for four (lanes.hpp).
template <class R>
struct HertzMindlinPairOf {
  R e_star = 0.0;           // E* [Pa]
  R g_star = 0.0;           // G* [Pa]
  R r_star = 0.0;           // R* [m]
  R m_star = 0.0;           // m* [kg]
  R beta = 0.0;             // from the restitution coefficient, <= 0
  R friction = 0.0;         // mu_s
  R damping_ratio_t = 0.0;  // gamma_t / gamma_n = sqrt(S_t / S_n) = 2 sqrt(G*/E*) (saves a sqrt per contact)
};
using HertzMindlinPair = HertzMindlinPairOf<double>;

// Mixes the constants; pass radius_j = mass_j = 0 for a wall.
HertzMindlinPair mix_hertz_mindlin(const Material& mi, const Material& mj, double radius_i, double radius_j,
                                   double mass_i, double mass_j, const PairProperties& pair);

// The outcome of one contact evaluation. Forces act on i; j gets the opposite.
template <class R>
struct HertzMindlinResult {
  V3<R> normal_force;  // (F_el - gamma_n v_n) n
  V3<R> tangential_force;
  R elastic_normal_force = 0.0;  // F_el = 4/3 E* sqrt(R*) delta^{3/2} (used by rolling laws)
  R tangential_stiffness = 0.0;  // S_t (used by epsd)
  R dissipated_power = 0.0;      // >= 0: damping and sliding
};

// The law. n: unit normal from j to i; delta > 0: overlap; v_rel: velocity of
// i relative to j at the contact point over the step (x(t+dt) - x(t) = v_rel
// dt: it increments the spring); v_damp: the same at the end of the step
// (predicted), used by the dashpots -- a half-step velocity there makes the
// restitution coefficient first-order in dt (6 % low at e = 0.1 with dt = 0.1
// Rayleigh). shear: the tangential spring (history), updated. Branch-free
// (sticking and sliding both computed, one selected) so four contacts run in
// lockstep; the elastic energy is computed from the state where it is needed.
template <class R>
[[gnu::always_inline]] inline HertzMindlinResult<R> hertz_mindlin_law(const HertzMindlinPairOf<R>& p, const R& delta,
                                                                      const V3<R>& n, const V3<R>& v_rel,
                                                                      const V3<R>& v_damp, double dt, V3<R>& shear) {
  constexpr double kDampingFactor = -1.8257418583505538;  // -2 sqrt(5/6)
  HertzMindlinResult<R> out;
  const R sqrt_rd = sqrt_of(p.r_star * delta);
  const R s_n = 2.0 * p.e_star * sqrt_rd;
  const R s_t = 8.0 * p.g_star * sqrt_rd;
  const R gamma_n = kDampingFactor * p.beta * sqrt_of(s_n * p.m_star);
  const R gamma_t = gamma_n * p.damping_ratio_t;  // = -2 sqrt(5/6) beta sqrt(S_t m*)

  const R v_n = dot(v_damp, n);  // > 0: separating
  const V3<R> v_t_damp = v_damp - v_n * n;
  const V3<R> v_t = v_rel - dot(v_rel, n) * n;
  out.elastic_normal_force = (2.0 / 3.0) * s_n * delta;  // = 4/3 E* sqrt(R*) delta^{3/2}
  const R f_n = out.elastic_normal_force - gamma_n * v_n;
  out.normal_force = f_n * n;
  out.tangential_stiffness = s_t;

  shear = shear + dt * v_t;
  shear = shear - dot(shear, n) * n;  // keep the spring in the tangent plane (LIGGGHTS)
  const V3<R> f_spring = -(s_t * shear);
  const R f_t_spring2 = dot(f_spring, f_spring);
  const R f_t_max = p.friction * abs_of(f_n);
  // Coulomb limit (squared: compared without a sqrt): sliding shortens the spring to the limit
  const auto sliding = f_t_spring2 > f_t_max * f_t_max;  // then |f_spring| > 0
  const R scale = f_t_max / sqrt_of(select(sliding, f_t_spring2, R(1.0)));
  const V3<R> f_slide = scale * f_spring;
  shear = select(sliding, scale * shear, shear);  // = -f_slide / S_t, without the division
  out.tangential_force = select(sliding, f_slide, f_spring - gamma_t * v_t_damp);
  out.dissipated_power = gamma_n * v_n * v_n + select(sliding, -dot(f_slide, v_t), gamma_t * dot(v_t_damp, v_t_damp));
  return out;
}

// One contact with Eigen vectors (walls, epsd).
struct HertzMindlinForce {
  Vec3 normal_force = Vec3::Zero();
  Vec3 tangential_force = Vec3::Zero();
  double elastic_normal_force = 0.0;
  double tangential_stiffness = 0.0;
  double dissipated_power = 0.0;
};
[[gnu::always_inline]] inline HertzMindlinForce hertz_mindlin(const HertzMindlinPair& p, double delta, const Vec3& n,
                                                              const Vec3& v_rel, const Vec3& v_damp, double dt,
                                                              Vec3& shear) {
  V3<double> spring = v3(shear);
  const auto r = hertz_mindlin_law<double>(p, delta, v3(n), v3(v_rel), v3(v_damp), dt, spring);
  shear = vec3(spring);
  return {vec3(r.normal_force), vec3(r.tangential_force), r.elastic_normal_force, r.tangential_stiffness,
          r.dissipated_power};
}

}  // namespace ricecal::core::models
