// compare and diagnose on the planted_beam test function (calibration/study/analytic_simulator.hpp),
// whose effects have a known form: the score statistic and the χ² drop against a hand
// computation, the planted effect named and clean data left alone, add-and-watch, and bad
// measurement datasets refused with the JSON path.
#include <gsl/gsl_cdf.h>
#include <unistd.h>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "calibration/diagnosis/compare_study.hpp"
#include "calibration/diagnosis/diagnosis.hpp"
#include "calibration/diagnosis/selftest.hpp"
#include "calibration/error.hpp"
#include "calibration/study/study.hpp"

using namespace ricecal::calibration;
using Json = nlohmann::ordered_json;
using nlohmann::json;

namespace {

std::filesystem::path scratch(const std::string& name) {
  const auto p =
      std::filesystem::temp_directory_path() / ("ricecal-diagnosis-test-" + std::to_string(::getpid()) + "-" + name);
  std::filesystem::remove_all(p);
  std::filesystem::create_directories(p);
  return p;
}

void write(const std::filesystem::path& p, const json& j) { std::ofstream(p) << j.dump(1); }

json planted_study(const std::string& measurements) {
  return {{"format", "ricecal-study/1"},
          {"title", "planted beam"},
          {"simulator", {{"analytic", "planted_beam"}}},
          {"factors", {{{"name", "strength"}, {"unit", "1"}, {"low", 0.5}, {"high", 2}, {"setting", "/x/strength"}}}},
          {"responses", {{{"name", "peak_force_N"}, {"unit", "N"}}}},
          {"measurements", measurements},
          {"stages", {{{"kind", "least_squares"}, {"data", "measurements"}}}}};
}

// A planted_beam measurement file (peak forces at `conditions`, one covariate) and the study
// that calibrates to it, both in `dir`.
void write_planted(const std::filesystem::path& dir, const json& covariate, const json& conditions) {
  write(dir / "m.json", {{"format", "ricecal-measurements/1"},
                         {"test", "planted_beam"},
                         {"response", "peak_force_N"},
                         {"unit", "N"},
                         {"covariates", json::array({covariate})},
                         {"conditions", conditions}});
  write(dir / "study.json", planted_study("m.json"));
}

Json diagnose_file(const std::filesystem::path& study_file, const std::string& name, bool cv = true) {
  const Study s = read_study(study_file);
  CompareOptions o;
  o.output = scratch(name);
  o.progress = false;
  o.plots = false;
  o.jobs = 1;
  StudySession session(s, o);
  DiagnoseOptions d;
  d.cross_validation = cv;
  return diagnose_conditions(session.context(), study_observations(s), session.calibrated_factors(),
                             session.calibrated_point(), d);
}

const Json& candidate(const Json& d, const std::string& effect) {
  for (const auto& c : d["candidates"])
    if (c["effect"] == effect) return c;
  FAIL("no candidate " << effect);
  throw;
}

}  // namespace

TEST_CASE("The score statistic and the chi2 drop agree with a hand computation on a linear case", "[calibration]") {
  // planted_beam with only the loading rate: f_i = s·(1 + c·L_i), L_i = log10(v_i/1.667e-4). At c = 0
  // the base fit is the weighted mean ŝ = Σw y/Σw (w = 1/σ²), J_i = 1/σ_i, g_i = ŝ·L_i/σ_i, so
  //   LM = [Σ w L (y − ŝ)]² / [ŝ² Σ w (L − L̄)²]·ŝ² = [Σ w L (y − ŝ)]² / Σ w (L − L̄)²,  L̄ = Σ w L / Σ w,
  // and since s + s·c·L is the straight line a + b·L, the refit's χ² drop is exactly LM.
  const auto dir = scratch("hand");
  const std::vector<double> v = {1e-5, 1e-4, 1e-3, 1e-2}, y = {1.10, 1.02, 1.21, 1.25}, sd = {0.05, 0.08, 0.06, 0.1};
  const std::vector<int> n = {4, 4, 9, 4};
  json conds = json::array();
  for (std::size_t i = 0; i < v.size(); ++i)
    conds.push_back({{"covariates", {{"speed", v[i]}}}, {"mean", y[i]}, {"sd", sd[i]}, {"n", n[i]}});
  write_planted(dir, {{"name", "speed"}, {"unit", "m/s"}, {"setting", "/bending/loading_speed_m_s"}}, conds);
  double sw = 0, swy = 0, swl = 0;
  std::vector<double> w, L;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const double se = sd[i] / std::sqrt(n[i]);
    w.push_back(1 / (se * se));
    L.push_back(std::log10(v[i] / 1.667e-4));
    sw += w[i], swy += w[i] * y[i], swl += w[i] * L[i];
  }
  const double s_hat = swy / sw, l_bar = swl / sw;
  double u = 0, m = 0, chi2 = 0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    u += w[i] * L[i] * (y[i] - s_hat);
    m += w[i] * (L[i] - l_bar) * (L[i] - l_bar);
    chi2 += w[i] * (y[i] - s_hat) * (y[i] - s_hat);
  }
  const double lm = u * u / m;
  // The score test takes the specimen-adjusted residuals: z_i = √w_i (y_i − ŝ) mapped through
  // Student's t with n_i − 1 df to the normal quantile of the same tail probability. With
  // J_i = √w_i and g_i = ŝ L_i √w_i, projecting J out of g gives
  //   LM = [Σ √w_i (L_i − L̄) z̃_i]² / Σ w (L − L̄)²,  one-step estimate Σ √w_i (L_i − L̄) z̃_i / (ŝ·m).
  double ua = 0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const double z = std::sqrt(w[i]) * (y[i] - s_hat), nu = n[i] - 1.0;
    const double zt =
        z > 0 ? -gsl_cdf_ugaussian_Pinv(gsl_cdf_tdist_Q(z, nu)) : gsl_cdf_ugaussian_Pinv(gsl_cdf_tdist_P(z, nu));
    ua += std::sqrt(w[i]) * (L[i] - l_bar) * zt;
  }
  const double lm_adjusted = ua * ua / m;
  const Json d = diagnose_file(dir / "study.json", "hand-out", false);
  CHECK(d["fit_before"]["chi2"].get<double>() == Approx(chi2).epsilon(1e-6));
  const Json& c = candidate(d, "loading_rate");
  // Sensitivities are forward differences of an exactly linear function: rounding-level agreement.
  CHECK(c["lm"].get<double>() == Approx(lm_adjusted).epsilon(1e-5));
  CHECK(c["predicted_chi2_drop"].get<double>() == Approx(lm_adjusted).epsilon(1e-5));
  // The refit's plain χ² drop is the unadjusted LM: s + s·c·L is the straight line a + b·L.
  REQUIRE(c.contains("actual_chi2_drop"));
  CHECK(c["actual_chi2_drop"].get<double>() == Approx(lm).epsilon(1e-4));
  // b/a = c: the one-step estimate U/(gᵀMg) on the adjusted residuals.
  CHECK(c["one_step_estimate"][0].get<double>() == Approx(ua / (s_hat * m)).epsilon(1e-4));
  // uniform_scale is s·(1 + k): entirely inside the span of the strength's sensitivity.
  CHECK_FALSE(candidate(d, "uniform_scale")["testable"].get<bool>());
  CHECK(candidate(d, "uniform_scale")["confounded"].get<bool>());
}

TEST_CASE("The diagnosis names the planted effect and stays silent on clean data", "[calibration]") {
  const std::string data = "calibration/diagnosis/testdata/planted/";
  const Json rate = diagnose_file(data + "study-rate.json", "rate");
  CHECK(rate["verdict"]["missing_effect"] == "loading_rate");
  CHECK(rate["verdict"]["explains_misfit"] == true);
  CHECK(rate["verdict"]["follows_covariate"] == "loading_speed_m_s");
  const Json& c = candidate(rate, "loading_rate");
  // Planted: +0.12 per decade.
  const auto ci = c["parameters"]["strength_per_decade"]["ci95"];
  CHECK(ci[0].get<double>() < 0.12);
  CHECK(ci[1].get<double>() > 0.12);
  CHECK(c["delta_bic"].get<double>() < -10);
  CHECK(c["cv_error_ratio"].get<double>() < 0.5);
  CHECK(c["chi2_after"].get<double>() < 0.1 * c["chi2_before"].get<double>());

  const Json wet = diagnose_file(data + "study-moisture.json", "moisture");
  CHECK(wet["verdict"]["missing_effect"] == "moisture");
  CHECK(wet["verdict"]["follows_covariate"] == "moisture_content_pct");

  const Json clean = diagnose_file(data + "study-clean.json", "clean");
  CHECK(clean["verdict"]["missing_effect"].is_null());
  CHECK(clean["verdict"]["explains_misfit"] == false);
}

TEST_CASE("No effect in the library: the verdict names the covariate the residuals follow", "[calibration]") {
  // A quadratic dependence on moisture that no planted_beam effect has.
  const auto dir = scratch("quadratic");
  json conds = json::array();
  for (double w : {12.0, 18.0, 24.0, 30.0, 36.0, 42.0})
    conds.push_back({{"covariates", {{"moisture_content_pct", w}}},
                     {"mean", 1.0 * (1 + 0.002 * (w - 27) * (w - 27))},
                     {"sd", 0.02},
                     {"n", 10}});
  write_planted(dir, {{"name", "moisture_content_pct"}, {"unit", "%"}}, conds);
  const Json d = diagnose_file(dir / "study.json", "quadratic-out", false);
  CHECK(d["verdict"]["missing_effect"].is_null());
  CHECK(d["verdict"]["explains_misfit"] == false);
  CHECK(d["fit_before"]["p"].get<double>() < 1e-6);
}

TEST_CASE("A refit whose trial step the simulator refuses takes a shorter step", "[calibration]") {
  // A strong negative rate effect over three decades of speed: y = 2(1 − 0.3·L), L = log10(v/v_ref).
  // From the no-effect fit the linearised (Gauss–Newton) step asks for strength_per_decade
  // beyond its range; clamped to −0.5 it gives a negative force at the fastest speed, which
  // planted_beam refuses (as a DEM test refuses a friction beyond its range). The refit must
  // count that as a failed step and still find −0.3.
  const auto dir = scratch("refused");
  json conds = json::array();
  for (double l : {0.0, 0.7, 1.4, 2.1, 2.78})
    conds.push_back({{"covariates", {{"loading_speed_m_s", 1.667e-4 * std::pow(10.0, l)}}},
                     {"mean", 2.0 * (1 - 0.3 * l)},
                     {"sd", 0.02},
                     {"n", 5}});
  write_planted(dir, {{"name", "loading_speed_m_s"}, {"unit", "m/s"}, {"setting", "/bending/loading_speed_m_s"}},
                conds);
  const Json d = diagnose_file(dir / "study.json", "refused-out", false);
  const Json& c = candidate(d, "loading_rate");
  INFO(c.dump(1));
  REQUIRE(c.contains("refit_stop_reason"));
  CHECK_THAT(c["refit_stop_reason"].get<std::string>(), Catch::Contains("refused"));
  CHECK_THAT(c["refit_stop_reason"].get<std::string>(), Catch::Contains("must be > 0"));
  CHECK(c["refit_converged"] == true);
  CHECK(std::abs(c["parameters"]["strength_per_decade"]["value"].get<double>() + 0.3) < 1e-4);
  CHECK(d["verdict"]["missing_effect"] == "loading_rate");
}

TEST_CASE("Adding the effect to the study shows the error fall before/after", "[calibration]") {
  const auto out = scratch("watch");
  const std::string data = "calibration/diagnosis/testdata/planted/";
  CompareOptions o;
  o.output = out;
  o.progress = false;
  o.plots = false;
  o.jobs = 1;
  std::string text;
  const Json before = compare_study(read_study(data + "study-rate.json"), o, text);
  CHECK(before["fit"]["p"].get<double>() < 1e-6);
  CHECK_FALSE(before.contains("before"));
  const Json after = compare_study(read_study(data + "study-rate-with-effect.json"), o, text);
  REQUIRE(after.contains("before"));
  CHECK(after["before"]["chi2_ratio"].get<double>() < 0.2);
  CHECK(after["fit"]["p"].get<double>() > 0.01);
  CHECK(text.find("z before") != std::string::npos);
  CHECK(std::filesystem::exists(out / "comparison-before.json"));
}

TEST_CASE("Bad measurement datasets in a study are refused with the JSON path", "[calibration]") {
  const auto dir = scratch("bad");
  json good = {{"format", "ricecal-measurements/1"},
               {"test", "planted_beam"},
               {"response", "peak_force_N"},
               {"unit", "N"},
               {"covariates", {{{"name", "speed"}, {"unit", "m/s"}, {"setting", "/bending/loading_speed_m_s"}}}},
               {"conditions",
                {{{"covariates", {{"speed", 1e-3}}}, {"mean", 1.0}, {"sd", 0.1}, {"n", 5}},
                 {{"covariates", {{"speed", 1e-2}}}, {"mean", 1.1}, {"sd", 0.1}, {"n", 5}}}}};
  auto fails = [&](const json& m, const std::string& id, const std::string& where) {
    write(dir / "m.json", m);
    write(dir / "study.json", planted_study("m.json"));
    try {
      const Study s = read_study(dir / "study.json");
      CompareOptions o;
      o.output = dir / "out";
      o.progress = false;
      o.plots = false;
      std::string text;
      compare_study(s, o, text);
      FAIL("no error for " << id);
    } catch (const ricecal::Error& e) {
      CHECK(e.id() == id);
      CHECK_THAT(e.what(), Catch::Contains(where));
    }
  };
  json m = good;
  m["conditions"][0].erase("sd");
  m["conditions"][0]["n"] = 1;
  fails(m, "measurements.schema.111", "/conditions/0");
  m = good;
  m["conditions"][1]["covariates"]["moisture"] = 20;
  fails(m, "measurements.schema.107", "/conditions/1/covariates/moisture");
  m = good;
  m["covariates"][0]["setting"] = "/bending/loading_speed";
  fails(m, "measurements.schema.114", "/covariates/0/setting");
  m = good;
  m["conditions"][1]["covariates"]["speed"] = -1;  // the simulator needs a positive speed
  fails(m, "measurements.condition.120", "m.json:/conditions/1");
  m = good;
  m["conditions"] = json::array();
  fails(m, "measurements.schema.110", "/conditions");
  m = good;
  m["test"] = "bending";
  fails(m, "study.schema.111", "/measurements");
}

TEST_CASE("A study's effects block is checked against the simulator's effects", "[calibration]") {
  json s = planted_study("calibration/diagnosis/testdata/planted/rate.json");
  s["effects"] = {{"loading_rat", {{"strength_per_decade", 0.1}}}};
  CHECK_THROWS_WITH(
      StudyContext(parse_study(s, "s.json", "."), 1),
      Catch::StartsWith("[study.schema.107] /effects/loading_rat: no simulator of the study has the effect"));
  s["effects"] = {{"loading_rate", {{"strength_per_decade", 0.9}}}};
  CHECK_THROWS_WITH(
      StudyContext(parse_study(s, "s.json", "."), 1),
      Catch::StartsWith("[study.schema.104] /effects/loading_rate/strength_per_decade: 0.9 lies outside"));
  s["effects"] = {{"loading_rate", {{"per_decade", 0.1}}}};
  CHECK_THROWS_WITH(StudyContext(parse_study(s, "s.json", "."), 1),
                    Catch::StartsWith("[study.schema.108] /effects/loading_rate/per_decade"));
}

TEST_CASE("The self-test recovers planted effects on the planted_beam function", "[calibration]") {
  SelftestOptions o;
  o.test = "planted_beam";
  o.trials = 4;
  o.clean = 4;
  o.cross_validation = false;
  o.output = scratch("selftest");
  const Json r = run_selftest(o);
  CHECK(r["recovery_rate"].get<double>() >= 0.75);
  CHECK(r["false_alarm_rate"].get<double>() <= 0.25);
  CHECK(r["error_ratio_after_adding"].get<double>() <= 0.2);
}

TEST_CASE(
    "On bending-analytic the diagnosis names every planted parameter-transform effect and stays silent on clean data",
    "[calibration]") {
  SelftestOptions o;
  o.test = "bending-analytic";
  o.trials = 6;  // round robin over the plantable effects
  o.clean = 4;
  o.cross_validation = false;
  o.output = scratch("selftest-bending-analytic");
  const Json r = run_selftest(o);
  CHECK(r["failed_trials"].get<int>() == 0);
  REQUIRE(r["per_effect"].size() >= 2);
  for (auto it = r["per_effect"].begin(); it != r["per_effect"].end(); ++it) {
    INFO(it.key());
    CHECK((*it)["named"].get<int>() == (*it)["trials"].get<int>());
  }
  CHECK(r["false_alarm_rate"].get<double>() == 0);
  CHECK(r["error_ratio_after_adding"].get<double>() <= 0.2);
}
