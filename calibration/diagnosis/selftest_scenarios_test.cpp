// The scenario self-test: each truth law against a hand calculation, the drying series's
// correlation, the scoring of hand-made verdicts, and a small end-to-end run on
// bending-analytic whose measurements are checked against the truth's law evaluated here.
#include <unistd.h>
#include <catch2/catch.hpp>
#include <cmath>
#include <filesystem>
#include <fstream>

#include "calibration/diagnosis/selftest_scenarios.hpp"
#include "calibration/diagnosis/selftest_scoring.hpp"
#include "calibration/diagnosis/selftest_truths.hpp"
#include "calibration/error.hpp"

using namespace ricecal::calibration;
using Json = nlohmann::ordered_json;

namespace {
std::filesystem::path scratch(const std::string& name) {
  const auto p = std::filesystem::temp_directory_path() /
                 ("ricecal-selftest-scenarios-test-" + std::to_string(::getpid()) + "-" + name);
  std::filesystem::remove_all(p);
  return p;
}
Json read(const std::filesystem::path& p) {
  std::ifstream in(p);
  return Json::parse(in);
}
}  // namespace

TEST_CASE("The Zener rate law is 1 + a x (1 - exp(-1/x)), 1 for slow tests and 1 + a for fast ones", "[calibration]") {
  // x = v / v_c = 1: 1 + 0.5 (1 - e^-1) = 1 + 0.5 x 0.6321205588 = 1.3160602794.
  CHECK(zener_rate_factor(1e-3, 0.5, 1e-3) == Approx(1.3160602794).epsilon(1e-10));
  // x = 1e-3: 1 + 0.5 x 1e-3 (1 - e^-1000) = 1.0005.
  CHECK(zener_rate_factor(1e-6, 0.5, 1e-3) == Approx(1.0005).epsilon(1e-12));
  // x = 1000: x (1 - e^(-1/x)) = 1 - 1/(2x) + 1/(6x^2) - ... = 0.99950017: 1.499750083.
  CHECK(zener_rate_factor(1.0, 0.5, 1e-3) == Approx(1.4997500833).epsilon(1e-9));
  CHECK(zener_rate_factor(3e-3, 0.0, 1e-3) == 1.0);
}

TEST_CASE("The power rate, moisture and temperature laws agree with a hand calculation", "[calibration]") {
  CHECK(power_rate_factor(1e-2, 0.05, 1e-3) == Approx(1.1220184543).epsilon(1e-10));  // 10^0.05
  CHECK(power_rate_factor(1e-4, 0.05, 1e-3) == Approx(1 / 1.1220184543).epsilon(1e-10));
  CHECK(quadratic_moisture_factor(40, 0.8, 26, 28) == Approx(0.8));  // 1 - 0.8 (14/28)^2
  CHECK(quadratic_moisture_factor(26, 0.8, 26, 28) == 1.0);          // the maximum
  CHECK(quadratic_moisture_factor(12, 0.8, 26, 28) == Approx(0.8));  // symmetric about it
  CHECK(linear_moisture_factor(40, 0.01, 26) == Approx(0.86));       // 1 - 0.01 x 14
  CHECK(thermal_softening_factor(35, 0.01, 20) == Approx(0.85));     // 1 - 0.01 x 15
  CHECK(thermal_softening_factor(5, 0.01, 20) == Approx(1.15));
  TruthLaw l;
  CHECK(condition_factor(l, 1e-2, 40, 35) == 1.0);  // every law off
  l.rate_exponent = 0.05, l.moisture_per_pct = 0.01, l.softening_per_K = 0.01;
  CHECK(condition_factor(l, 1e-2, 40, 35) == Approx(1.1220184543 * 0.86 * 0.85).epsilon(1e-10));
}

TEST_CASE("A Weibull breaking force inverts its distribution and caps the specimen's peak", "[calibration]") {
  CHECK(weibull_breaking_force(std::exp(-1.0), 4, 12) == Approx(12));  // -ln U = 1: the scale
  CHECK(weibull_breaking_force(std::exp(-8.0), 3, 5) == Approx(10));   // 8^(1/3) = 2
  // P(F_b < lambda) = 1 - e^-1 = 0.6321 over a fine grid of U (the inversion's distribution).
  int below = 0;
  const int n = 100000;
  for (int i = 0; i < n; ++i) below += weibull_breaking_force((i + 0.5) / n, 5, 1) < 1 ? 1 : 0;
  CHECK(below / double(n) == Approx(1 - std::exp(-1.0)).margin(1e-4));
  TruthLaw l;
  l.weibull_modulus = 4, l.breaking_ratio = 1.2;
  // Peak at full descent 10 x 1 x (1 + 0.1 x 0.5) = 10.5; breaking at 12 (U = e^-1): 10.5.
  CHECK(specimen_peak(l, 10, 1, 0.1, 0.5, std::exp(-1.0)) == Approx(10.5));
  // -ln U = 0.0625: breaking at 12 x 0.0625^(1/4) = 6 < 10.5.
  CHECK(specimen_peak(l, 10, 1, 0.1, 0.5, std::exp(-0.0625)) == Approx(6));
  l.weibull_modulus = 0;  // no breaking
  CHECK(specimen_peak(l, 10, 1, 0.1, 0.5, std::exp(-0.0625)) == Approx(10.5));
}

TEST_CASE("Pearson's correlation agrees with a hand calculation", "[calibration]") {
  // x = 1, 2, 3; y = 2, 4, 7: sxy = 5, sxx = 2, syy = 114/9; r = 5 / sqrt(2 x 114/9) = 0.993399.
  CHECK(pearson_correlation({1, 2, 3}, {2, 4, 7}) == Approx(0.9933992678).epsilon(1e-9));
  CHECK(pearson_correlation({1, 2, 3}, {5, 5, 5}) == 0.0);
}

TEST_CASE(
    "The drying series moves moisture against the loading speed at |rho| >= 0.95, other scenarios draw "
    "them apart",
    "[calibration]") {
  for (int k = 1; k <= 30; ++k) {
    ricecal::calibration::detail::SelftestRng rng(100 + k);
    const ScenarioTrial t = draw_scenario_trial("drying_series", k, rng, 6, 10);
    std::vector<double> lv, m;
    for (const auto& c : t.conditions) {
      REQUIRE(c.speed_m_s >= 1e-4);
      REQUIRE(c.speed_m_s <= 1e-2);
      REQUIRE(c.moisture_pct >= 12);
      REQUIRE(c.moisture_pct <= 40);
      lv.push_back(std::log10(c.speed_m_s)), m.push_back(c.moisture_pct);
    }
    CHECK(pearson_correlation(lv, m) <= -0.95);  // fast tests on dry stalks
    CHECK(t.speed_moisture_rho == Approx(pearson_correlation(lv, m)));
    CHECK(t.truth.inseparable);
    CHECK(t.truth.planted == std::vector<std::string>{k % 2 ? "loading_rate" : "moisture"});
    CHECK(t.conditions.size() >= 6);
    CHECK(t.conditions.size() <= 10);
  }
  ricecal::calibration::detail::SelftestRng rng(3);
  const ScenarioTrial t = draw_scenario_trial("temperature", 1, rng, 6, 10);
  CHECK(t.temperature_measured);
  CHECK(t.truth.planted.empty());
  CHECK(t.law.softening_per_K >= 0.008);
  CHECK_FALSE(draw_scenario_trial("saturating_rate", 1, rng, 6, 10).temperature_measured);
  CHECK(draw_scenario_trial("rate_and_moisture", 1, rng, 6, 10).truth.planted ==
        std::vector<std::string>{"loading_rate", "moisture"});
  CHECK_THROWS_WITH(draw_scenario_trial("humidity", 1, rng, 6, 10),
                    Catch::Contains("selftest.input.605") && Catch::Contains("\"humidity\" is not a scenario"));
}

TEST_CASE("Hand-made verdicts are scored right, wrong name, missed, false alarm or ambiguity flagged",
          "[calibration]") {
  using O = SelftestOutcome;
  const ScenarioTruth clean{};
  CHECK(score_verdict(clean, {}, {}).outcome == O::right);
  CHECK(score_verdict(clean, {"moisture"}, {}).outcome == O::false_alarm);
  const auto flagged = score_verdict(clean, {}, {"loading_rate", "moisture"});
  CHECK(flagged.outcome == O::false_alarm);
  CHECK(flagged.ambiguity_flagged);

  const ScenarioTruth rate{{"loading_rate"}, {}, false};
  CHECK(score_verdict(rate, {"loading_rate"}, {}).outcome == O::right);
  CHECK(score_verdict(rate, {"moisture"}, {}).outcome == O::wrong_name);
  CHECK(score_verdict(rate, {"loading_rate", "moisture"}, {}).outcome == O::wrong_name);
  CHECK(score_verdict(rate, {}, {}).outcome == O::missed);
  CHECK(score_verdict(rate, {}, {"moisture", "loading_rate"}).outcome == O::ambiguous);
  CHECK(score_verdict(rate, {}, {"moisture", "bond_plasticity"}).outcome == O::wrong_name);
  // Kept before the ambiguity: an effect that was not planted is a wrong name.
  CHECK(score_verdict(rate, {"node_stiffening"}, {"moisture", "loading_rate"}).outcome == O::wrong_name);
  CHECK(score_verdict(rate, {"loading_rate"}, {"moisture", "loading_rate"}).outcome == O::ambiguous);

  const ScenarioTruth both{{"loading_rate", "moisture"}, {}, false};
  CHECK(score_verdict(both, {"moisture", "loading_rate"}, {}).outcome == O::right);  // order is free
  CHECK(score_verdict(both, {"loading_rate"}, {}).outcome == O::missed);
  CHECK(score_verdict(both, {"loading_rate", "node_stiffening"}, {}).outcome == O::wrong_name);

  const ScenarioTruth drying{{"loading_rate"}, {}, true};
  CHECK(score_verdict(drying, {}, {"loading_rate", "moisture"}).outcome == O::right);
  const auto confident = score_verdict(drying, {"loading_rate"}, {});
  CHECK(confident.outcome == O::wrong_name);  // a confident name the data cannot support
  CHECK(confident.named_planted);
  CHECK(score_verdict(drying, {}, {}).outcome == O::missed);

  const ScenarioTruth scatter{{"bond_strength_scatter"}, {{}}, false};
  CHECK(score_verdict(scatter, {}, {}).outcome == O::right);
  CHECK(score_verdict(scatter, {"bond_strength_scatter"}, {}).outcome == O::right);
  CHECK(score_verdict(scatter, {"moisture"}, {}).outcome == O::wrong_name);

  // From a diagnosis's verdict.
  const Json d = {{"verdict",
                   {{"missing_effect", nullptr},
                    {"missing_effects", Json::array()},
                    {"ambiguous_with", {"loading_rate", "moisture"}}}}};
  const auto s = score_diagnosis(drying, d);
  CHECK(s.outcome == O::right);
  CHECK(s.ambiguous_with == std::vector<std::string>{"loading_rate", "moisture"});
  const Json named = {{"verdict", {{"missing_effects", {{{"effect", "moisture"}}}}, {"ambiguous_with", nullptr}}}};
  CHECK(score_diagnosis(rate, named).outcome == O::wrong_name);

  ScenarioTally t;
  t.add(score_verdict(rate, {"loading_rate"}, {}), false, true);
  t.add(score_verdict(rate, {}, {"moisture", "loading_rate"}), false);
  t.add(score_verdict(rate, {}, {}), true);
  const Json tj = to_json(t);
  CHECK(tj["trials"] == 3);
  CHECK(tj["right"] == 1);
  CHECK(tj["ambiguous"] == 1);
  CHECK(tj["ambiguity_flagged"] == 1);
  CHECK(tj["missed"] == 1);
  CHECK(tj["failed"] == 1);
  CHECK(tj["right_within_noise"] == 1);
  const Json result = {
      {"test", "bending-analytic"},
      {"seed", 1},
      {"trials_per_scenario", 3},
      {"scenarios", {{{"scenario", "saturating_rate"}, {"counts", tj}, {"named_counts", {{"loading_rate", 1}}}}}}};
  CHECK_THAT(scenario_table_markdown(result),
             Catch::Contains("| saturating_rate | 3 | 1 | 0 | 1 | 0 | 1 | 1 | 1 | 1 | loading_rate 1 |"));
}

TEST_CASE("A scenario self-test on bending-analytic writes measurements that follow the truth's law", "[calibration]") {
  ScenarioSelftestOptions o;
  o.scenarios = {"saturating_rate", "temperature"};
  o.trials = 1;
  o.jobs = 1;
  o.cross_validation = false;
  o.min_conditions = o.max_conditions = 5;  // few runs: the default suite's budget
  o.output = scratch("analytic");
  const Json r = run_scenario_selftest(o);
  REQUIRE(r["format"] == "ricecal-selftest-scenarios/1");
  REQUIRE(r["scenarios"].size() == 2);
  for (const auto& s : r["scenarios"]) {
    const Json& c = s["counts"];
    CHECK(c["right"].get<int>() + c["wrong_name"].get<int>() + c["missed"].get<int>() + c["false_alarm"].get<int>() +
              c["ambiguous"].get<int>() ==
          1);
    CHECK(c["failed"] == 0);
    const std::string name = s["scenario"].get<std::string>();
    const auto dir = o.output / name / "trial-001";
    const Json truth = read(dir / "truth.json"), m = read(dir / "measurements.json");
    REQUIRE(m["conditions"].size() == truth["model_peak_N"].size());
    for (std::size_t k = 0; k < m["conditions"].size(); ++k) {
      const Json& cond = m["conditions"][k];
      const double v = cond["covariates"]["loading_speed_m_s"].get<double>();
      // The law evaluated here by hand from the truth's parameters.
      double f = 1;
      if (name == "saturating_rate") {
        const double a = truth["law"]["zener_rate"]["stiffening"].get<double>();
        const double x = v / truth["law"]["zener_rate"]["critical_speed_m_s"].get<double>();
        f = 1 + a * x * (1 - std::exp(-1 / x));
      } else {
        const double t = cond["covariates"]["temperature_C"].get<double>();
        f = 1 - truth["law"]["thermal_softening"]["per_K"].get<double>() * (t - 20);
      }
      double mean = 0;
      const auto& reps = cond["replicates"];
      for (const auto& y : reps) mean += y.get<double>() / reps.size();
      // The mean of n specimens with a noise cv lies within 5 cv / sqrt(n) of the truth.
      const double expected = truth["model_peak_N"][k].get<double>() * f;
      CHECK(std::abs(mean / expected - 1) < 5 * truth["noise_cv"].get<double>() / std::sqrt(double(reps.size())));
    }
  }
  CHECK(std::filesystem::exists(o.output / "selftest-scenarios.md"));
  std::filesystem::remove_all(o.output);
}
