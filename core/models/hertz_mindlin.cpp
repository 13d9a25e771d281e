#include "hertz_mindlin.hpp"

#include <cmath>
#include <numbers>

namespace ricecal::core::models {

HertzMindlinPair mix_hertz_mindlin(const Material& mi, const Material& mj, double radius_i, double radius_j,
                                   double mass_i, double mass_j, const PairProperties& pair) {
  auto inv_e = [](const Material& m) { return (1.0 - m.poisson_ratio * m.poisson_ratio) / m.youngs_modulus_pa; };
  auto inv_g = [](const Material& m) {
    return 2.0 * (2.0 - m.poisson_ratio) * (1.0 + m.poisson_ratio) / m.youngs_modulus_pa;
  };
  HertzMindlinPair p;
  p.e_star = 1.0 / (inv_e(mi) + inv_e(mj));
  p.g_star = 1.0 / (inv_g(mi) + inv_g(mj));
  p.r_star = radius_j > 0.0 ? radius_i * radius_j / (radius_i + radius_j) : radius_i;
  p.m_star = mass_j > 0.0 ? mass_i * mass_j / (mass_i + mass_j) : mass_i;
  const double ln_e = std::log(pair.restitution);
  p.beta = ln_e / std::sqrt(ln_e * ln_e + std::numbers::pi * std::numbers::pi);
  p.friction = pair.friction;
  p.damping_ratio_t = 2.0 * std::sqrt(p.g_star / p.e_star);
  return p;
}

}  // namespace ricecal::core::models
