// bond_plasticity: bonds that yield before they break, with linear hardening.
//
// A rice stalk bent past ~20 mm stays bent (the seed article, Section 2.5.1:
// "the stalk would undergo plastic bending if the descent depth exceeded
// 20 mm"): the tissue yields before it fractures. Model (elastic-linear-
// hardening bond, the bilinear law of the bonded-particle literature): a
// bond's normal stress sigma = F_n/A + |M| R_B / I rises elastically to
// sigma_y = f_y sigma_c, then with the tangent stiffness h S_n up to
// sigma_c, where it breaks; the strength is unchanged. In the beam of
// bending-analytic the most loaded ring layer (layers: at the largest moment)
// yields at F_y = f_y F_c and then turns h times as stiffly: the midspan
// compliance gains (sum over yielded layers of m_k^2) (1/h - 1) / k_layer,
// k_layer = S_n n (A R_c^2 / 2 + I) the layer's rotational stiffness, and the
// peak is min(K d, F_y + (d - F_y / K) / (1/K + that), F_c) (the whole layer
// softens at once: an upper bound of the softening, as its inner bonds yield
// later). The DEM bending honours it bond by bond through core's parallel
// bond (BondParameters::yield_fraction, hardening_ratio; core/models/
// parallel_bond.hpp), set on every bond of the sample by the per-bond hook.
// Absent: f_y = 1 (no yield before failure), h = 1.
#include "sims/effects/effect.hpp"

#include <array>

namespace ricecal::sims {
namespace {
const std::array<EffectParameter, 2> kParameters{{
    {"yield_fraction", "1", closed(0.05, 1), 1.0, "f_y: yield stress over the bond's critical normal stress"},
    {"hardening_ratio", "1", closed(0.01, 1), 1.0, "h: tangent stiffness after yield over the elastic stiffness"},
}};
const std::array<const char*, 0> kCovariates{};
const std::array<const char*, 2> kTests{{"bending", "bending-analytic"}};

void bond(const EffectValues& v, const BondSite&, std::uint64_t, BondParameters& p) {
  p.yield_fraction = v["yield_fraction"];
  p.hardening_ratio = v["hardening_ratio"];
}
}  // namespace

const Effect& bond_plasticity_effect() {
  static const Effect e{
      "bond_plasticity",
      "Bonds yield before they break (the stalk bends plastically past ~20 mm, seed article Section 2.5.1): the bond "
      "stress rises elastically to yield_fraction x sigma_c, then with hardening_ratio x the stiffness up to sigma_c; "
      "the beam's most loaded layer then turns softer and the peak force falls below K x descent.",
      EffectKind::dem,
      kParameters,
      kCovariates,
      kTests,
      nullptr,
      bond};
  return e;
}

}  // namespace ricecal::sims
