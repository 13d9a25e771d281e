#pragma once
// What the two self-tests share (selftest.hpp: effects of the library planted one at a time;
// selftest_scenarios.hpp: truths written outside the library): the test under test and its
// calibrated factor, the random draws of a trial, and one trial's calibrate → diagnose chain
// on measurements written to its folder.
#include <cmath>
#include <cstdint>
#include <filesystem>
#include <nlohmann/json.hpp>
#include <random>
#include <string>

namespace ricecal::calibration::detail {

// The calibrated factor and the steps of one test.
struct SelftestSetup {
  nlohmann::json spec, probe_spec;  // the test, and its analytic twin that finds the influential parameters
  std::string test, factor_pointer, factor_unit;
  double low = 0, high = 0, to_setting = 1;
  bool log = false;
  double fit_step = 1e-3, sensitivity_step = 0.01;  // the test's own steps (SelftestOptions)
};

// bending-analytic, bending or planted_beam; anything else is selftest.input.601.
SelftestSetup selftest_setup(const std::string& test);

// The self-tests' random numbers: one 64-bit Mersenne twister, so a seed gives the same trials
// on every platform the standard library's engine is defined on (distributions are written
// out here: std::normal_distribution's algorithm is implementation-defined).
struct SelftestRng {
  std::mt19937_64 g;
  explicit SelftestRng(std::uint64_t seed) : g(seed * 0x9E3779B97F4A7C15ULL + 7) {}
  double u() { return (static_cast<double>(g() >> 11) + 0.5) / 9007199254740992.0; }  // in (0, 1)
  double uniform(double a, double b) { return a + (b - a) * u(); }
  int integer(int a, int b) { return a + static_cast<int>(u() * (b - a + 1)); }
  // Box-Muller; the order of the two draws is the compiler's (as in the first self-test, whose
  // published figures it keeps): the same build gives the same trials.
  double gaussian() { return std::sqrt(-2 * std::log(u())) * std::cos(2 * M_PI * u()); }
};

// A strength of the calibrated factor inside its range, away from its ends (0.2 in log10 or
// a fifth of the range), where the calibration starts and can move both ways.
double draw_strength(const SelftestSetup& su, SelftestRng& rng);

struct TrialChain {
  std::string title;
  nlohmann::json settings = nlohmann::json::object();  // settings of the test (SelftestOptions::settings)
  double fit_step = 1e-3, sensitivity_step = 0.01;
  bool stop_below_step = false;
  bool cross_validation = true;
  int jobs = 0;
};

// Writes DIR/measurements.json and DIR/study.json (one least_squares stage on the
// measurements calibrating the setup's factor), runs the study and diagnoses it; returns the
// diagnosis (also written as DIR/diagnosis.json). A failed calibration or diagnosis returns
// {"error": message, "verdict": {"missing_effect": null}, ...}.
nlohmann::ordered_json diagnose_trial(const std::filesystem::path& dir, const nlohmann::json& measurements,
                                      const SelftestSetup& su, const TrialChain& chain);

}  // namespace ricecal::calibration::detail
