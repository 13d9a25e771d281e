// `ricecal selftest [--json] [--trials N] [--clean M] [--test bending-analytic|bending|planted_beam]
//                   [--settings FILE] [--seed S] [--output DIR] [--no-cv]`
// plants one effect at a time in synthetic measurements, hides it, and checks that
// calibrate → compare → diagnose names it; clean trials check that no alarm is raised
// (calibration/diagnosis/selftest.hpp). Prints the recovery rate, the false-alarm rate, the
// χ² ratio after adding the named effect and the per-effect breakdown against the targets.
// `ricecal selftest --scenarios [LIST] [--trials N] [--test bending-analytic|bending] ...`
// runs instead the scenarios whose truths are written apart from the effect library (LIST:
// comma-separated names, or all when empty; calibration/diagnosis/selftest_scenarios.hpp)
// and prints per scenario right / wrong name / missed / false alarm / ambiguity flagged;
// the table is also OUTPUT/selftest-scenarios.md.
// Exit 0 when the trials ran (whatever the rates), 2 on bad input.
#include "verb.hpp"

#include <algorithm>
#include <iostream>
#include <memory>

#include "base/json_text.hpp"
#include "calibration/analysis/atomic_write.hpp"
#include "calibration/diagnosis/selftest.hpp"
#include "calibration/diagnosis/selftest_scenarios.hpp"
#include "calibration/diagnosis/selftest_scoring.hpp"

namespace ricecal::cli {

void add_selftest_verb(CLI::App& app, int& exit_code) {
  auto* sub = app.add_subcommand("selftest", "Hidden-effect self-test of the diagnosis on synthetic measurements");
  struct Args {
    std::string test = "bending-analytic", output = "results/selftest", settings;
    std::string scenarios;  // comma-separated scenario names ("" or "all": every scenario)
    int trials = 20, clean = -1, jobs = 0;
    long long seed = 1;
    double fit_step = -1, sensitivity_step = -1;
    double speed_scale = 1;  // --scenarios: the speeds' scale
    bool json = false, no_cv = false, quiet = false;
  };
  auto a = std::make_shared<Args>();
  sub->add_option("--test", a->test, "bending-analytic (default), bending (DEM) or planted_beam (analytic function)");
  sub->add_option("--trials", a->trials, "trials with a hidden effect, or per scenario with --scenarios (default 20)")
      ->check(CLI::Range(0, 10000));
  auto* scenarios_opt =
      sub->add_option("--scenarios", a->scenarios,
                      "truths written apart from the effect library: a comma-separated list of clean, saturating_rate, "
                      "quadratic_moisture, temperature, rate_and_moisture, drying_series, weibull_scatter, or all "
                      "(no value: all)")
          ->expected(0, 1);
  sub->add_option("--clean", a->clean, "trials without an effect (default: as many)")->check(CLI::Range(0, 10000));
  sub->add_option("--settings", a->settings, "settings file of the test (e.g. studies/sims/bending-fast.json)");
  sub->add_option("--seed", a->seed, "seed of the synthetic data (default 1)")->check(CLI::Range(0LL, 1LL << 40));
  sub->add_option("-o,--output", a->output, "folder of the trials (default results/selftest, with --scenarios results/selftest-scenarios)");
  sub->add_option("-j,--jobs", a->jobs, "concurrent runs")->check(CLI::NonNegativeNumber);
  sub->add_option("--fit-step", a->fit_step,
                  "finite-difference step of the fits (diagnose --fit-step; default 0.001, on the DEM 0.02)")
      ->check(CLI::Range(1e-6, 0.25));
  sub->add_option("--sensitivity-step", a->sensitivity_step,
                  "step of the effects' sensitivities (diagnose --sensitivity-step; default 0.01, on the DEM 0.05)")
      ->check(CLI::Range(1e-6, 0.5));
  sub->add_option("--speed-scale", a->speed_scale,
                  "with --scenarios: loading speeds [1e-4, 1e-2] m/s and the truths' speeds times this (default 1; "
                  "a DEM run costs about 1/v)")
      ->check(CLI::Range(1e-3, 1e3));
  sub->add_flag("--no-cv", a->no_cv, "skip the cross-validation refits");
  sub->add_flag("--json", a->json, "print the result JSON (ricecal-selftest/1)");
  sub->add_flag("-q,--quiet", a->quiet, "no per-trial lines");
  sub->callback([a, scenarios_opt, &exit_code] {
    if (scenarios_opt->count() > 0) {
      calibration::ScenarioSelftestOptions o;
      for (std::size_t at = 0; at <= a->scenarios.size();) {
        const std::size_t comma = std::min(a->scenarios.find(',', at), a->scenarios.size());
        const std::string name = a->scenarios.substr(at, comma - at);
        if (!name.empty() && name != "all") o.scenarios.push_back(name);
        at = comma + 1;
      }
      o.test = a->test;
      o.trials = a->trials;
      o.seed = static_cast<std::uint64_t>(a->seed);
      o.output = a->output == "results/selftest" ? std::string("results/selftest-scenarios") : a->output;
      o.jobs = a->jobs;
      o.cross_validation = !a->no_cv;
      o.fit_step = a->fit_step;
      o.sensitivity_step = a->sensitivity_step;
      o.progress = !a->quiet;
      o.speed_scale = a->speed_scale;
      if (!a->settings.empty()) o.settings = ricecal::read_json_file(a->settings, "selftest.input.604");
      const auto r = calibration::run_scenario_selftest(o);
      if (a->json)
        std::cout << calibration::json_text(r, "the scenario self-test result");
      else
        std::cout << calibration::scenario_table_markdown(r) << "trials: " << (o.output / "selftest-scenarios.json").string()
                  << "\n";
      exit_code = kOk;
      return;
    }
    calibration::SelftestOptions o;
    o.test = a->test;
    o.trials = a->trials;
    o.clean = a->clean;
    o.seed = static_cast<std::uint64_t>(a->seed);
    o.output = a->output;
    o.jobs = a->jobs;
    o.cross_validation = !a->no_cv;
    o.fit_step = a->fit_step;
    o.sensitivity_step = a->sensitivity_step;
    o.progress = !a->quiet;
    if (!a->settings.empty()) o.settings = ricecal::read_json_file(a->settings, "selftest.input.604");
    const auto r = calibration::run_selftest(o);
    if (a->json) {
      std::cout << calibration::json_text(r, "the self-test result");
    } else {
      auto pct = [](const nlohmann::ordered_json& v) {
        return v.is_number() ? std::to_string(100 * v.get<double>()).substr(0, 5) + " %" : std::string("–");
      };
      std::printf("self-test on %s: %d trials with a hidden effect, %d clean\n", a->test.c_str(),
                  r["trials_with_effect"].get<int>(), r["clean_trials"].get<int>());
      std::printf("  recovery rate   %s (target >= 90 %%)\n", pct(r["recovery_rate"]).c_str());
      std::printf("  false alarms    %s (target <= 10 %%)\n", pct(r["false_alarm_rate"]).c_str());
      std::printf("  chi2 after/before adding the named effect: %s (target <= 0.2)\n",
                  r["error_ratio_after_adding"].is_number()
                      ? std::to_string(r["error_ratio_after_adding"].get<double>()).c_str()
                      : "–");
      for (auto it = r["per_effect"].begin(); it != r["per_effect"].end(); ++it)
        std::printf("  %-22s named in %d of %d\n", it.key().c_str(), (*it)["named"].get<int>(),
                    (*it)["trials"].get<int>());
      for (const auto& n : r["not_plantable"])
        std::printf("  %-22s not planted: %s\n", n["effect"].get<std::string>().c_str(),
                    n["reason"].get<std::string>().c_str());
      std::printf("trials: %s\n", (std::filesystem::path(a->output) / "selftest.json").string().c_str());
    }
    exit_code = kOk;
  });
}

}  // namespace ricecal::cli
