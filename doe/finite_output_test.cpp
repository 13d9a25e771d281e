// No number that is not one in what doe computes or lays out: responses whose squares leave
// the range of a double are refused naming the run, a design level beyond it is refused
// naming the factor, the text layouts print N/A for an undefined value (with the reason
// where they have one) and refuse an equation whose coefficient is not a number.
#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

#include "doe/coding.hpp"
#include "doe/design_by_name.hpp"
#include "doe/design_writer.hpp"
#include "doe/factorial.hpp"
#include "doe/fit.hpp"
#include "doe/report.hpp"
#include "doe/testdata/test_support.hpp"

using namespace ricecal::doe;
using ricecal::doe::testing::error_id;

namespace {
// A 2^2 factorial with 3 centre points and a response scaled by `scale`.
Fit small_fit(double scale, const Model& model = Model::two_factor_interaction(2)) {
  const Design d = full_factorial(default_coding(2), 3);
  Eigen::VectorXd y(7);
  y << 1.0, 2.1, 2.9, 4.2, 2.5, 2.6, 2.4;
  return fit_model(model, d, scale * y);
}

// Words that are a printed non-number: nan, -nan, inf, -inf (not "infinite", "information").
bool prints_non_number(const std::string& s) {
  for (const char* w : {"nan", "inf", "NaN", "Infinity"}) {
    const std::string word(w);
    for (std::size_t at = s.find(word); at != std::string::npos; at = s.find(word, at + 1)) {
      const bool before = at == 0 || !std::isalpha(static_cast<unsigned char>(s[at - 1]));
      const std::size_t end = at + word.size();
      const bool after = end == s.size() || !std::isalpha(static_cast<unsigned char>(s[end]));
      if (before && after) return true;
    }
  }
  return false;
}
}  // namespace

TEST_CASE("Responses whose squares overflow or underflow a double are refused, naming the run or the spread", "[doe]") {
  CHECK_NOTHROW(small_fit(1e140));  // 4.2e140: squares 1.8e281, sums of 7 of them are finite
  std::string what;
  CHECK(error_id([] { small_fit(1e200); }, &what) == "doe.fit.208");
  CHECK_THAT(what, Catch::Contains("run 4: response 4.2e+200 is beyond ±1e150") && Catch::Contains("larger unit"));
  CHECK(error_id([] { small_fit(1e-300); }, &what) == "doe.fit.208");
  CHECK_THAT(what, Catch::Contains("differ by at most 3.2e-300") && Catch::Contains("smaller unit"));
  // A response constant to within rounding is no underflow: it is a constant response.
  const Design d = full_factorial(default_coding(2), 3);
  const Fit constant = fit_model(Model::linear(2), d, Eigen::VectorXd::Constant(7, 1e-300));
  CHECK(constant.constant_response);
}

TEST_CASE("Text layouts print N/A, never nan, for undefined p-values and intervals, and say why", "[doe]") {
  Fit f = small_fit(1.0);
  REQUIRE(f.anova.rows.front().p);
  f.anova.rows.front().p = std::numeric_limits<double>::quiet_NaN();  // Model's p undefined
  const std::string anova = format_anova(f);
  CHECK_FALSE(prints_non_number(anova));
  CHECK_THAT(anova, Catch::Contains("N/A"));
  const std::string model_row =
      anova.substr(anova.find("\nModel"), anova.find('\n', anova.find("\nModel") + 1) - anova.find("\nModel"));
  CHECK_THAT(model_row, Catch::EndsWith("N/A"));  // no verdict on an undefined p
  // A saturated fit's prediction intervals: N/A with the fit's reason below the table.
  const Design d = full_factorial(default_coding(2));
  Eigen::VectorXd y(4);
  y << 1.0, 2.1, 2.9, 4.2;
  const Fit saturated = fit_model(Model::two_factor_interaction(2), d, y);
  Solution s;
  s.coded = s.actual = Eigen::VectorXd::Zero(2);
  s.responses = {saturated.predict_interval(s.coded, 0.95)};
  s.d = {1.0};
  s.desirability = 1.0;
  ResponseGoal g;
  g.response = "y";
  const std::string table = format_solutions({s}, {saturated}, {g});
  CHECK_FALSE(prints_non_number(table));
  CHECK_THAT(table,
             Catch::Contains("[N/A, N/A]") && Catch::Contains("N/A (95% PI of y): ") && Catch::Contains("saturated"));
}

TEST_CASE("An equation whose coefficient is not a number is refused, not printed with nan or inf", "[doe]") {
  Polynomial p = coded_equation(small_fit(1.0));
  CHECK_NOTHROW(format_equation(p, {}, "y"));
  p.coefficients[2] = std::numeric_limits<double>::infinity();
  std::string what;
  CHECK(error_id([&] { format_equation(p, {"x1", "x2"}, "y"); }, &what) == "doe.report.501");
  CHECK_THAT(what, Catch::Contains("the coefficient of x2 is not finite"));
}

TEST_CASE("A range near the largest double codes without overflow, levels beyond it are refused", "[doe]") {
  const Coding c = coding_from_range("a", "", 1e308, 1.7e308);
  CHECK(c.centre == 1.35e308);
  CHECK(c.half_range == Approx(0.35e308).epsilon(1e-15));  // finite: no overflow in the difference
  CHECK(coding_from_range("b", "", 36.1, 38.0).centre == 0.5 * (36.1 + 38.0));  // the same bits as before
  DesignSpec spec;
  spec.type = "ccd";
  spec.factors = {{"a", "", 1e308, 1.7e308}, {"b", "", 0, 1}};
  const Design d = make_design(spec);
  std::string what;
  CHECK(error_id([&] { design_csv(d, spec, LevelUnits::actual); }, &what) == "doe.design.120");
  CHECK_THAT(what, Catch::Contains("factor a/high") && Catch::Contains("beyond the range of a double"));
  CHECK(error_id([&] { design_json(d, spec, LevelUnits::actual); }) == "doe.design.120");
  CHECK_NOTHROW(design_csv(d, spec, LevelUnits::coded));  // coded levels are finite
  spec.factors[0] = {"a", "", 1e307, 1e308};              // axial points at 1.19e308: finite
  CHECK_FALSE(prints_non_number(design_csv(make_design(spec), spec, LevelUnits::actual)));
}

TEST_CASE("A lack-of-fit sum of squares of round-off is never negative and its p is a number", "[doe]") {
  // Four corners of an exactly planar response and replicated centre points around its centre
  // value: the model fits the group means exactly, SS_lof = SS_res − SS_pe is 0 up to
  // round-off, which may come out below 0 (F < 0 would give p = NaN; the study pipeline's
  // noisy bowl met it).
  const Design d = full_factorial(default_coding(2), 3);
  Eigen::VectorXd y(7);
  y << 1.0, 3.0, 2.0, 4.0, 2.4, 2.5, 2.6;
  const Fit f = fit_model(Model::linear(2), d, y);
  for (const auto& r : f.anova.rows)
    if (r.source == "Lack of Fit") {
      CHECK(r.ss >= 0.0);
      REQUIRE(r.p);
      CHECK(std::isfinite(*r.p));
    }
}
