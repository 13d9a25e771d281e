// Fits whose data leave some statistics undefined say so in words: a constant response, a
// saturated model, a run with leverage 1, a model that reproduces every run exactly. The
// undefined values are NaN inside doe (never a negative SS, an infinite R² or a "not
// significant" F), with the reason in FitStatistics::undefined, AnovaTable::test_note,
// Fit::inference_note and Fit::warnings.
#include <catch2/catch.hpp>

#include <cmath>

#include "doe/box_behnken.hpp"
#include "doe/factorial.hpp"
#include "doe/fit.hpp"
#include "doe/report.hpp"

using namespace ricecal::doe;

namespace {
bool mentions(const std::vector<std::string>& lines, const std::string& text) {
  for (const auto& l : lines)
    if (l.find(text) != std::string::npos) return true;
  return false;
}
}  // namespace

TEST_CASE("A constant response has no model SS, no F, no R² and says that it is constant", "[doe]") {
  const Design d = box_behnken(default_coding(3), 5);
  const Fit f = fit_model(Model::quadratic(3), d, Eigen::VectorXd::Constant(17, 5.2));
  CHECK(f.constant_response);
  CHECK(f.anova.row("Model")->ss == 0.0);
  for (const auto& r : f.anova.rows) {
    CHECK(r.ss >= 0.0);
    CHECK_FALSE(r.f.has_value());
    CHECK_FALSE(r.p.has_value());
  }
  CHECK_THAT(f.anova.test_note, Catch::Contains("the response is constant"));
  for (const char* s : {"r2", "adj_r2", "pred_r2", "adeq_precision"}) {
    INFO(s);
    REQUIRE(f.statistics.undefined.count(s) == 1);
    CHECK_THAT(f.statistics.undefined.at(s), Catch::Contains("constant (every run is 5.2)"));
  }
  CHECK(std::isnan(f.statistics.r2));
  CHECK(f.statistics.std_dev == 0.0);
  CHECK(f.beta(0) == Approx(5.2));
  for (Eigen::Index j = 1; j < f.beta.size(); ++j) CHECK(f.beta(j) == 0.0);
  CHECK(std::isnan(f.coefficients[1].t));
  CHECK_THAT(f.inference_note, Catch::Contains("constant"));
  CHECK(mentions(f.warnings, "the response is constant (every run is 5.2)"));
  // The page says it in words and prints no "inf", "nan" or "not significant".
  const std::string page = format_anova(f) + format_fit_statistics(f) + format_coefficients(f) + format_warnings(f);
  CHECK_THAT(page, Catch::Contains("the response is constant") && Catch::Contains("N/A"));
  CHECK_THAT(page, !Catch::Contains("inf") && !Catch::Contains("nan") && !Catch::Contains("significant"));
}

TEST_CASE("A response constant to within rounding counts as constant", "[doe]") {
  const Design d = full_factorial(default_coding(2), 2);
  Eigen::VectorXd y = Eigen::VectorXd::Constant(6, 0.3);
  y(2) = 0.1 + 0.2;  // 0.30000000000000004
  const Fit f = fit_model(Model::linear(2), d, y);
  CHECK(f.constant_response);
  CHECK(f.statistics.undefined.count("r2") == 1);
  y(2) = 0.3 * (1 + 1e-12);  // a real (tiny) variation is fitted
  CHECK_FALSE(fit_model(Model::linear(2), d, y).constant_response);
}

TEST_CASE("A saturated model says that it has no residual degrees of freedom", "[doe]") {
  const Design d = full_factorial(default_coding(2));
  Eigen::VectorXd y(4);
  y << 1.0, 2.5, 3.0, 6.5;
  const Fit f = fit_model(Model::two_factor_interaction(2), d, y);
  CHECK(f.saturated());
  CHECK(f.statistics.r2 == Approx(1.0));
  for (const char* s : {"std_dev", "cv_pct", "adj_r2", "pred_r2", "press", "adeq_precision"}) {
    INFO(s);
    REQUIRE(f.statistics.undefined.count(s) == 1);
    CHECK_THAT(f.statistics.undefined.at(s), Catch::Contains("saturated: 4 runs for 4 terms"));
  }
  CHECK_THAT(f.anova.test_note, Catch::Contains("saturated"));
  CHECK_THAT(f.inference_note, Catch::Contains("saturated"));
  CHECK(std::isnan(f.coefficients[1].std_error));
  CHECK(mentions(f.warnings, "no residual degrees of freedom"));
  CHECK_THAT(format_fit_statistics(f), Catch::Contains("N/A") && Catch::Contains("saturated"));
}

TEST_CASE("A run with leverage 1 makes PRESS undefined and is named", "[doe]") {
  // Factor A moves only in run 4: that run alone determines the A coefficient.
  Eigen::MatrixXd x(5, 2);
  x << 0, 0, 0, 0, 0, 0, 1, 0, 0, 1;
  Eigen::VectorXd y(5);
  y << 1.0, 1.2, 0.9, 3.0, 2.0;
  const Fit f = fit_model(Model::linear(2), x, y);
  CHECK(f.df_residual == 2);
  CHECK(f.diagnostics.leverage(3) == Approx(1.0));
  CHECK(f.diagnostics.leverage(4) == Approx(1.0));
  REQUIRE(f.statistics.undefined.count("press") == 1);
  CHECK_THAT(f.statistics.undefined.at("pred_r2"), Catch::Contains("runs 4, 5 have leverage 1"));
  CHECK(std::isnan(f.statistics.press));
  CHECK(f.statistics.std_dev > 0.0);  // the rest of the fit is defined
  CHECK(f.statistics.undefined.count("r2") == 0);
  CHECK(mentions(f.warnings, "leverage 1"));
}

TEST_CASE("A model that reproduces every run exactly has no F or t", "[doe]") {
  const Design d = full_factorial(default_coding(2), 2);
  Eigen::VectorXd y(6);
  for (Eigen::Index i = 0; i < 6; ++i) y(i) = 3.0 + 0.5 * d.coded(i, 0) - 0.25 * d.coded(i, 1);
  const Fit f = fit_model(Model::linear(2), d, y);
  CHECK(f.df_residual == 3);
  CHECK(f.exact_fit);  // the residual is round-off (~1e-15), which an F of ~1e29 would only measure
  CHECK_THAT(f.anova.test_note, Catch::Contains("residual is zero to within rounding"));
  CHECK_FALSE(f.anova.row("Model")->f.has_value());
  CHECK(std::isnan(f.coefficients[1].t));
  CHECK(f.statistics.undefined.count("adeq_precision") == 1);
  CHECK(f.beta(1) == Approx(0.5));
  y(0) += 1e-9;  // a real residual is tested as usual
  CHECK(fit_model(Model::linear(2), d, y).anova.row("Model")->f.has_value());
}
