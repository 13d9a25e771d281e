// node_stiffening: stiffer and stronger stalk bonds at the nodes.
//
// A rice stalk is a chain of hollow internodes joined at nodes, solid
// diaphragms with thicker walls; the seed article (Section 2.5.1) measured a
// greater bending resistance at the nodes and left them out by sampling
// internodes. Model: nodes of axial extent l_n centred at x_0 + k s (k
// integer; s the internode length, x the axial position from the sample's
// first ring centre); a stalk bond (primary, secondary, tertiary stalk
// classes) whose centre lies within l_n / 2 of a node centre has
//   S_n' = f_S S_n,  S_t' = f_S S_t,  sigma_c' = f_sigma sigma_c,  tau_c' = f_sigma tau_c.
// Honoured by the DEM bending (per-bond hook) and by bending-analytic (the
// beam integrated with the piecewise section). Absent: f_S = f_sigma = 1.
#include "sims/effects/effect.hpp"

#include <array>
#include <cmath>

namespace ricecal::sims {
namespace {
const std::array<EffectParameter, 5> kParameters{{
    {"stiffness_factor", "1", closed(0.1, 20), 1.0, "f_S: bond stiffness S_n, S_t at a node over the internode's"},
    {"strength_factor", "1", closed(0.1, 20), 1.0,
     "f_sigma: bond strength sigma_c, tau_c at a node over the internode's"},
    {"internode_length_m", "m", above(0, 1), 0.1, "s: distance between node centres along the stalk"},
    {"first_node_m", "m", closed(-1, 1), 0.0, "x_0: centre of a node, from the sample's first ring centre"},
    {"node_length_m", "m", above(0, 0.05), 0.004, "l_n: axial extent of a node"},
}};
const std::array<const char*, 0> kCovariates{};
const std::array<const char*, 2> kTests{{"bending", "bending-analytic"}};

bool stalk_class(BondClass c) {
  return c == BondClass::primary_stalks || c == BondClass::secondary_stalks || c == BondClass::tertiary_stalks;
}

void bond(const EffectValues& v, const BondSite& site, std::uint64_t, BondParameters& p) {
  if (!stalk_class(site.cls)) return;
  const double s = v["internode_length_m"], from = site.axial_m - v["first_node_m"];
  if (std::abs(from - s * std::round(from / s)) > 0.5 * v["node_length_m"]) return;
  scale_bond(p, v["stiffness_factor"], v["strength_factor"]);
}
}  // namespace

const Effect& node_stiffening_effect() {
  static const Effect e{
      "node_stiffening",
      "Stalk nodes (solid diaphragms between hollow internodes) are stiffer and stronger than the internode: stalk "
      "bonds within node_length_m / 2 of a node centre (first_node_m + k internode_length_m along the sample) get "
      "S_n, S_t x stiffness_factor and sigma_c, tau_c x strength_factor (the seed article, Section 2.5.1: greater "
      "bending resistance at the nodes).",
      EffectKind::dem,
      kParameters,
      kCovariates,
      kTests,
      nullptr,
      bond};
  return e;
}

}  // namespace ricecal::sims
