#pragma once
// The scenario self-test of the diagnosis, not an inverse crime: measured data made by truths
// written apart from the effect library (selftest_truths.hpp: a rate law that saturates,
// moisture quadratic in M, a temperature law no effect reads, two effects at once, a drying
// series whose covariates cannot be separated, Weibull-scattered specimens, clean data), then
// calibrate → diagnose with the library as the candidates, and each verdict scored
// (selftest_scoring.hpp). Per trial: the model's effect-free peak force at each condition
// (the simulator with no effect on, the truth's stiffness, that condition's loading speed),
// times the truth's law, then n specimens with noise (and breaking, in weibull_scatter);
// their replicates are the measurements. Each scenario's trials draw their own random
// stream (the seed, the scenario's index in scenario_names() and the trial), so choosing
// fewer scenarios leaves the others' trials unchanged. Every trial's measurements, study,
// truth and diagnosis stay in OUTPUT/SCENARIO/trial-NNN.
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace ricecal::calibration {

struct ScenarioSelftestOptions {
  std::vector<std::string> scenarios;     // empty = every scenario (scenario_names())
  std::string test = "bending-analytic";  // bending-analytic | bending
  int trials = 20;                        // trials per scenario
  std::uint64_t seed = 1;
  int jobs = 0;
  bool cross_validation = true;
  std::filesystem::path output = "results/selftest-scenarios";
  nlohmann::json settings = nlohmann::json::object();  // settings of the test (e.g. a fast DEM bending file)
  bool progress = false;
  double fit_step = -1, sensitivity_step = -1;  // negative = the test's own (SelftestOptions)
  int min_conditions = 6, max_conditions = 10;  // conditions per trial, drawn in this range
  double speed_scale = 1;  // speeds [1e-4, 1e-2] m/s and the laws' v_c, v_ref times this (a DEM's cost is ∝ 1/v)
};

// "ricecal-selftest-scenarios/1": per scenario its description, counts (right, wrong_name,
// missed, false_alarm, ambiguous, ambiguity_flagged, failed), how often each effect was
// named, and every trial (truth, covariates' correlation, verdict, outcome). Also writes
// OUTPUT/selftest-scenarios.json and the table OUTPUT/selftest-scenarios.md.
nlohmann::ordered_json run_scenario_selftest(const ScenarioSelftestOptions& options);

}  // namespace ricecal::calibration
