#include "calibration/diagnosis/selftest_scenarios.hpp"

#include <algorithm>
#include <cmath>
#include <map>

#include "calibration/analysis/atomic_write.hpp"
#include "calibration/diagnosis/detail/selftest_trial.hpp"
#include "calibration/diagnosis/selftest_scoring.hpp"
#include "calibration/diagnosis/selftest_truths.hpp"
#include "calibration/error.hpp"
#include "calibration/runner/simulator.hpp"

namespace ricecal::calibration {

using nlohmann::json;
using Json = nlohmann::ordered_json;

namespace {

std::size_t scenario_index(const std::string& name) {
  const auto& all = scenario_names();
  return static_cast<std::size_t>(std::find(all.begin(), all.end(), name) - all.begin());
}

// The measurements of one trial: each condition's replicates from its specimens.
json trial_measurements(const ScenarioTrial& t, const std::vector<double>& model_peak, const std::string& test,
                        detail::SelftestRng& rng) {
  json conds = json::array();
  for (std::size_t c = 0; c < t.conditions.size(); ++c) {
    const TrialCondition& tc = t.conditions[c];
    const double f = condition_factor(t.law, tc.speed_m_s, tc.moisture_pct, tc.temperature_C);
    json reps = json::array();
    for (int k = 0; k < t.specimens[c]; ++k) {
      const double g = rng.gaussian();
      const double u = t.law.weibull_modulus > 0 ? rng.u() : 0.5;
      reps.push_back(specimen_peak(t.law, model_peak[c], f, t.noise_cv, g, u));
    }
    json cov = {{"loading_speed_m_s", tc.speed_m_s}, {"moisture_content_pct", tc.moisture_pct}};
    if (t.temperature_measured) cov["temperature_C"] = tc.temperature_C;
    conds.push_back({{"covariates", cov}, {"replicates", reps}});
  }
  json covariates = {{{"name", "loading_speed_m_s"}, {"unit", "m/s"}, {"setting", "/bending/loading_speed_m_s"}},
                     {{"name", "moisture_content_pct"}, {"unit", "%"}}};
  if (t.temperature_measured) covariates.push_back({{"name", "temperature_C"}, {"unit", "C"}});
  return {{"format", "ricecal-measurements/1"},
          {"title", "synthetic peak force from a truth written apart from the effect library"},
          {"test", test},
          {"response", "peak_force_N"},
          {"unit", "N"},
          {"covariates", covariates},
          {"conditions", conds}};
}

Json names_json(const std::vector<std::string>& v) {
  Json j = Json::array();
  for (const auto& s : v) j.push_back(s);
  return j;
}

}  // namespace

Json run_scenario_selftest(const ScenarioSelftestOptions& o) {
  if (o.test != "bending-analytic" && o.test != "bending")
    throw Error(
        "selftest.input.601", "--test",
        "\"" + o.test + "\" is not bending-analytic or bending (the scenarios' truths act on a bending peak force)");
  if (o.min_conditions < 3 || o.max_conditions < o.min_conditions)
    throw Error("selftest.input.606", "conditions",
                "the conditions per trial must be at least 3 and max >= min (" + std::to_string(o.min_conditions) +
                    ".." + std::to_string(o.max_conditions) + ")");
  const std::vector<std::string> chosen = o.scenarios.empty() ? scenario_names() : o.scenarios;
  for (const auto& s : chosen) scenario_description(s);  // selftest.input.605 before any run
  const detail::SelftestSetup su = detail::selftest_setup(o.test);
  detail::TrialChain chain;
  chain.settings = o.settings;
  chain.fit_step = o.fit_step > 0 ? o.fit_step : su.fit_step;
  chain.sensitivity_step = o.sensitivity_step > 0 ? o.sensitivity_step : su.sensitivity_step;
  chain.stop_below_step = o.test == "bending" || o.fit_step > 0;  // on the DEM a fit ends at its step's resolution
  chain.cross_validation = o.cross_validation;
  chain.jobs = o.jobs;
  const auto sim = make_simulator(su.spec);
  json base = sim->default_settings();
  base.merge_patch(o.settings);

  Json scenarios = Json::array();
  for (const std::string& name : chosen) {
    const std::uint64_t stream = o.seed * 0x100000ULL + scenario_index(name) * 0x1000ULL;
    ScenarioTally tally;
    std::map<std::string, int> named_counts;
    Json trials = Json::array();
    for (int k = 0; k < o.trials; ++k) {
      detail::SelftestRng rng(stream + static_cast<std::uint64_t>(k));
      const double strength = detail::draw_strength(su, rng);
      const ScenarioTrial t = draw_scenario_trial(name, k + 1, rng, o.min_conditions, o.max_conditions, o.speed_scale);
      // The model's effect-free peak at each condition: no effect on, the truth's stiffness.
      std::vector<double> model_peak;
      for (std::size_t c = 0; c < t.conditions.size(); ++c) {
        json s = base;
        s[json::json_pointer(su.factor_pointer)] = strength * su.to_setting;
        s["bending"]["loading_speed_m_s"] = t.conditions[c].speed_m_s;
        const std::uint64_t run_seed =
            o.seed * 1000000 + scenario_index(name) * 10000 + static_cast<std::uint64_t>(k) * 100 + c;
        const RunOutput r = sim->run(s, run_seed);
        if (!r.ok)
          throw Error("selftest.run.603", name + " trial " + std::to_string(k + 1),
                      "the effect-free run of the truth failed: " + r.error);
        model_peak.push_back(r.responses["peak_force_N"].get<double>());
      }
      const json measurements = trial_measurements(t, model_peak, o.test, rng);
      char stem[32];
      std::snprintf(stem, sizeof stem, "trial-%03d", k + 1);
      const std::filesystem::path dir = o.output / name / stem;
      std::filesystem::create_directories(dir);
      const Json truth = {{"scenario", name},
                          {"law", to_json(t.law)},
                          {"planted", names_json(t.truth.planted)},
                          {"inseparable", t.truth.inseparable},
                          {"strength", strength},
                          {"noise_cv", t.noise_cv},
                          {"speed_moisture_rho", t.speed_moisture_rho},
                          {"model_peak_N", model_peak}};
      write_json_atomically(dir / "truth.json", truth);
      chain.title = "scenario self-test " + name + " " + stem;
      const Json dj = detail::diagnose_trial(dir, measurements, su, chain);
      const bool failed = dj.contains("error");
      const ScoredVerdict sv = score_diagnosis(t.truth, dj);
      const double alpha = dj.value("alpha", 0.05);
      const bool within_after =
          dj.contains("fit_after") && dj["fit_after"]["p"].is_number() && dj["fit_after"]["p"].get<double>() >= alpha;
      tally.add(sv, failed, within_after);
      for (const auto& e : sv.named) ++named_counts[e];
      Json row = {{"trial", k + 1},
                  {"conditions", static_cast<int>(t.conditions.size())},
                  {"noise_cv", t.noise_cv},
                  {"speed_moisture_rho", t.speed_moisture_rho},
                  {"law", to_json(t.law)},
                  {"planted", names_json(t.truth.planted)},
                  {"named", names_json(sv.named)},
                  {"ambiguous_with", names_json(sv.ambiguous_with)},
                  {"outcome", outcome_name(sv.outcome)},
                  {"named_planted", sv.named_planted},
                  {"chi2_before", dj["fit_before"]["chi2"]},
                  {"p_before", dj["fit_before"]["p"]}};
      if (dj.contains("fit_after")) row["p_after"] = dj["fit_after"]["p"];
      row["within_noise_after"] = within_after;
      if (dj.contains("verdict") && dj["verdict"].contains("explains_misfit")) {
        row["explains_misfit"] = dj["verdict"]["explains_misfit"];
        row["follows_covariate"] = dj["verdict"]["follows_covariate"];  // what the words point at when nothing is named
      }
      if (dj.contains("verdict") && dj["verdict"].contains("words")) row["words"] = dj["verdict"]["words"];
      if (failed) row["error"] = dj["error"];
      trials.push_back(row);
      if (o.progress)
        std::fprintf(stderr, "selftest %s %s: planted %s, named %s%s -> %s\n", name.c_str(), stem,
                     t.truth.planted.empty() ? "none" : names_json(t.truth.planted).dump().c_str(),
                     sv.named.empty() ? "none" : names_json(sv.named).dump().c_str(),
                     sv.ambiguity_flagged ? (", ambiguous " + names_json(sv.ambiguous_with).dump()).c_str() : "",
                     outcome_name(sv.outcome));
    }
    Json nc = Json::object();
    for (const auto& [e, c] : named_counts) nc[e] = c;
    scenarios.push_back({{"scenario", name},
                         {"description", scenario_description(name)},
                         {"counts", to_json(tally)},
                         {"named_counts", nc},
                         {"trials", trials}});
  }
  Json out;
  out["format"] = "ricecal-selftest-scenarios/1";
  out["test"] = o.test;
  out["seed"] = o.seed;
  out["trials_per_scenario"] = o.trials;
  out["conditions_per_trial"] = {o.min_conditions, o.max_conditions};
  out["speed_scale"] = o.speed_scale;
  out["fit_step"] = chain.fit_step;
  out["sensitivity_step"] = chain.sensitivity_step;
  out["cross_validation"] = o.cross_validation;
  out["scoring"] =
      "right: named set = planted set (or an also_right set), or where the covariates cannot separate the "
      "candidates an ambiguity flagged with a planted effect among the rivals; wrong_name: an effect not planted "
      "named, or a confident name where the covariates cannot separate; missed: nothing or part of the planted set "
      "named; false_alarm: something named or flagged where nothing of the library is planted; ambiguous: an "
      "ambiguity flagged where the covariates could separate";
  out["scenarios"] = scenarios;
  std::filesystem::create_directories(o.output);
  write_json_atomically(o.output / "selftest-scenarios.json", out);
  write_file_atomically(o.output / "selftest-scenarios.md", scenario_table_markdown(out));
  return out;
}

}  // namespace ricecal::calibration
