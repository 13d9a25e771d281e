#pragma once
// Linear spring-dashpot contact with Coulomb friction (Cundall & Strack 1979),
// as LIGGGHTS "model hooke tangential history" defines it
// (normal_model_hooke.h, characteristic-velocity stiffness):
//
//   k_n = 16/15 sqrt(R*) E* (15 m* V^2 / (16 sqrt(R*) E*))^{1/5}   (V: characteristic speed)
//   k_t = k_n,  gamma_n = gamma_t = -2 beta sqrt(m* k_n),  beta = ln e / sqrt(ln^2 e + pi^2)
//   F_n = k_n delta - gamma_n v_n,   F_t = -k_t s - gamma_t v_t,  |F_t| <= mu F_n  (contact_law.hpp)
//
// k_n makes the overlap of an elastic impact at speed V equal to Hertz's. An
// impact lasts t_c = pi / omega_d, omega_d = sqrt(k_n/m* - (gamma_n/2m*)^2),
// and its restitution is e exactly (without the tensile clip; with it, beta is
// solved for the clipped law: restitution.hpp). E*, G* mix as in Hertz-Mindlin.
#include <cmath>
#include <limits>
#include <numbers>

#include "../material.hpp"
#include "contact_law.hpp"
#include "contact_settings.hpp"
#include "restitution.hpp"

namespace ricecal::core::models {

struct Hooke {
  enum : int { kEStar = kFirstOwnConstant, kBeta, kSpeed2, kCount };
  static constexpr const char* kName = "hooke";

  static PairConstants mix(const Material& mi, const Material& mj, const PairProperties& pair,
                           const ContactSettings& settings) {
    auto inv_e = [](const Material& m) { return (1.0 - m.poisson_ratio * m.poisson_ratio) / m.youngs_modulus_pa; };
    PairConstants p;
    p.c[kFriction] = pair.friction;
    p.c[kNormalFloor] = settings.clip_tensile_normal ? 0.0 : -std::numeric_limits<double>::infinity();
    p.c[kTotalLimit] = settings.total_tangential_limit ? 1.0 : 0.0;
    p.c[kEStar] = 1.0 / (inv_e(mi) + inv_e(mj));
    p.c[kBeta] = settings.clip_tensile_normal ? clipped_damping_beta(pair.restitution, DampedSpring::linear)
                                              : restitution_beta(pair.restitution);
    p.c[kSpeed2] = settings.characteristic_speed * settings.characteristic_speed;
    return p;
  }

  template <class R>
  [[gnu::always_inline]] static inline R stiffness(const PairConstantsOf<R>& p) {
    const R sqrt_r = sqrt_of(p.r_star);
    return (16.0 / 15.0) * sqrt_r * p.c[kEStar] *
           pow_of((15.0 / 16.0) * p.m_star * p.c[kSpeed2] / (sqrt_r * p.c[kEStar]), 0.2);
  }

  template <class R>
  [[gnu::always_inline]] static inline ContactResult<R> law(const PairConstantsOf<R>& p, const R& delta, const V3<R>& n,
                                                            const V3<R>& v_rel, const V3<R>& v_damp, double dt,
                                                            double inv_dt, V3<R>& shear) {
    ContactResult<R> out;
    const R k = stiffness(p);
    const R gamma = -2.0 * p.c[kBeta] * sqrt_of(p.m_star * k);
    const R v_n = dot(v_damp, n);  // > 0: separating
    const V3<R> v_t_damp = v_damp - v_n * n;
    const V3<R> v_t = v_rel - dot(v_rel, n) * n;
    out.elastic_normal_force = k * delta;
    const R f_n = max_of(out.elastic_normal_force - gamma * v_n, p.c[kNormalFloor]);
    out.normal_force = f_n * n;
    out.tangential_stiffness = k;
    R tangential_power;
    out.tangential_force =
        coulomb_tangential(p, f_n, k, k, gamma, n, v_t, v_t_damp, dt, inv_dt, shear, tangential_power);
    out.dissipated_power = (out.elastic_normal_force - f_n) * v_n + tangential_power;
    return out;
  }

  static double elastic_energy(const PairConstants& p, double delta, double shear2) {
    return 0.5 * stiffness(p) * (delta * delta + shear2);
  }

  // pi / omega_d (the time the overlap is positive, without the clip)
  static double contact_duration(const PairConstants& p, double /*speed*/) {
    const double k = stiffness(p), gamma = -2.0 * p.c[kBeta] * std::sqrt(p.m_star * k);
    const double w2 = k / p.m_star - std::pow(gamma / (2.0 * p.m_star), 2);
    return w2 > 0.0 ? std::numbers::pi / std::sqrt(w2) : std::numbers::pi * std::sqrt(p.m_star / k);
  }
};

}  // namespace ricecal::core::models
