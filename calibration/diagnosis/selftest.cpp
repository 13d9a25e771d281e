#include "calibration/diagnosis/selftest.hpp"

#include <cmath>
#include <map>
#include <random>

#include "calibration/analysis/atomic_write.hpp"
#include "calibration/diagnosis/compare_study.hpp"
#include "calibration/diagnosis/diagnosis.hpp"
#include "calibration/error.hpp"
#include "calibration/runner/simulator.hpp"

namespace ricecal::calibration {

using nlohmann::json;
using Json = nlohmann::ordered_json;

namespace {

// The calibrated factor and the varied covariates of one test.
struct Setup {
  json spec, probe_spec;  // the test, and its analytic twin that finds the influential parameters
  std::string factor_pointer, factor_unit;
  double low = 0, high = 0, to_setting = 1;
  bool log = false;
};

Setup setup_for(const std::string& test) {
  Setup s;
  if (test == "planted_beam") {
    s.spec = s.probe_spec = {{"analytic", "planted_beam"}};
    s.factor_pointer = "/x/strength";
    s.factor_unit = "1";
    s.low = 0.5, s.high = 2;
    return s;
  }
  if (test != "bending" && test != "bending-analytic")
    throw Error("selftest.input.601", "--test", "\"" + test + "\" is not bending-analytic, bending or planted_beam");
  s.spec = {{"test", test}};
  s.probe_spec = {{"test", "bending-analytic"}};
  s.factor_pointer = "/bonds/primary_stalks/sigma_c_Pa";
  s.factor_unit = "MPa";
  s.low = 20, s.high = 100, s.to_setting = 1e6, s.log = true;
  return s;
}

struct Rng {
  std::mt19937_64 g;
  explicit Rng(std::uint64_t seed) : g(seed * 0x9E3779B97F4A7C15ULL + 7) {}
  double u() { return (static_cast<double>(g() >> 11) + 0.5) / 9007199254740992.0; }
  double uniform(double a, double b) { return a + (b - a) * u(); }
  int integer(int a, int b) { return a + static_cast<int>(u() * (b - a + 1)); }
  double gaussian() { return std::sqrt(-2 * std::log(u())) * std::cos(2 * M_PI * u()); }
};

struct Plantable {
  std::string name;
  std::vector<json> parameters;  // the influential ones
};

}  // namespace

Json run_selftest(const SelftestOptions& o) {
  const Setup su = setup_for(o.test);
  const auto sim = make_simulator(su.spec);
  const auto probe = make_simulator(su.probe_spec);
  json base = sim->default_settings();
  base.merge_patch(o.settings);
  json probe_base = probe->default_settings();
  const double v_lo = 1e-4, v_hi = 1e-2, w_lo = 12, w_hi = 40;  // loading speed (m/s), moisture (%)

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
    if (e.value("kind", "") != "parameter_transform" && o.test != "bending") continue;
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
      const double a = q["absent"].get<double>(), h = 0.2 * (q["high"].get<double>() - q["low"].get<double>());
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
  int recovered = 0, alarms = 0;
  double ratio_sum = 0;
  int ratio_n = 0;
  for (int t = 0; t < o.trials + clean; ++t) {
    const bool with_effect = t < o.trials;
    const Plantable* planted = with_effect ? &plantable[static_cast<std::size_t>(t) % plantable.size()] : nullptr;
    json truth = base;
    const double strength = su.log ? std::pow(10.0, rng.uniform(std::log10(su.low) + 0.2, std::log10(su.high) - 0.2))
                                   : rng.uniform(su.low + 0.2 * (su.high - su.low), su.high - 0.2 * (su.high - su.low));
    truth[json::json_pointer(su.factor_pointer)] = strength * su.to_setting;
    Json planted_values = Json::object();
    if (planted)
      for (const auto& q : planted->parameters) {
        const double a = q["absent"].get<double>(), lo = q["low"].get<double>(), hi = q["high"].get<double>();
        const bool up = hi > a && (lo >= a || rng.u() < 0.5);
        const double v = a + rng.uniform(0.2, 0.6) * ((up ? hi : lo) - a);
        truth["effects"][planted->name][q["name"].get<std::string>()] = v;
        planted_values[q["name"].get<std::string>()] = v;
      }
    const int conditions = rng.integer(5, 8);
    const double cv = rng.uniform(0.05, 0.10);
    json conds = json::array();
    for (int c = 0; c < conditions; ++c) {
      const double v = std::pow(10.0, rng.uniform(std::log10(v_lo), std::log10(v_hi))), w = rng.uniform(w_lo, w_hi);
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
    write_file_atomically(dir / "measurements.json", measurements.dump(1) + "\n");
    json sim_block = su.spec;
    if (!o.settings.empty()) sim_block["settings"] = o.settings;
    const json study = {{"format", "ricecal-study/1"},
                        {"title", std::string("self-test ") + stem},
                        {"simulator", sim_block},
                        {"factors",
                         {{{"name", "strength"},
                           {"unit", su.factor_unit},
                           {"low", su.low},
                           {"high", su.high},
                           {"scale", su.log ? "log" : "linear"},
                           {"setting", su.factor_pointer}}}},
                        {"responses", {{{"name", "peak_force_N"}, {"unit", "N"}}}},
                        {"measurements", "measurements.json"},
                        {"stages", {{{"kind", "least_squares"}, {"data", "measurements"}}}},
                        {"output", (dir / "out").string()}};
    write_file_atomically(dir / "study.json", study.dump(1) + "\n");
    write_file_atomically(dir / "truth.json", Json{{"effect", planted ? Json(planted->name) : Json(nullptr)},
                                                   {"parameters", planted_values},
                                                   {"strength", strength},
                                                   {"noise_cv", cv}}
                                                      .dump(1) +
                                                  "\n");
    const Study st = read_study(dir / "study.json");
    CompareOptions co;
    co.jobs = o.jobs;
    co.progress = false;
    co.plots = false;
    StudySession session(st, co);
    DiagnoseOptions d;
    d.cross_validation = o.cross_validation;
    const Json dj = diagnose_conditions(session.context(), study_observations(st), session.calibrated_factors(),
                                        session.calibrated_point(), d);
    write_file_atomically(dir / "diagnosis.json", dj.dump(1) + "\n");
    const Json& named = dj["verdict"]["missing_effect"];
    Json row = {{"trial", t + 1},
                {"planted", planted ? Json(planted->name) : Json(nullptr)},
                {"planted_parameters", planted_values},
                {"conditions", conditions},
                {"noise_cv", cv},
                {"named", named},
                {"chi2_before", dj["fit_before"]["chi2"]},
                {"p_before", dj["fit_before"]["p"]}};
    if (!named.is_null())
      for (const auto& c : dj["candidates"])
        if (c["effect"] == named && c.contains("chi2_after")) {
          row["chi2_after"] = c["chi2_after"];
          row["fitted_parameters"] = c["parameters"];
          const double b = dj["fit_before"]["chi2"].get<double>();
          if (b > 0) {
            ratio_sum += c["chi2_after"].get<double>() / b;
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
  out["trials_with_effect"] = o.trials;
  out["clean_trials"] = clean;
  out["recovery_rate"] = o.trials ? Json(static_cast<double>(recovered) / o.trials) : Json(nullptr);
  out["false_alarm_rate"] = clean ? Json(static_cast<double>(alarms) / clean) : Json(nullptr);
  out["error_ratio_after_adding"] = ratio_n ? Json(ratio_sum / ratio_n) : Json(nullptr);
  out["error_ratio_definition"] = "mean over the trials whose effect was named of chi2 after adding it / chi2 before";
  Json pe = Json::object();
  for (const auto& [k, v] : per)
    pe[k] = {{"trials", v.first}, {"named", v.second}, {"recovery_rate", static_cast<double>(v.second) / v.first}};
  out["per_effect"] = pe;
  out["not_plantable"] = not_plantable;
  out["targets"] = {
      {"recovery_rate", ">= 0.9"}, {"false_alarm_rate", "<= 0.1"}, {"error_ratio_after_adding", "<= 0.2"}};
  out["trials"] = trials;
  write_file_atomically(o.output / "selftest.json", out.dump(1) + "\n");
  return out;
}

}  // namespace ricecal::calibration
