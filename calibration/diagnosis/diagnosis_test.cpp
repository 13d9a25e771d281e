// compare and diagnose on the planted_beam test function (calibration/study/analytic_simulator.hpp),
// whose effects have a known form: the score statistic and the χ² drop against a hand
// computation, the planted effect named and clean data left alone, add-and-watch, and bad
// measurement datasets refused with the JSON path.
#include <gsl/gsl_cdf.h>
#include <gsl/gsl_randist.h>
#include <unistd.h>
#include <catch2/catch.hpp>

#include "tests/scratch_dir.hpp"
#include <cmath>
#include <filesystem>
#include <fstream>
#include <functional>

#include "calibration/diagnosis/compare_study.hpp"
#include "calibration/diagnosis/diagnosis.hpp"
#include "calibration/diagnosis/effect_refit.hpp"
#include "calibration/diagnosis/selftest.hpp"
#include "calibration/error.hpp"
#include "calibration/study/study.hpp"

using namespace ricecal::calibration;
using Json = nlohmann::ordered_json;
using nlohmann::json;

namespace {

std::filesystem::path scratch(const std::string& name) {
  return ricecal::testing::scratch_dir("diagnosis-test", name, ricecal::testing::Scratch::created);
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

// Several covariates: each condition's covariates an object with one value per name.
void write_planted_many(const std::filesystem::path& dir, const json& covariates, const json& conditions) {
  write(dir / "m.json", {{"format", "ricecal-measurements/1"},
                         {"test", "planted_beam"},
                         {"response", "peak_force_N"},
                         {"unit", "N"},
                         {"covariates", covariates},
                         {"conditions", conditions}});
  write(dir / "study.json", planted_study("m.json"));
}

const json kSpeed = {{"name", "loading_speed_m_s"}, {"unit", "m/s"}, {"setting", "/bending/loading_speed_m_s"}};
const json kMoisture = {{"name", "moisture_content_pct"}, {"unit", "%"}};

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
  // planted_beam with only the loading rate: f_i = s·(1 + c·L_i), L_i = log10(v_i/1.667e-4). The
  // fits minimise the specimen-adjusted χ²: z_i = √w_i (y_i − f_i) (w = 1/SE²) mapped through
  // Student's t with n_i − 1 df to the normal quantile of the same tail probability,
  // a(z) = Φ⁻¹(F_t(z)). Computed here apart from the code: ŝ by golden-section search on
  // Σ a(√w(y − s))²; at ŝ the adjusted residuals r̃_i = a(z_i) and their sensitivities to s and
  // c (chain rule, a'(z) = f_t(z)/φ(a(z))): J_i = a'_i √w_i, g_i = a'_i √w_i ŝ L_i; then
  //   LM = (gᵀMr̃)²/(gᵀMg), M = I − J Jᵀ/JᵀJ, one-step estimate gᵀMr̃/(gᵀMg),
  // and since s + s·c·L is the straight line a + b·L, the refit's χ² is min over (a, b) of
  // Σ a(√w(y − a − bL))², found by nested golden sections.
  const auto dir = scratch("hand");
  const std::vector<double> v = {1e-5, 1e-4, 1e-3, 1e-2}, y = {1.10, 1.02, 1.21, 1.25}, sd = {0.05, 0.08, 0.06, 0.1};
  const std::vector<int> n = {4, 4, 9, 4};
  json conds = json::array();
  for (std::size_t i = 0; i < v.size(); ++i)
    conds.push_back({{"covariates", {{"speed", v[i]}}}, {"mean", y[i]}, {"sd", sd[i]}, {"n", n[i]}});
  write_planted(dir, {{"name", "speed"}, {"unit", "m/s"}, {"setting", "/bending/loading_speed_m_s"}}, conds);
  std::vector<double> w, L;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const double se = sd[i] / std::sqrt(n[i]);
    w.push_back(1 / (se * se));
    L.push_back(std::log10(v[i] / 1.667e-4));
  }
  auto adjust = [&](double z, std::size_t i) {
    const double nu = n[i] - 1.0;
    return z > 0 ? -gsl_cdf_ugaussian_Pinv(gsl_cdf_tdist_Q(z, nu)) : gsl_cdf_ugaussian_Pinv(gsl_cdf_tdist_P(z, nu));
  };
  auto chi2_line = [&](double a, double b) {
    double c2 = 0;
    for (std::size_t i = 0; i < v.size(); ++i) c2 += std::pow(adjust(std::sqrt(w[i]) * (y[i] - a - b * L[i]), i), 2);
    return c2;
  };
  auto golden = [](double lo, double hi, const std::function<double(double)>& f) {
    const double r = (std::sqrt(5.0) - 1) / 2;
    for (int k = 0; k < 100; ++k) {
      const double x1 = hi - r * (hi - lo), x2 = lo + r * (hi - lo);
      (f(x1) < f(x2) ? hi : lo) = f(x1) < f(x2) ? x2 : x1;
    }
    return 0.5 * (lo + hi);
  };
  const double s_hat = golden(0.8, 1.5, [&](double a) { return chi2_line(a, 0); });
  const double chi2 = chi2_line(s_hat, 0);
  double jj = 0, jg = 0, jr = 0, gg = 0, gr = 0;
  for (std::size_t i = 0; i < v.size(); ++i) {
    const double z = std::sqrt(w[i]) * (y[i] - s_hat), za = adjust(z, i);
    const double slope = gsl_ran_tdist_pdf(z, n[i] - 1.0) / gsl_ran_ugaussian_pdf(za);
    const double J = slope * std::sqrt(w[i]), g = J * s_hat * L[i];
    jj += J * J, jg += J * g, jr += J * za, gg += g * g, gr += g * za;
  }
  const double gmr = gr - jg * jr / jj, gmg = gg - jg * jg / jj;
  const double lm = gmr * gmr / gmg;
  double b_hat = 0;
  const double a_hat = golden(0.5, 2.0, [&](double a) {
    b_hat = golden(-0.5, 0.5, [&](double b) { return chi2_line(a, b); });
    return chi2_line(a, b_hat);
  });
  b_hat = golden(-0.5, 0.5, [&](double b) { return chi2_line(a_hat, b); });
  const double chi2_refit = chi2_line(a_hat, b_hat);
  const Json d = diagnose_file(dir / "study.json", "hand-out", false);
  // The fit stops at a relative χ² change of 1e-8 per step, a few 1e-6 above the minimum.
  CHECK(d["fit_before"]["chi2"].get<double>() == Approx(chi2).epsilon(1e-5));
  const Json& c = candidate(d, "loading_rate");
  // The fit's Jacobian is a forward difference of the adjusted residuals (step 0.0075 in s,
  // where a(z) curves): the projection agrees to a few parts in a thousand.
  CHECK(c["lm"].get<double>() == Approx(lm).epsilon(5e-3));
  CHECK(c["predicted_chi2_drop"].get<double>() == Approx(lm).epsilon(5e-3));
  REQUIRE(c.contains("actual_chi2_drop"));
  CHECK(c["actual_chi2_drop"].get<double>() == Approx(chi2 - chi2_refit).epsilon(1e-4));
  CHECK(c["parameters"]["strength_per_decade"]["value"].get<double>() == Approx(b_hat / a_hat).epsilon(1e-3));
  // b/a = c: the one-step estimate gᵀMr̃/(gᵀMg).
  CHECK(c["one_step_estimate"][0].get<double>() == Approx(gmr / gmg).epsilon(5e-3));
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

TEST_CASE("Two effects acting at once are both named by the forward selection", "[calibration]") {
  // The truth, written apart from planted_beam's linear laws: a saturating rate law
  // 1 + 0.30·(1 − e^(−L/2)) in L = log10(v/1.667e-4) and a quadratic moisture law
  // 1 − 0.012·(w − 30) − 2e-5·(w − 30)², at eight conditions whose speed and moisture vary
  // independently. Neither effect alone brings the fit within the noise.
  const auto dir = scratch("two-effects");
  const std::vector<double> Ls = {0.0, 0.35, 0.7, 1.05, 1.4, 1.75, 2.1, 2.45};
  const std::vector<double> ws = {30, 16, 40, 22, 36, 14, 26, 34};
  json conds = json::array();
  for (std::size_t i = 0; i < Ls.size(); ++i) {
    const double rate = 1 + 0.30 * (1 - std::exp(-Ls[i] / 2)), dw = ws[i] - 30;
    const double wet = 1 - 0.012 * dw - 2e-5 * dw * dw;
    conds.push_back({{"covariates", {{"loading_speed_m_s", 1.667e-4 * std::pow(10.0, Ls[i])},
                                     {"moisture_content_pct", ws[i]}}},
                     {"mean", 1.3 * rate * wet},
                     {"sd", 0.03},
                     {"n", 6}});
  }
  write_planted_many(dir, json::array({kSpeed, kMoisture}), conds);
  const Json d = diagnose_file(dir / "study.json", "two-effects-out");
  INFO(d["verdict"].dump(1));
  const Json& v = d["verdict"];
  REQUIRE(v["missing_effects"].size() == 2);
  std::vector<std::string> named;
  for (const auto& k : v["missing_effects"]) named.push_back(k["effect"].get<std::string>());
  CHECK(std::find(named.begin(), named.end(), "loading_rate") != named.end());
  CHECK(std::find(named.begin(), named.end(), "moisture") != named.end());
  CHECK(v["missing_effect"] == v["missing_effects"][0]["effect"]);
  CHECK(v["explains_misfit"] == true);
  CHECK(v["ambiguous_with"].is_null());
  // Each alone: significant but not within the noise (what the one-effect diagnosis missed).
  for (const char* e : {"loading_rate", "moisture"}) {
    INFO(e);
    CHECK(candidate(d, e)["within_noise_after"] == false);
  }
  // Each kept effect passed the backward check, and the signs follow the truth: faster is
  // stronger, wetter is weaker.
  for (const auto& k : v["missing_effects"]) CHECK(k["backward_check"]["kept"] == true);
  for (const auto& k : v["missing_effects"]) {
    if (k["effect"] == "loading_rate") CHECK(k["parameters"]["strength_per_decade"]["value"].get<double>() > 0);
    if (k["effect"] == "moisture") CHECK(k["parameters"]["strength_per_pct"]["value"].get<double>() < 0);
  }
  CHECK(d["fit_after"]["p"].get<double>() >= 0.05);
  CHECK_THAT(v["words"].get<std::string>(), Catch::Contains("missing effects"));
}

TEST_CASE("An effect that explains part of the misfit is named as the next one to add", "[calibration]") {
  // Moisture acts as planted_beam's law (−1 %/% about 30 %); a temperature no effect reads
  // adds 0.3 % per °C. One loading speed: loading_rate cannot act.
  const auto dir = scratch("next-effect");
  const std::vector<double> ws = {14, 20, 26, 32, 38, 44, 18, 40}, Ts = {10, 30, 15, 35, 12, 28, 22, 20};
  json conds = json::array();
  for (std::size_t i = 0; i < ws.size(); ++i)
    conds.push_back({{"covariates", {{"moisture_content_pct", ws[i]}, {"temperature_C", Ts[i]}}},
                     {"mean", 1.0 * (1 - 0.01 * (ws[i] - 30)) * (1 + 0.003 * (Ts[i] - 20))},
                     {"sd", 0.02},
                     {"n", 8}});
  write_planted_many(dir, json::array({kMoisture, {{"name", "temperature_C"}, {"unit", "C"}}}), conds);
  const Json d = diagnose_file(dir / "study.json", "next-effect-out");
  INFO(d["verdict"].dump(1));
  CHECK(d["verdict"]["next_effect"] == "moisture");
  CHECK(d["verdict"]["explains_misfit"] == false);
  CHECK_THAT(d["verdict"]["words"].get<std::string>(), Catch::StartsWith("add moisture first, then diagnose again"));
  CHECK(d["fit_after"]["p"].get<double>() < 0.05);
}

TEST_CASE("A fold of the cross-validation is the fit without its condition", "[calibration]") {
  // The fit of the strength alone to conditions with one σ is their mean, so the fold of each
  // condition predicts the mean of the others: its held-out error is checked against that.
  const auto dir = scratch("cv");
  const std::vector<double> y = {1.0, 1.1, 0.95, 1.05, 1.02};
  json conds = json::array();
  for (std::size_t i = 0; i < y.size(); ++i)
    conds.push_back({{"covariates", {{"moisture_content_pct", 30.0}}}, {"mean", y[i]}, {"sd", 0.05}, {"n", 1}});
  write_planted(dir, kMoisture, conds);
  const Study st = read_study(dir / "study.json");
  CompareOptions o;
  o.output = scratch("cv-out");
  o.progress = false;
  o.plots = false;
  o.jobs = 1;
  StudySession session(st, o);
  const auto obs = study_observations(st);
  ConditionFitSpec spec;
  spec.factors = session.calibrated_factors();
  spec.base = session.calibrated_point();
  spec.sigma.assign(obs.size(), 0.05);
  spec.seeds = condition_seeds(st);
  spec.specimen_adjusted = true;
  ModelFit m{spec, fit_to_conditions(session.context(), obs, spec), {}, {}, {}, {}, spec.base};
  const auto cv = cross_validate(session.context(), obs, m);
  double ss = 0;
  for (std::size_t h = 0; h < y.size(); ++h) {
    double sum = 0;
    for (std::size_t i = 0; i < y.size(); ++i) sum += i == h ? 0 : y[i];
    ss += std::pow((y[h] - sum / 4) / 0.05, 2);
  }
  REQUIRE(cv.cv_rms);
  CHECK(*cv.cv_rms == Approx(std::sqrt(ss / 5)).epsilon(1e-6));
}

namespace {

// A drying series: the slow tests on wet stalks, the fast ones on dry (speed and moisture
// move together). The truth, written here: only moisture acts, 1.2·(1 − 0.011·(w − 30)) with
// a slight curvature 3e-5·(w − 30)² that planted_beam's linear law does not have.
double drying_truth(double w) { return 1.2 * (1 - 0.011 * (w - 30) + 3e-5 * (w - 30) * (w - 30)); }
json drying_series() {
  json conds = json::array();
  const std::vector<double> jitter = {0.02, -0.03, 0.01, 0.03, -0.02, 0.0, -0.01, 0.02};
  for (int k = 0; k < 8; ++k) {
    const double w = 40 - 3.2 * k, L = 0.3 * k + jitter[static_cast<std::size_t>(k)];
    conds.push_back({{"covariates", {{"loading_speed_m_s", 1.667e-4 * std::pow(10.0, L)}, {"moisture_content_pct", w}}},
                     {"mean", drying_truth(w)},
                     {"sd", 0.04},
                     {"n", 6}});
  }
  return conds;
}

}  // namespace

TEST_CASE("A drying series whose speed and moisture move together is reported as ambiguous", "[calibration]") {
  const json conds = drying_series();
  // The covariates' correlation (log10 speed against moisture) is beyond 0.95 in magnitude.
  double sx = 0, sy = 0, sxx = 0, syy = 0, sxy = 0;
  for (const auto& c : conds) {
    const double x = std::log10(c["covariates"]["loading_speed_m_s"].get<double>()),
                 y = c["covariates"]["moisture_content_pct"].get<double>();
    sx += x, sy += y, sxx += x * x, syy += y * y, sxy += x * y;
  }
  const double m = 8, rho = (sxy - sx * sy / m) / std::sqrt((sxx - sx * sx / m) * (syy - sy * sy / m));
  REQUIRE(std::abs(rho) >= 0.95);
  const auto dir = scratch("drying");
  write_planted_many(dir, json::array({kSpeed, kMoisture}), conds);
  const Json d = diagnose_file(dir / "study.json", "drying-out");
  INFO(d["verdict"].dump(1));
  const Json& v = d["verdict"];
  CHECK(v["missing_effect"].is_null());
  REQUIRE(v["ambiguous_with"].is_array());
  std::vector<std::string> rivals;
  for (const auto& r : v["ambiguous_with"]) rivals.push_back(r.get<std::string>());
  CHECK(std::find(rivals.begin(), rivals.end(), "loading_rate") != rivals.end());
  CHECK(std::find(rivals.begin(), rivals.end(), "moisture") != rivals.end());
  CHECK_THAT(v["words"].get<std::string>(), Catch::Contains("these conditions cannot tell them apart"));
  // Both refits alone are within the noise: neither is preferred by the data.
  for (const auto& f : d["ambiguity"]["fits"]) CHECK(f["within_noise_after"] == true);
}

TEST_CASE("Measuring the proposed discriminating conditions resolves the drying series to the true effect",
          "[calibration]") {
  json conds = drying_series();
  const auto dir = scratch("drying-design");
  write_planted_many(dir, json::array({kSpeed, kMoisture}), conds);
  const Json d = diagnose_file(dir / "study.json", "drying-design-out");
  const Json& proposed = d["verdict"]["discriminating_conditions"];
  INFO(d["verdict"].dump(1));
  REQUIRE(proposed.is_array());
  REQUIRE_FALSE(proposed.empty());
  CHECK(proposed.size() <= 3);
  for (const auto& p : proposed) {
    // Inside the measured box, and predicted apart by more than a few standard errors.
    const double v = p["covariates"]["loading_speed_m_s"].get<double>(),
                 w = p["covariates"]["moisture_content_pct"].get<double>();
    CHECK(v >= 1.667e-4 * std::pow(10.0, 0.02) * (1 - 1e-9));
    CHECK(v <= 1.667e-4 * std::pow(10.0, 2.12) * (1 + 1e-9));
    CHECK(w >= 17.6 - 1e-9);
    CHECK(w <= 40 + 1e-9);
    CHECK(p["separation_se"].get<double>() > 2);
    // The separation is the rivals' predictions apart in the stated standard error.
    CHECK(p["separation_se"].get<double>() ==
          Approx(std::abs(p["predicted"]["loading_rate"].get<double>() - p["predicted"]["moisture"].get<double>()) /
                 p["standard_error"].get<double>()));
    // Measured from the truth (moisture only), with the series' noise.
    conds.push_back({{"covariates", p["covariates"]}, {"mean", drying_truth(w)}, {"sd", 0.04}, {"n", 6}});
  }
  const auto dir2 = scratch("drying-resolved");
  write_planted_many(dir2, json::array({kSpeed, kMoisture}), conds);
  const Json r = diagnose_file(dir2 / "study.json", "drying-resolved-out");
  INFO(r["verdict"].dump(1));
  CHECK(r["verdict"]["missing_effect"] == "moisture");
  CHECK(r["verdict"]["ambiguous_with"].is_null());
}

TEST_CASE("Compare counts a factor calibrated by no stage of the study in its degrees of freedom", "[calibration]") {
  // As Table A8: the strength calibrated elsewhere, the study only verifies it at a point;
  // the χ² test of the 4 conditions then has 4 − 1 dof.
  const auto dir = scratch("dof");
  json conds = json::array();
  for (double w : {20.0, 25.0, 30.0, 35.0})
    conds.push_back({{"covariates", {{"moisture_content_pct", w}}}, {"mean", 1.0}, {"sd", 0.05}, {"n", 5}});
  write_planted(dir, kMoisture, conds);
  json s = planted_study("m.json");
  s["stages"] = {{{"kind", "verification"}, {"point", {{"strength", 1.02}}}, {"runs", 1}}};
  write(dir / "study.json", s);
  CompareOptions o;
  o.output = scratch("dof-out");
  o.progress = false;
  o.plots = false;
  o.jobs = 1;
  std::string text;
  const Json c = compare_study(read_study(dir / "study.json"), o, text);
  CHECK(c["fit"]["dof"].get<int>() == 3);
}

TEST_CASE("A candidate reading a covariate the measurements lack is not run and names the covariate",
          "[calibration]") {
  // planted_beam's moisture reads /covariates/moisture_content_pct and keeps its reference
  // (30 %) without it: with only loading speeds measured, its sensitivities would be zero.
  const auto dir = scratch("no-moisture");
  json conds = json::array();
  const std::vector<double> v = {1e-5, 1e-4, 1e-3, 1e-2}, y = {1.0, 1.1, 1.2, 1.3};
  for (std::size_t i = 0; i < v.size(); ++i)
    conds.push_back({{"covariates", {{"loading_speed_m_s", v[i]}}}, {"mean", y[i]}, {"sd", 0.05}, {"n", 5}});
  write_planted(dir, kSpeed, conds);
  const Study st = read_study(dir / "study.json");
  Candidate moisture;
  moisture.reads = {"moisture_content_pct"};
  Candidate rate;
  rate.reads = {"/bending/loading_speed_m_s"};
  CHECK(missing_covariates(st, moisture) == std::vector<std::string>{"moisture_content_pct"});
  CHECK(missing_covariates(st, rate).empty());
  const Json d = diagnose_file(dir / "study.json", "no-moisture-out", false);
  const Json& c = candidate(d, "moisture");
  CHECK_FALSE(c["testable"].get<bool>());
  CHECK_THAT(c["reason"].get<std::string>(), Catch::Contains("moisture_content_pct"));
  CHECK(candidate(d, "loading_rate")["testable"].get<bool>());
}

TEST_CASE("A fitted factor's sensitivity step follows the fit's step when one is given", "[calibration]") {
  // A log factor over 0.01-0.2 at 0.035: the fit codes log10 over ±5 half ranges, half range
  // (log10 0.2 − log10 0.01)/2 = 0.65051; relative_step 0.02 of the 10-half-range box is
  // 0.13010 decades, so the step is 0.035·(10^0.13010 − 1) = 0.012225 (by hand).
  StudyFactor f;
  f.name = "bond_stress";
  f.low = 0.01;
  f.high = 0.2;
  f.log = true;
  ConditionFitSpec spec;
  spec.options.relative_step = 0.02;
  CHECK(factor_sensitivity_step(f, 0.035, spec) == Approx(1e-3 * 0.19));
  spec.options.stop_below_step = true;
  CHECK(factor_sensitivity_step(f, 0.035, spec) == Approx(0.035 * (std::pow(10.0, 0.2 * 0.650515) - 1)).epsilon(1e-6));
  CHECK(factor_sensitivity_step(f, 0.035, spec) == Approx(0.012225).epsilon(1e-4));
  // A linear factor 0-2 with a physical limit at 0: the box is clipped to [−1, 5] half ranges.
  StudyFactor g;
  g.name = "friction";
  g.low = 0;
  g.high = 2;
  g.limit_low = 0;
  CHECK(factor_sensitivity_step(g, 0.5, spec) == Approx(0.02 * 6 * 1.0));
}
