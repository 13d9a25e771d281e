// moisture: bond stiffness, bond strength and friction that change with the
// specimens' moisture content.
//
// Below fibre saturation the stiffness and strength of plant tissue fall
// about exponentially with moisture content (wood: log P linear in M, Wood
// Handbook FPL-GTR-282 eq. 5-5); wetter stalk surfaces grip more (the seed
// article, Section 4: the stack angle grows with moisture content through
// surface friction). Log-linear model, with dM = M - M_ref (percentage points):
//   S_n' = S_n exp(b_S dM),  S_t' = S_t exp(b_S dM)             (every bond class)
//   sigma_c' = sigma_c exp(b_sigma dM),  tau_c' = tau_c exp(b_sigma dM)
//   mu_s' = mu_s exp(b_mu dM),  mu_r' = mu_r exp(b_mu dM)       (every contact pair)
// b are the fractional changes per percentage point for small b. M is the
// covariate moisture_content_pct; absent: b_S = b_sigma = b_mu = 0.
#include "sims/effects/effect.hpp"

#include <array>
#include <cmath>

namespace ricecal::sims {
namespace {
const std::array<EffectParameter, 4> kParameters{{
    {"stiffness_per_pct", "1/%", closed(-0.2, 0.2), 0.0,
     "d ln(S_n, S_t) / dM: fractional bond stiffness change per percentage point of moisture"},
    {"strength_per_pct", "1/%", closed(-0.2, 0.2), 0.0,
     "d ln(sigma_c, tau_c) / dM: fractional bond strength change per percentage point of moisture"},
    {"friction_per_pct", "1/%", closed(-0.2, 0.2), 0.0,
     "d ln(mu_s, mu_r) / dM: fractional friction change per percentage point of moisture"},
    {"reference_pct", "%", closed(0, 95), 53.6,
     "moisture content at which the bond table and contacts hold (absent: Table A1's first stalk row, 53.6 %)"},
}};
const std::array<const char*, 1> kCovariates{{"moisture_content_pct"}};
const std::array<const char*, 8> kTests{{"bending", "bending-analytic", "shear", "stack-grain-grain",
                                         "stack-grain-stalk", "stack-stalk-stalk", "tensile", "threshing"}};

void transform(const EffectValues& v, const EffectConditions& c, BondTable& bonds, MaterialSet& materials) {
  const std::optional<double> m = c.covariate("moisture_content_pct");
  if (!m) {
    c.warn("moisture: no covariates/moisture_content_pct given; the model stays at the reference moisture " +
           format_number(v["reference_pct"]) + " %");
    return;
  }
  const double dm = *m - v["reference_pct"];
  const double stiffness = std::exp(v["stiffness_per_pct"] * dm), strength = std::exp(v["strength_per_pct"] * dm);
  const double friction = std::exp(v["friction_per_pct"] * dm);
  for (auto& b : bonds.classes) scale_bond(b, stiffness, strength);
  for (auto& [pair, contact] : materials.contacts) {
    contact.static_friction *= friction;
    contact.rolling_friction *= friction;
  }
}
}  // namespace

const Effect& moisture_effect() {
  static const Effect e{
      "moisture",
      "Bond stiffness, bond strength and contact friction change with the specimens' moisture content M (covariate "
      "moisture_content_pct): P' = P exp(b (M - M_ref)) for S_n and S_t, sigma_c and tau_c, mu_s and mu_r, the "
      "log-linear moisture law of plant tissue below fibre saturation (Wood Handbook eq. 5-5).",
      EffectKind::parameter_transform,
      kParameters,
      kCovariates,
      kTests,
      transform};
  return e;
}

}  // namespace ricecal::sims
