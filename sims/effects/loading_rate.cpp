// loading_rate: bond stiffness and strength that rise with the loading speed.
//
// Plant tissue is viscoelastic: its apparent stiffness and strength grow
// with the strain rate, roughly linearly in log(rate) over several decades
// (wood: of the order of 10 % per tenfold rate, Wood Handbook FPL-GTR-282
// ch. 5 "Rate of loading"; the bond table's values hold at the speed of the
// tests they were derived from). Log-linear model, with x = log10(v / v_ref):
//   S_n' = S_n exp(a_S x),  S_t' = S_t exp(a_S x)      (every bond class)
//   sigma_c' = sigma_c exp(a_sigma x),  tau_c' = tau_c exp(a_sigma x)
// so d ln S / d log10 v = a_S: a_S is the fractional change per decade for
// small a_S (exp keeps the factor positive at any speed). v is the test's
// loading speed (/bending/loading_speed_m_s, /tensile/speed_m_s,
// /shear/speed_m_s); absent: a_S = a_sigma = 0.
#include "sims/effects/effect.hpp"

#include <array>
#include <cmath>

namespace ricecal::sims {
namespace {
const std::array<EffectParameter, 3> kParameters{{
    {"stiffness_per_decade", "1", closed(-0.5, 0.5), 0.0,
     "d ln(S_n, S_t) / d log10(speed): fractional bond stiffness change per tenfold loading speed"},
    {"strength_per_decade", "1", closed(-0.5, 0.5), 0.0,
     "d ln(sigma_c, tau_c) / d log10(speed): fractional bond strength change per tenfold loading speed"},
    {"reference_speed_m_s", "m/s", above(0, 10), 5e-4,
     "loading speed at which the bond table holds (absent: the article's 30 mm/min tensile tests)"},
}};
const std::array<const char*, 3> kCovariates{{"/bending/loading_speed_m_s", "/tensile/speed_m_s", "/shear/speed_m_s"}};
const std::array<const char*, 4> kTests{{"bending", "bending-analytic", "shear", "tensile"}};

void transform(const EffectValues& v, const EffectConditions& c, BondTable& bonds, MaterialSet&) {
  std::optional<double> speed;
  for (const char* p : kCovariates)
    if (!speed) speed = c.setting(p);
  const double reference = v["reference_speed_m_s"];
  if (!speed) {
    c.warn("loading_rate: the test has no loading speed; the bonds stay at the reference speed");
    return;
  }
  const double x = std::log10(*speed / reference);
  const double stiffness = std::exp(v["stiffness_per_decade"] * x), strength = std::exp(v["strength_per_decade"] * x);
  for (auto& b : bonds.classes) scale_bond(b, stiffness, strength);
}
}  // namespace

const Effect& loading_rate_effect() {
  static const Effect e{
      "loading_rate",
      "Bond stiffness and strength rise with the loading speed (viscoelastic tissue): S' = S exp(a_S log10(v/v_ref)) "
      "and sigma_c' = sigma_c exp(a_sigma log10(v/v_ref)) for every bond class, v the test's loading speed; a_S and "
      "a_sigma are the fractional changes per tenfold speed (wood: ~0.1, Wood Handbook ch. 5).",
      EffectKind::parameter_transform,
      kParameters,
      kCovariates,
      kTests,
      transform};
  return e;
}

}  // namespace ricecal::sims
