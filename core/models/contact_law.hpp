#pragma once
// What every contact model shares: the pair constants it is given, the result
// it returns, and the Coulomb friction with its energy books.
//
// Pair constants are a short array of numbers per pair of materials, mixed
// once at setup by the model's `mix` (indices below: three shared by every
// model, the rest the model's own), plus R* and m* of the pair (mixed per
// sphere pair at each neighbour rebuild; a wall: R* = R_i, m* = m_i). R is
// double for one contact or Pack for four (lanes.hpp).
//
// Coulomb friction (coulomb_tangential): the tangential spring s grows by
// v_t dt in the tangent plane (LIGGGHTS tangential_model_history.h), the
// trial force is the spring force -S_t s, or with the total limit the spring
// and the dashpot together, -S_t s - gamma_t v_t; when |trial| > mu F_n the
// force is mu F_n along the trial force, the dashpot is off and the spring is
// shortened to carry that force alone (s = -F_t / S_t). F_n is the normal
// force as applied: with the tensile clip it is never negative, without it
// the limit uses |F_n| (LIGGGHTS).
//
// Energy books. The spring stores E_t = S_t |s|^2 / 2 (reported as elastic).
// Over one step the bodies lose to it the work of the spring force, which the
// velocity-Verlet kicks integrate by the trapezoid rule:
//   W = (S_t,old s_old + S_t s_new) . ds / 2,    ds = v_t dt,
// so the step's dissipation is D = W - (E_t,new - E_t,old): the friction work
// that did not go into the spring, the spring energy lost when the spring is
// shortened by sliding or turned with the contact plane, and the energy that
// appears or vanishes with S_t(delta) when the overlap changes. With
// kinetic + elastic + dissipated constant up to the integrator's error.
// The dashpots add gamma |v|^2 (the normal one: (F_el - F_n) v_n, which is
// F_el v_n where the clip acts).
#include "lanes.hpp"

namespace ricecal::core::models {

// Indices of the shared pair constants.
enum SharedConstant : int {
  kFriction = 0,     // mu_s
  kNormalFloor = 1,  // lower bound of the applied normal force: 0 (clip tensile force) or -infinity
  kTotalLimit = 2,   // 1: the Coulomb limit caps spring + dashpot, 0: the spring alone (LIGGGHTS)
  kFirstOwnConstant = 3
};
constexpr int kMaxPairConstants = 8;

template <class R>
struct PairConstantsOf {
  R c[kMaxPairConstants] = {};
  R r_star = 0.0;  // R* [m]
  R m_star = 0.0;  // m* [kg] (0 stands for infinite: a fixed partner)
};
using PairConstants = PairConstantsOf<double>;

// The outcome of one contact evaluation. Forces act on i; j gets the opposite.
template <class R>
struct ContactResult {
  V3<R> normal_force;
  V3<R> tangential_force;
  R elastic_normal_force = 0.0;  // F_el (used by rolling laws)
  R tangential_stiffness = 0.0;  // S_t (used by epsd)
  R dissipated_power = 0.0;      // damping, sliding and the spring books, per unit time
};

// The tangential force of a contact and its dissipated power (see above).
// s_t, s_t_old: tangential stiffness now and at the previous step; gamma_t:
// dashpot; f_n: applied normal force; v_t: tangential velocity over the step
// (increments the spring), v_td: at the end of the step (the dashpot's).
template <class R>
[[gnu::always_inline]] inline V3<R> coulomb_tangential(const PairConstantsOf<R>& p, const R& f_n, const R& s_t,
                                                       const R& s_t_old, const R& gamma_t, const V3<R>& n,
                                                       const V3<R>& v_t, const V3<R>& v_td, double dt, double inv_dt,
                                                       V3<R>& shear, R& power) {
  const R e_old = s_t_old * dot(shear, shear);  // 2 E_t at the previous step
  shear = shear + dt * v_t;
  shear = shear - dot(shear, n) * n;  // keep the spring in the tangent plane (LIGGGHTS)
  const V3<R> s1 = shear;
  const V3<R> f_spring = -(s_t * shear);
  const V3<R> f_damp = gamma_t * v_td;
  const auto total = p.c[kTotalLimit] > 0.5;
  const V3<R> trial = select(total, f_spring - f_damp, f_spring);
  const R trial2 = dot(trial, trial);
  const R f_t_max = p.c[kFriction] * abs_of(f_n);
  // Coulomb limit (squared: compared without a sqrt)
  const auto sliding = trial2 > f_t_max * f_t_max;  // then |trial| > 0
  const R scale = f_t_max / sqrt_of(select(sliding, trial2, R(1.0)));
  const V3<R> f_slide = scale * trial;
  // the spring carries the sliding force alone: s = -F_t / S_t (spring limit: scale s, without the division)
  const V3<R> s_slide = select(total, (-1.0 / s_t) * f_slide, scale * shear);
  shear = select(sliding, s_slide, shear);
  const R v_t_s1 = dot(v_t, s1);
  const R spring_work = 0.5 * (s_t_old * (v_t_s1 - dt * dot(v_t, v_t)) + s_t * dot(v_t, shear));
  const R spring_energy_change = 0.5 * (s_t * dot(shear, shear) - e_old);
  power = select(sliding, R(0.0), gamma_t * dot(v_td, v_td)) + spring_work - spring_energy_change * inv_dt;
  return select(sliding, f_slide, f_spring - f_damp);
}

}  // namespace ricecal::core::models

namespace ricecal::core::models {

// One contact with Eigen vectors (walls, the one-at-a-time path, epsd).
struct ContactForce {
  Vec3 normal_force = Vec3::Zero();
  Vec3 tangential_force = Vec3::Zero();
  double elastic_normal_force = 0.0;
  double tangential_stiffness = 0.0;
  double dissipated_power = 0.0;
};
template <class Model>
[[gnu::always_inline]] inline ContactForce contact_force(const PairConstants& p, double delta, const Vec3& n,
                                                         const Vec3& v_rel, const Vec3& v_damp, double dt,
                                                         double inv_dt, Vec3& shear) {
  V3<double> spring = v3(shear);
  const auto r = Model::template law<double>(p, delta, v3(n), v3(v_rel), v3(v_damp), dt, inv_dt, spring);
  shear = vec3(spring);
  return {vec3(r.normal_force), vec3(r.tangential_force), r.elastic_normal_force, r.tangential_stiffness,
          r.dissipated_power};
}

}  // namespace ricecal::core::models
