#pragma once
// Three-point bending by the ring-bond beam formula (bending_curve.hpp), the
// formula the DEM bending test is checked against, in microseconds: the same
// settings blocks and bond table as "bending" (plant, bonds, materials,
// contacts, run, bending, effects, covariates) and its peak_force_N and
// beam_stiffness_N_m, for statistics that need many runs.
//
// The sample is a linear-elastic Timoshenko beam on the span L (small
// deflection: the probe's travel after contact is the midspan deflection, the
// probe's indentation and the supports' friction are left out, as in
// bending-small-deflection.json where they are 5 % and 3 %). A central load
// F gives the midspan moment F L / 4 and the shear F / 2. A ring layer
// (n axial bonds of radius R_B at heights y_j) turned by theta carries bond
// forces S_n A theta y_j and moments S_n I theta, so its most stressed bond
// (the tension side, y_t = max(-y_j)) reaches
//   sigma = M (y_t + R_B) / (n (A R_c^2 / 2 + I))   (core's sigma = F_n/A + |M_t| R_B / I)
// and the bonds' shear stress is tau = V / (n A). The peak force is the
// smallest of
//   K x descent            (K = three_point_stiffness; no bond fails),
//   4 M_c / L              (the first bond fails in bending, sigma = sigma_c),
//   2 n A tau_c            (the first layer fails in shear, tau = tau_c),
// the first failure ending the peak (a brittle stalk; the DEM may carry more
// after it by redistributing the load).
//
// Effects: the parameter transforms act through the bond table; effects with
// a per-bond or ring hook (stiffer nodes, a tapered stalk) make the section
// vary along the span, and the beam is then integrated (unit-load method):
//   1/K = int_0^L m(x)^2 / EI(x) dx + int_0^L (1/2)^2 / GA(x) dx,  m(x) = min(x, L - x) / 2,
//   F_bend = min_x M_c(x) / m(x),   F_shear = min_x 2 n A tau_c(x),
// as the uniform closed form plus the integral of the difference (so a
// section change that goes to zero gives back the closed form continuously).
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
  double bending_failure_force_N = 0;  // 4 M_c / L (variable section: min_x M_c(x) / m(x))
  double shear_failure_force_N = 0;    // 2 n A tau_c
  double failure_position_m = 0;       // from the left support, where the first bond fails in bending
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
