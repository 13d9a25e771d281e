// stalk_taper: a stalk whose diameter varies along its length.
//
// Rice stalks thin toward the panicle; a sample cut from the middle of an
// internode still tapers over its length (diameter a few % per cm). Model:
// the ring circle diameter (the diameter through the sphere centres, hence
// the outer and inner diameters) varies geometrically along the sample,
//   D_c(x) = D_c exp(g (x - x_mid)),
// x the axial position from the first ring centre, x_mid the sample's middle,
// g the fractional diameter gradient (per metre); the wall (sphere size), the
// ring pitch and the bonds stay. The ring-bond beam then has
// EI(x) = p S_n n (A_B R_c(x)^2 / 2 + I_B), and its failure moment follows
// R_c(x) (bending_analytic.hpp). Honoured by bending-analytic; the DEM rings
// keep one size (the geometry builder has one ring shape per stalk).
// Absent: g = 0.
#include "sims/effects/effect.hpp"

#include <array>
#include <cmath>

namespace ricecal::sims {
namespace {
const std::array<EffectParameter, 1> kParameters{{
    {"diameter_gradient_per_m", "1/m", closed(-10, 10), 0.0,
     "g: d ln(ring circle diameter) / dx along the sample (positive: thicker toward its far end)"},
}};
const std::array<const char*, 0> kCovariates{};
const std::array<const char*, 1> kTests{{"bending-analytic"}};

RingScale ring(const EffectValues& v, double axial_m, double middle_m) {
  return {std::exp(v["diameter_gradient_per_m"] * (axial_m - middle_m)), 1.0};
}
}  // namespace

const Effect& stalk_taper_effect() {
  static const Effect e{
      "stalk_taper",
      "The stalk's diameter varies along the sample: the ring circle diameter is D_c exp(g (x - x_mid)) (x along "
      "the sample, g the fractional gradient per metre; wall and pitch unchanged), so the ring-bond beam's EI(x) "
      "and failure moment vary along the span.",
      EffectKind::dem,
      kParameters,
      kCovariates,
      kTests,
      nullptr,
      nullptr,
      ring};
  return e;
}

}  // namespace ricecal::sims
