// The variance-ratio F test, the log-variance residual and the Welch–Satterthwaite degrees of
// freedom against published F tables and hand calculations.
#include <catch2/catch.hpp>
#include <cmath>
#include <limits>

#include "doe/error.hpp"
#include "doe/variance_ratio.hpp"

using namespace ricecal::doe;

// Upper critical values F_{α; ν1, ν2} as printed in the standard F tables (NIST/SEMATECH
// e-Handbook §1.3.6.7.3 for α = 0.05; the four-decimal tabulation of α = 0.05 and 0.025 for
// ν2 = 1, 2, 3 of the usual statistics texts). Every value was also checked apart from GSL, by
// integrating the F density numerically (upper tail 0.05 / 0.025 to 1e-5 at each tabled point).
TEST_CASE("The upper critical values of F agree with the published F table", "[doe]") {
  struct Row {
    double alpha;
    int df1, df2;
    double value;
  };
  const Row rows[] = {{0.05, 1, 1, 161.4476}, {0.05, 2, 2, 19.0000}, {0.05, 9, 2, 19.3848},  {0.05, 10, 2, 19.3959},
                      {0.05, 4, 3, 9.1172},   {0.05, 1, 3, 10.1280}, {0.025, 9, 2, 39.3869}, {0.025, 2, 2, 39.0000},
                      {0.025, 5, 3, 14.8848}, {0.05, 5, 10, 3.326},  {0.05, 10, 10, 2.978},  {0.05, 10, 5, 4.735}};
  for (const Row& r : rows) {
    INFO("alpha " << r.alpha << ", df " << r.df1 << ", " << r.df2);
    CHECK(f_upper_critical(r.alpha, r.df1, r.df2) == Approx(r.value).epsilon(2e-4));
  }
}

TEST_CASE("An F ratio at the tabled 2.5 percent point has a two-sided p of 0.05 in either tail", "[doe]") {
  // Upper tail: F_{0.025; 9, 2} = 39.3869 (table). Lower tail: the 2.5 % lower point of F(2, 9)
  // is 1/F_{0.025; 9, 2}, since 1/F(ν1, ν2) is F(ν2, ν1).
  const VarianceRatioTest up = variance_ratio_test(39.3869, 9, 1.0, 2);
  REQUIRE(up.testable);
  CHECK(up.f == Approx(39.3869));
  CHECK(up.p_upper == Approx(0.025).epsilon(1e-4));
  CHECK(up.p_two_sided == Approx(0.05).epsilon(1e-4));
  const VarianceRatioTest down = variance_ratio_test(1.0, 2, 39.3869, 9);
  CHECK(down.p_lower == Approx(0.025).epsilon(1e-4));
  CHECK(down.p_two_sided == Approx(0.05).epsilon(1e-4));
  // Equal variances: F = 1 and the two-sided p is at most 1.
  const VarianceRatioTest eq = variance_ratio_test(2.0, 5, 2.0, 5);
  CHECK(eq.f == 1.0);
  CHECK(eq.p_two_sided == Approx(1.0));
}

TEST_CASE("A variance of 0 makes the F test not applicable and a negative one is refused", "[doe]") {
  const VarianceRatioTest t = variance_ratio_test(0.3, 9, 0.0, 2);
  CHECK_FALSE(t.testable);
  CHECK(t.reason.find("second variance is 0") != std::string::npos);
  CHECK_THROWS_WITH(variance_ratio_test(-1.0, 3, 1.0, 3), Catch::Contains("doe.variance.451"));
  CHECK_THROWS_WITH(variance_ratio_test(1.0, 0, 1.0, 3), Catch::Contains("degrees of freedom must be at least 1"));
}

TEST_CASE("The log-variance residual of a 6 to 1 scatter on 9 and 2 df matches a hand calculation", "[doe]") {
  // Hand, from ψ(1) = −γ, ψ'(1) = π²/6, ψ(1/2) = −γ − 2 ln 2, ψ'(1/2) = π²/2 and the recurrences
  // ψ(x + 1) = ψ(x) + 1/x, ψ'(x + 1) = ψ'(x) − 1/x²:
  //   ν = 9: ψ(4.5) − ln 4.5 = 1.388871 − 1.504077 = −0.115206, ψ'(4.5) = 0.248725;
  //   ν = 2: ψ(1) − ln 1 = −0.577216, ψ'(1) = 1.644934;
  //   r = (ln 36 + 0.115206 − 0.577216)/√(0.248725 + 1.644934) = 3.121509/1.376103 = 2.268369.
  CHECK(log_variance_residual(0.12 * 0.12, 9, 0.02 * 0.02, 2) == Approx(2.268369).epsilon(1e-6));
  // Equal variances on equal df: 0; swapped, the sign and the bias terms swap.
  CHECK(log_variance_residual(0.5, 4, 0.5, 4) == Approx(0.0).margin(1e-12));
  CHECK(log_variance_residual(0.02 * 0.02, 2, 0.12 * 0.12, 9) == Approx(-2.268369).epsilon(1e-6));
  // Many df: the large-sample form (ln s1² − ln s2²)/√(2/ν1 + 2/ν2) (here ln 2/√0.002 = 15.50).
  CHECK(log_variance_residual(2.0, 2000, 1.0, 2000) == Approx(std::log(2.0) / std::sqrt(0.002)).epsilon(1e-3));
  CHECK_THROWS_WITH(log_variance_residual(0.0, 9, 1.0, 2), Catch::Contains("log of a variance of 0"));
}

TEST_CASE("The Welch-Satterthwaite degrees of freedom of a standard error and a seed scatter match a hand calculation",
          "[doe]") {
  // SE² = 0.04 from 5 specimens (4 df), s²/m = 0.09/3 = 0.03 from 3 seeds (2 df):
  // ν = 0.07² / (0.04²/4 + 0.03²/2) = 0.0049 / 0.00085 = 5.764706.
  CHECK(welch_satterthwaite_dof({{0.04, 4}, {0.03, 2}}) == Approx(5.764706).epsilon(1e-6));
  // No seed scatter: the specimens' n − 1.
  CHECK(welch_satterthwaite_dof({{0.04, 4}, {0.0, 2}}) == Approx(4.0));
  // Two equal components with equal df: ν = (2v)²/(2v²/k) = 2k.
  CHECK(welch_satterthwaite_dof({{1.0, 3}, {1.0, 3}}) == Approx(6.0));
  // A component known exactly (infinite df) adds variance but no uncertainty: ν grows.
  CHECK(welch_satterthwaite_dof({{1.0, 3}, {1.0, std::numeric_limits<double>::infinity()}}) == Approx(12.0));
  CHECK_THROWS_WITH(welch_satterthwaite_dof({}), Catch::Contains("doe.variance.451"));
}
