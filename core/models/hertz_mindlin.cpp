#include "hertz_mindlin.hpp"

#include <cmath>
#include <limits>
#include <numbers>

#include "contact_settings.hpp"
#include "restitution.hpp"

namespace ricecal::core::models {

PairConstants HertzMindlin::mix(const Material& mi, const Material& mj, const PairProperties& pair,
                                const ContactSettings& settings) {
  auto inv_e = [](const Material& m) { return (1.0 - m.poisson_ratio * m.poisson_ratio) / m.youngs_modulus_pa; };
  auto inv_g = [](const Material& m) {
    return 2.0 * (2.0 - m.poisson_ratio) * (1.0 + m.poisson_ratio) / m.youngs_modulus_pa;
  };
  PairConstants p;
  p.c[kFriction] = pair.friction;
  p.c[kNormalFloor] = settings.clip_tensile_normal ? 0.0 : -std::numeric_limits<double>::infinity();
  p.c[kTotalLimit] = settings.total_tangential_limit ? 1.0 : 0.0;
  p.c[kEStar] = 1.0 / (inv_e(mi) + inv_e(mj));
  p.c[kGStar] = 1.0 / (inv_g(mi) + inv_g(mj));
  p.c[kBeta] = settings.clip_tensile_normal ? clipped_damping_beta(pair.restitution, DampedSpring::hertz)
                                            : restitution_beta(pair.restitution);
  p.c[kDampingRatioT] = 2.0 * std::sqrt(p.c[kGStar] / p.c[kEStar]);  // sqrt(S_t / S_n): saves a sqrt per contact
  return p;
}

double HertzMindlin::contact_duration(const PairConstants& p, double speed) {
  if (!(speed > 0.0)) return std::numeric_limits<double>::infinity();
  const double m = p.m_star, e = p.c[kEStar];
  // 2 * (15/16)^{2/5} * int_0^1 (1 - x^{5/2})^{-1/2} dx = 2.8683
  const double integral = 0.4 * std::tgamma(0.4) * std::tgamma(0.5) / std::tgamma(0.9);
  const double delta_max = std::pow(15.0 * m * speed * speed / (16.0 * e * std::sqrt(p.r_star)), 0.4);
  return 2.0 * delta_max / speed * integral;
}

}  // namespace ricecal::core::models
