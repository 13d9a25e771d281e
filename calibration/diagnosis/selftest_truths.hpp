#pragma once
// The truths of the scenario self-test (selftest_scenarios.hpp): how "real" specimens respond
// to the conditions, written here and only here, apart from the effect library
// (sims/effects), so that the diagnosis is judged on data it did not generate itself (no
// inverse crime). Each law multiplies the model's effect-free peak force at a condition (the
// simulator with no effect on, at that condition's loading speed); the laws' forms differ on
// purpose from the library's log-linear ones. Every function is pure; selftest_truths.cpp
// gives the physics of each.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "calibration/diagnosis/detail/selftest_trial.hpp"

namespace ricecal::calibration {

// --- the laws (each 1 at its "off" value) ---------------------------------------------------

// Zener (standard linear solid) tissue loaded at a constant rate to a fixed descent: the
// secant stiffness over relaxed stiffness, 1 + a x (1 − exp(−1/x)), x = v / v_c, v_c = d / τ.
// Saturates at 1 + a for fast tests (x ≫ 1), tends to 1 for slow ones.
double zener_rate_factor(double speed_m_s, double stiffening, double critical_speed_m_s);
// Strain-rate sensitivity of a power law (Norton): (v / v_ref)^m.
double power_rate_factor(double speed_m_s, double exponent, double reference_speed_m_s);
// Stiffness with a maximum at an intermediate moisture: 1 − q ((M − M_peak) / w)².
double quadratic_moisture_factor(double moisture_pct, double drop, double peak_pct, double width_pct);
// Linear softening with moisture: 1 − β (M − M_ref).
double linear_moisture_factor(double moisture_pct, double per_pct, double reference_pct);
// Linear thermal softening: 1 − c (T − T_ref).
double thermal_softening_factor(double temperature_C, double per_K, double reference_C);
// A specimen's breaking force from a Weibull law of modulus m and scale λ, by inversion of
// P(F_b < f) = 1 − exp(−(f / λ)^m): F_b = λ (−ln U)^(1/m), U uniform in (0, 1).
double weibull_breaking_force(double u, double modulus, double scale_N);

// --- one trial's truth ---------------------------------------------------------------------

// Every law's parameters; a law whose strength is 0 (or modulus 0) is off.
struct TruthLaw {
  double rate_stiffening = 0, critical_speed_m_s = 1e-3;                      // zener_rate_factor
  double rate_exponent = 0, reference_speed_m_s = 1e-3;                       // power_rate_factor
  double moisture_drop = 0, peak_moisture_pct = 26, moisture_width_pct = 28;  // quadratic_moisture_factor
  double moisture_per_pct = 0, reference_moisture_pct = 26;                   // linear_moisture_factor
  double softening_per_K = 0, reference_C = 20;                               // thermal_softening_factor
  double weibull_modulus = 0, breaking_ratio = 1;  // breaking scale λ = ratio × the condition's peak without breaking
};

// The product of the active laws at one condition.
double condition_factor(const TruthLaw& law, double speed_m_s, double moisture_pct, double temperature_C);
// One specimen: the effect-free peak × the condition's factor × (1 + cv·g), and, with a
// Weibull modulus, the smaller of that and its breaking force (a specimen that breaks before
// the full descent peaks at its breaking force), λ = breaking_ratio × peak × factor.
double specimen_peak(const TruthLaw& law, double model_peak_N, double factor, double cv, double gaussian,
                     double uniform);
nlohmann::ordered_json to_json(const TruthLaw& law);

// What counts as the right verdict for one trial.
struct ScenarioTruth {
  std::vector<std::string> planted;                  // library effects standing for the truth's mechanisms
  std::vector<std::vector<std::string>> also_right;  // other named sets scored right
  bool inseparable = false;  // the covariates cannot separate the candidates: only a flagged ambiguity is right
};

struct TrialCondition {
  double speed_m_s = 1e-3, moisture_pct = 26, temperature_C = 20;
};

struct ScenarioTrial {
  std::vector<TrialCondition> conditions;
  bool temperature_measured = false;  // temperature_C is a declared covariate
  TruthLaw law;
  ScenarioTruth truth;
  double noise_cv = 0.05;
  std::vector<int> specimens;     // per condition
  double speed_moisture_rho = 0;  // Pearson ρ of log10 v and M over the conditions
};

// The scenarios, in the order the self-test runs them.
const std::vector<std::string>& scenario_names();
std::string scenario_description(const std::string& name);  // one sentence; selftest.input.605 if unknown

// Draws one trial of a scenario: conditions (count in [min_conditions, max_conditions]; log-
// uniform speeds in [1e-4, 1e-2] m/s, moistures in [12, 40] %, temperatures in [5, 35] °C,
// independent except in the drying series), the law's parameters, noise and specimens.
// speed_scale multiplies the speeds and the laws' speeds (v_c, v_ref): a DEM test whose cost
// grows as 1/v runs at faster conditions with the same truths relative to its range.
ScenarioTrial draw_scenario_trial(const std::string& name, int trial, detail::SelftestRng& rng, int min_conditions,
                                  int max_conditions, double speed_scale = 1);

// Pearson's correlation coefficient (0 when either varies not at all).
double pearson_correlation(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace ricecal::calibration
