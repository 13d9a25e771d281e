#pragma once
// The hidden-effect self-test of the diagnosis: synthetic measurements from the model with
// one effect of the catalog switched on at a random strength (or none, for the clean trials),
// realistic noise (5-10 % per specimen, 5-10 specimens per condition, 5-8 conditions with
// random loading speeds and moisture contents), the effect hidden; then calibrate (a
// least_squares stage on the measurements) → compare → diagnose, and count how often the
// planted effect is named, how often clean data raise an alarm, and how far χ² falls when
// the named effect is added.
//
// Planted effects: those of the test's catalog that read a covariate the synthetic
// conditions vary (the loading speed or the moisture content); an effect that acts alike at
// every condition cannot be told from the calibrated strength by any data and is listed as
// not plantable. The parameters planted are those that change the response (found with the
// analytic twin of the test: bending-analytic for bending). Every trial's measurements,
// study and results are kept in OUTPUT/trial-NNN so a failure can be inspected.
// This plants the library's own code on the model's own output (the easy case);
// selftest_scenarios.hpp judges the diagnosis on truths written apart from the library.
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

namespace ricecal::calibration {

struct SelftestOptions {
  std::string test = "bending-analytic";  // bending-analytic | bending | planted_beam (the analytic test function)
  int trials = 20;                        // trials with a hidden effect
  int clean = -1;                         // trials without one (-1 = as many as `trials`)
  std::uint64_t seed = 1;
  int jobs = 0;
  bool cross_validation = true;
  std::filesystem::path output = "results/selftest";
  nlohmann::json settings = nlohmann::json::object();  // settings of the test (e.g. a fast DEM bending file)
  bool progress = false;
  // Finite-difference steps of the calibration and the diagnosis (DiagnoseOptions); negative =
  // the test's own: 0.001 and 0.01 on the analytic tests, 0.02 and 0.05 on the DEM, whose peak
  // force moves by ~0.3 % with the phase of the sample's oscillation when a stiffness changes
  // by 0.1-1 % (a smaller step differentiates that ripple, not the trend).
  double fit_step = -1;
  double sensitivity_step = -1;
};

// "ricecal-selftest/1": recovery_rate, false_alarm_rate, error_ratio_after_adding (mean over
// the trials whose effect was named of χ²_after/χ²_before), per_effect, trials.
nlohmann::ordered_json run_selftest(const SelftestOptions& options);

}  // namespace ricecal::calibration
