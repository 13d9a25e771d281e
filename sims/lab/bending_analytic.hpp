#pragma once
// Three-point bending by the ring-bond beam formula (bending_curve.hpp), the
// formula the DEM bending test is checked against, in microseconds: the same
// settings blocks and bond table as "bending" (plant, bonds, materials,
// contacts, run, bending, effects, covariates) and its peak_force_N and
// beam_stiffness_N_m, for statistics that need many runs.
//
// The sample is a linear-elastic Timoshenko beam on the span L (small
// deflection: the probe's travel after contact is the midspan deflection; the
// probe's indentation and the supports' friction are left out, as in
// bending-small-deflection.json where they are 5 % and 3 %). A ring layer
// (the n axial bonds of radius R_B between two rings, at heights z_j on the
// ring circle R_c) turned by theta carries bond forces -S_n A theta z_j and
// moments S_n I theta, so under the moment M its bond j has
//   sigma_j = M (R_B - z_j) / (n (A R_c^2 / 2 + I))   (core's sigma = F_n/A + |M_t| R_B / I)
// and, under the shear V, tau = V / (n A). A central load F puts the moment
// F m_k on layer k (m_k = min(x_k, L - x_k) / 2 at its centre x_k from a
// support) and F / 2 of shear on each. The peak force is the smallest of
//   K x descent            (K = three_point_stiffness; no bond fails),
//   M_c / max_k m_k        (the first bond fails in bending, sigma = sigma_c;
//                           the layers next to the midspan ring carry the largest moment),
//   2 n A tau_c            (the first layer fails in shear, tau = tau_c),
// the first failure ending the peak (a brittle stalk; the DEM may carry more
// after it by redistributing the load).
//
// Effects: the parameter transforms act through the bond table. Effects with
// a per-bond or ring hook (stiffer nodes, scattered strengths, a tapered
// stalk) give each layer its own section, and the beam is summed layer by
// layer (unit-load method), as the uniform closed form plus the integral of
// the difference (exact for a section constant over each layer; it vanishes,
// continuously, as the effect goes to absent):
//   1/K = 1/K_0 + sum_k int_layer m(x)^2 (1/EI_k - 1/EI_0) + (1/4) (1/GA_k - 1/GA_0) dx,
// and the first failure is the bond with the smallest sigma_c / sigma_j(F = 1)
// (a weakest link). bond_plasticity: see effects/bond_plasticity.cpp.
#include "sims/effects/effect.hpp"
#include "sims/lab/bending.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace ricecal::sims {

struct AnalyticBendingResult {
  double beam_stiffness_N_m = 0;
  double peak_force_N = 0;
  double displacement_at_peak_m = 0;
  double bending_failure_force_N = 0;  // M_c / max m_k (variable section: the weakest bond's)
  double shear_failure_force_N = 0;    // 2 n A tau_c
  double failure_position_m = 0;       // from the left support, where the first bond fails in bending (uniform: L/2)
  std::string limited_by;              // "descent" | "bond_bending" | "bond_shear"
  bool variable_section = false;       // an effect made the section vary along the span
  nlohmann::json responses() const;
};

AnalyticBendingResult run_bending_analytic(const BendingOptions& options, const PlantOptions& plant,
                                           const BondTable& bonds, const ActiveEffects& effects = {},
                                           std::uint64_t seed = 1);

nlohmann::json bending_analytic_defaults();
nlohmann::json run_bending_analytic_settings(const nlohmann::json& settings, const ProgressObserver& progress);

}  // namespace ricecal::sims
