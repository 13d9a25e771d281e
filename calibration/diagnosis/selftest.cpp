#include "calibration/diagnosis/selftest.hpp"

#include <cmath>
#include <map>
#include <random>

#include "calibration/analysis/atomic_write.hpp"
#include "calibration/diagnosis/detail/selftest_trial.hpp"
#include "calibration/error.hpp"
#include "calibration/runner/simulator.hpp"

namespace ricecal::calibration {

using nlohmann::json;
using Json = nlohmann::ordered_json;

namespace {

using Setup = detail::SelftestSetup;
using Rng = detail::SelftestRng;

struct Plantable {
  std::string name;
  std::vector<json> parameters;  // the influential ones
};

}  // namespace

Json run_selftest(const SelftestOptions& o) {
  const Setup su = detail::selftest_setup(o.test);
  const double fit_step = o.fit_step > 0 ? o.fit_step : su.fit_step;
  const double sensitivity_step = o.sensitivity_step > 0 ? o.sensitivity_step : su.sensitivity_step;
  // On the DEM a fit ends at the resolution of its differences (doe::LeastSquaresOptions).
  const bool stop_below_step = o.test == "bending" || o.fit_step > 0;
  const auto sim = make_simulator(su.spec);
  const auto probe = make_simulator(su.probe_spec);
  json base = sim->default_settings();
  base.merge_patch(o.settings);
  json probe_base = probe->default_settings();
  const double v_lo = 1e-4, v_hi = 1e-2, w_lo = 12, w_hi = 40;  // NOLINT  // loading speed (m/s), moisture (%)

  // Which effects can be planted, and which of their parameters change the peak force.
  std::vector<Plantable> plantable;
  Json not_plantable = Json::array();
  for (const auto& e : sim->effect_catalog()) {
    const std::string name = e["name"].get<std::string>();
    bool reads = false;
    for (const auto& c : e["covariates"]) {
      const std::string r = c.get<std::string>();
      reads |= r == "/bending/loading_speed_m_s" || r == "moisture_content_pct";
    }
    if (e.value("kind", "") != "parameter_transform" && o.test != "bending") {
      not_plantable.push_back({{"effect", name}, {"reason", "a DEM effect: planted with --test bending only"}});
      continue;
    }
    if (!reads) {
      not_plantable.push_back({{"effect", name}, {"reason", "reads no covariate the conditions vary"}});
      continue;
    }
    Plantable p{name, {}};
    for (const auto& q : e["parameters"]) {
      auto at = [&](double v) {
        json s = probe_base;
        s["bending"]["loading_speed_m_s"] = 1e-3;
        s["covariates"]["moisture_content_pct"] = 20;
        s["effects"][name][q["name"].get<std::string>()] = v;
        const RunOutput r = probe->run(s, 1);
        return r.ok && r.responses.contains("peak_force_N") ? r.responses["peak_force_N"].get<double>() : NAN;
      };
      const double a = q["absent"].get<double>(), h = 0.01 * (q["high"].get<double>() - q["low"].get<double>());
      const double step = a + h <= q["high"].get<double>() ? h : -h;
      if (std::abs(at(a + step) - at(a)) > 1e-9 * std::abs(at(a))) p.parameters.push_back(q);
    }
    if (p.parameters.empty())
      not_plantable.push_back({{"effect", name}, {"reason", "none of its parameters changes peak_force_N"}});
    else
      plantable.push_back(std::move(p));
  }
  if (plantable.empty())
    throw Error("selftest.input.602", "--test", "test " + o.test + " has no effect that can be planted");

  Rng rng(o.seed);
  const int clean = o.clean < 0 ? o.trials : o.clean;
  Json trials = Json::array();
  std::map<std::string, std::pair<int, int>> per;  // effect -> (trials, named)
  int recovered = 0, alarms = 0, failed = 0;
  double ratio_sum = 0;
  int ratio_n = 0;
  for (int t = 0; t < o.trials + clean; ++t) {
    const bool with_effect = t < o.trials;
    const Plantable* planted = with_effect ? &plantable[static_cast<std::size_t>(t) % plantable.size()] : nullptr;
    json truth = base;
    const double strength = detail::draw_strength(su, rng);
    truth[json::json_pointer(su.factor_pointer)] = strength * su.to_setting;
    const int conditions = rng.integer(5, 8);
    const double cv = rng.uniform(0.05, 0.10);
    std::vector<std::pair<double, double>> covariates;  // loading speed, moisture
    for (int c = 0; c < conditions; ++c) {
      const double v = std::pow(10.0, rng.uniform(std::log10(v_lo), std::log10(v_hi)));
      covariates.emplace_back(v, rng.uniform(w_lo, w_hi));
    }
    Json planted_values = Json::object();
    if (planted) {
      // A random direction and strength, shrunk until the effect changes the response between
      // the measured conditions by at most a random 20-50 % (the spread of Δ ln F over them;
      // a common change is absorbed by the calibrated factor): a realistic hidden effect, not
      // one that breaks every beam (nor one that moves every condition by more than 0.7 in ln F).
      std::vector<double> full;
      for (const auto& q : planted->parameters) {
        const double a = q["absent"].get<double>(), lo = q["low"].get<double>(), hi = q["high"].get<double>();
        const bool up = hi > a && (lo >= a || rng.u() < 0.5);
        full.push_back(rng.uniform(0.2, 0.6) * ((up ? hi : lo) - a));
      }
      const double target = rng.uniform(0.2, 0.5);
      // Sized on the model under test: the DEM's peak force follows a bond stiffness less than
      // the beam formula does (30 mm sample: +10 % kn gives +3.7 % peak force, the formula
      // +10 %), so an effect sized on the analytic twin would be weaker on the DEM than meant.
      const bool on_dem = o.test == "bending";
      const auto& sizer = on_dem ? sim : probe;
      std::vector<json> at_conditions;
      std::vector<double> without;
      for (const auto& [v, w] : covariates) {
        json s = on_dem ? base : probe_base;
        s[json::json_pointer(su.factor_pointer)] = strength * su.to_setting;
        s["bending"]["loading_speed_m_s"] = v;
        s["covariates"]["moisture_content_pct"] = w;
        const RunOutput r0 = sizer->run(s, 1);
        without.push_back(r0.ok ? r0.responses["peak_force_N"].get<double>() : NAN);
        at_conditions.push_back(std::move(s));
      }
      auto change = [&](double t) -> double {
        double lo = INFINITY, hi = -INFINITY;
        for (std::size_t c = 0; c < at_conditions.size(); ++c) {
          json s = at_conditions[c];
          for (std::size_t k = 0; k < full.size(); ++k)
            s["effects"][planted->name][planted->parameters[k]["name"].get<std::string>()] =
                planted->parameters[k]["absent"].get<double>() + t * full[k];
          const RunOutput r1 = sizer->run(s, 1);
          if (!(without[c] > 0) || !r1.ok) return INFINITY;
          const double d = std::log(r1.responses["peak_force_N"].get<double>() / without[c]);
          lo = std::min(lo, d);
          hi = std::max(hi, d);
        }
        // Also at most 0.7 in Δ ln F at any condition: a stalk 2x stiffer everywhere breaks in
        // every test, where its stiffness no longer shows.
        return std::max(hi - lo, (target / 0.7) * std::max(std::abs(hi), std::abs(lo)));
      };
      double t = 1;
      for (int i = 0; i < 60 && change(t) > target; ++i) t *= 0.85;
      for (std::size_t k = 0; k < full.size(); ++k) {
        const std::string name = planted->parameters[k]["name"].get<std::string>();
        const double v = planted->parameters[k]["absent"].get<double>() + t * full[k];
        truth["effects"][planted->name][name] = v;
        planted_values[name] = v;
      }
    }
    json conds = json::array();
    for (int c = 0; c < conditions; ++c) {
      const auto [v, w] = covariates[static_cast<std::size_t>(c)];
      json s = truth;
      s["bending"]["loading_speed_m_s"] = v;
      s["covariates"]["moisture_content_pct"] = w;
      const RunOutput r = sim->run(s, o.seed * 1000 + static_cast<std::uint64_t>(t * 10 + c));
      if (!r.ok)
        throw Error("selftest.run.603", "trial " + std::to_string(t + 1), "the synthetic run failed: " + r.error);
      const double y = r.responses["peak_force_N"].get<double>();
      const int n = rng.integer(5, 10);
      json reps = json::array();
      for (int k = 0; k < n; ++k) reps.push_back(y * (1 + cv * rng.gaussian()));
      conds.push_back({{"covariates", {{"loading_speed_m_s", v}, {"moisture_content_pct", w}}}, {"replicates", reps}});
    }
    char stem[32];
    std::snprintf(stem, sizeof stem, "trial-%03d", t + 1);
    const std::filesystem::path dir = o.output / stem;
    std::filesystem::create_directories(dir);
    const json measurements = {
        {"format", "ricecal-measurements/1"},
        {"title", "synthetic peak force, hidden effect"},
        {"test", o.test},
        {"response", "peak_force_N"},
        {"unit", "N"},
        {"covariates",
         {{{"name", "loading_speed_m_s"}, {"unit", "m/s"}, {"setting", "/bending/loading_speed_m_s"}},
          {{"name", "moisture_content_pct"}, {"unit", "%"}}}},
        {"conditions", conds}};
    write_json_atomically(dir / "truth.json", Json{{"effect", planted ? Json(planted->name) : Json(nullptr)},
                                                   {"parameters", planted_values},
                                                   {"strength", strength},
                                                   {"noise_cv", cv}});
    detail::TrialChain chain;
    chain.title = std::string("self-test ") + stem;
    chain.settings = o.settings;
    chain.fit_step = fit_step;
    chain.sensitivity_step = sensitivity_step;
    chain.stop_below_step = stop_below_step;
    chain.cross_validation = o.cross_validation;
    chain.jobs = o.jobs;
    Json dj = detail::diagnose_trial(dir, measurements, su, chain);
    if (dj.contains("error")) ++failed;
    const Json& named = dj["verdict"]["missing_effect"];
    Json row = {{"trial", t + 1},
                {"planted", planted ? Json(planted->name) : Json(nullptr)},
                {"planted_parameters", planted_values},
                {"conditions", conditions},
                {"noise_cv", cv},
                {"named", named},
                {"chi2_before", dj["fit_before"]["chi2"]},
                {"p_before", dj["fit_before"]["p"]}};
    if (dj.contains("error")) row["error"] = dj["error"];
    if (!named.is_null())
      for (const auto& c : dj["candidates"])
        if (c["effect"] == named && c.contains("chi2_after")) {
          row["chi2_after"] = c["chi2_after"];
          row["fitted_parameters"] = c["parameters"];
          // The error ratio on the plain χ² (Σ z²): how far the misfit falls, comparable across
          // trials; the adjusted χ² the tests take saturates for a far-off condition.
          const double b = dj["fit_before"].value("chi2_raw", 0.0);
          if (b > 0 && c.contains("chi2_after_raw")) {
            ratio_sum += c["chi2_after_raw"].get<double>() / b;
            ++ratio_n;
          }
        }
    if (planted) {
      auto& pe = per[planted->name];
      ++pe.first;
      if (named == planted->name) ++pe.second, ++recovered;
    } else if (!named.is_null()) {
      ++alarms;
    }
    trials.push_back(row);
    if (o.progress)
      std::fprintf(stderr, "selftest %s: planted %s, named %s\n", stem, planted ? planted->name.c_str() : "none",
                   named.is_null() ? "none" : named.get<std::string>().c_str());
  }
  Json out;
  out["format"] = "ricecal-selftest/1";
  out["test"] = o.test;
  out["fit_step"] = fit_step;
  out["sensitivity_step"] = sensitivity_step;
  out["trials_with_effect"] = o.trials;
  out["clean_trials"] = clean;
  out["recovery_rate"] = o.trials ? Json(static_cast<double>(recovered) / o.trials) : Json(nullptr);
  out["false_alarm_rate"] = clean ? Json(static_cast<double>(alarms) / clean) : Json(nullptr);
  out["error_ratio_after_adding"] = ratio_n ? Json(ratio_sum / ratio_n) : Json(nullptr);
  out["error_ratio_definition"] = "mean over the trials whose effect was named of the plain chi2 (sum of z^2) after adding it / before";
  Json pe = Json::object();
  for (const auto& [k, v] : per)
    pe[k] = {{"trials", v.first}, {"named", v.second}, {"recovery_rate", static_cast<double>(v.second) / v.first}};
  out["per_effect"] = pe;
  out["failed_trials"] = failed;
  out["not_plantable"] = not_plantable;
  out["targets"] = {
      {"recovery_rate", ">= 0.9"}, {"false_alarm_rate", "<= 0.1"}, {"error_ratio_after_adding", "<= 0.2"}};
  out["trials"] = trials;
  write_json_atomically(o.output / "selftest.json", out);
  return out;
}

}  // namespace ricecal::calibration
