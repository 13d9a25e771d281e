#include "doe/score_test.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "doe/testdata/test_support.hpp"

using namespace ricecal::doe;
using Eigen::MatrixXd;
using Eigen::VectorXd;
using ricecal::doe::testing::error_id;

namespace {
// The weighted linear model of doe/testdata/make_score_reference.py (n = 12), whitened by σ.
struct Weighted {
  VectorXd y, sigma;
  MatrixXd x_base, x_effect;  // unwhitened columns [1, x, x²] and [z, x·z/3]
};

Weighted weighted_case() {
  const double e[12] = {0.12, -0.35, 0.08, 0.41, -0.22, 0.05, -0.18, 0.27, -0.09, 0.33, -0.41, 0.14};
  Weighted w{VectorXd(12), VectorXd(12), MatrixXd(12, 3), MatrixXd(12, 2)};
  for (int i = 0; i < 12; ++i) {
    const double x = i - 5.5, z = ((i * 7) % 12) / 2.0;
    w.sigma(i) = 0.2 + 0.05 * (i % 3);
    w.y(i) = 3 + 0.8 * x - 0.05 * x * x + 0.3 * z + e[i];
    w.x_base.row(i) << 1, x, x * x;
    w.x_effect.row(i) << z, x * z / 3;
  }
  return w;
}

// Whitened residuals of the weighted least-squares fit of y on the columns of x.
VectorXd wls_residuals(const Weighted& w, const MatrixXd& x) {
  const MatrixXd xw = w.sigma.cwiseInverse().asDiagonal() * x;
  const VectorXd yw = w.y.cwiseQuotient(w.sigma);
  return yw - xw * xw.colPivHouseholderQr().solve(yw);
}

MatrixXd whiten(const Weighted& w, const MatrixXd& x) { return w.sigma.cwiseInverse().asDiagonal() * x; }
}  // namespace

TEST_CASE("Score test on a hand-computed case: intercept-only fit, linear candidate", "[doe]") {
  // y = (1, 2, 4, 5), base model the mean 3: r = (−2, −1, 1, 2), χ² = 10. Candidate g = x = (0, 1, 2, 3):
  // Mg = (−1.5, −0.5, 0.5, 1.5), gᵀMg = 5, gᵀMr = 7, LM = 49/5 = 9.8, γ̂₁ = 7/5 = 1.4,
  // ρ² = 1 − 5/14 = 9/14. The refit y = 0.9 + 1.4x leaves (0.1, −0.3, 0.3, −0.1): χ² 0.2 = 10 − 9.8.
  const VectorXd r = (VectorXd(4) << -2, -1, 1, 2).finished();
  const MatrixXd j = MatrixXd::Ones(4, 1);
  const MatrixXd g = (MatrixXd(4, 1) << 0, 1, 2, 3).finished();
  const ScoreTest t = score_test(r, j, g);
  REQUIRE(t.testable);
  CHECK(t.q == 1);
  CHECK(t.chi2 == Approx(10));
  CHECK(t.lm == Approx(9.8).epsilon(1e-13));
  CHECK(t.predicted_chi2_drop == Approx(9.8).epsilon(1e-13));
  CHECK(t.score(0) == Approx(7).epsilon(1e-13));
  CHECK(t.effect_estimate(0) == Approx(1.4).epsilon(1e-13));
  CHECK(t.effect_standard_errors(0) == Approx(std::sqrt(1.0 / 5)).epsilon(1e-13));
  CHECK(*t.confounding[0] == Approx(9.0 / 14).epsilon(1e-13));
  CHECK(t.base_stationarity == Approx(0).margin(1e-14));
  CHECK(t.p_value == Approx(0.0017451186995289028).epsilon(1e-10));  // scipy.stats.chi2.sf(9.8, 1)

  // σ only relative: s² = χ²/(n − p) = 10/3, LM = 9.8·3/10 = 2.94.
  ScoreTestOptions o;
  o.scale_by_residual_variance = true;
  const ScoreTest s = score_test(r, j, g, o);
  CHECK(s.scale == Approx(10.0 / 3));
  CHECK(s.lm == Approx(2.94).epsilon(1e-13));
  CHECK(s.predicted_chi2_drop == Approx(9.8).epsilon(1e-13));
  CHECK(s.effect_standard_errors(0) == Approx(std::sqrt(10.0 / 3 / 5)).epsilon(1e-13));
  CHECK(s.p_value == Approx(0.086410732973700347).epsilon(1e-10));  // scipy.stats.chi2.sf(2.94, 1)
}

TEST_CASE("For a linear model the LM statistic equals the chi2 drop of the refit with the extra columns", "[doe]") {
  const Weighted w = weighted_case();
  const VectorXd r = wls_residuals(w, w.x_base);
  const MatrixXd j = whiten(w, w.x_base);
  for (int q = 1; q <= 2; ++q) {
    MatrixXd full(12, 3 + q);
    full << w.x_base, w.x_effect.leftCols(q);
    const double drop = r.squaredNorm() - wls_residuals(w, full).squaredNorm();
    const ScoreTest t = score_test(r, j, whiten(w, w.x_effect.leftCols(q)));
    REQUIRE(t.testable);
    CHECK(t.lm == Approx(drop).epsilon(1e-12));
    // The one-step estimate is the refit's coefficient (Frisch–Waugh–Lovell).
    const MatrixXd fw = whiten(w, full);
    const VectorXd beta = fw.colPivHouseholderQr().solve(w.y.cwiseQuotient(w.sigma));
    for (int k = 0; k < q; ++k) CHECK(t.effect_estimate(k) == Approx(beta(3 + k)).epsilon(1e-11));
  }
}

TEST_CASE("Score test agrees with statsmodels compare_lm_test and WLS refits", "[doe]") {
  // Reference: doe/testdata/make_score_reference.py (statsmodels 0.13.5, scipy 1.10.1).
  const Weighted w = weighted_case();
  const VectorXd r = wls_residuals(w, w.x_base);
  const MatrixXd j = whiten(w, w.x_base);
  CHECK(r.squaredNorm() == Approx(45.009782988981343).epsilon(1e-12));

  const ScoreTest t1 = score_test(r, j, whiten(w, w.x_effect.leftCols(1)));
  CHECK(t1.predicted_chi2_drop == Approx(31.875370452200162).epsilon(1e-12));
  CHECK(12 * t1.predicted_chi2_drop / t1.chi2 == Approx(8.498251269508275).epsilon(1e-12));  // n·R²
  CHECK(t1.effect_estimate(0) == Approx(0.24465237091203404).epsilon(1e-11));
  CHECK(t1.effect_standard_errors(0) == Approx(0.04333330448272802).epsilon(1e-11));
  CHECK(t1.p_value == Approx(1.6438841729340996e-08).epsilon(1e-9));
  CHECK(*t1.confounding[0] == Approx(0.73970696552235049).epsilon(1e-12));

  const ScoreTest t2 = score_test(r, j, whiten(w, w.x_effect));
  CHECK(t2.q == 2);
  CHECK(t2.predicted_chi2_drop == Approx(34.448225014795767).epsilon(1e-12));
  CHECK(12 * t2.predicted_chi2_drop / t2.chi2 == Approx(9.1841966951661966).epsilon(1e-12));
  CHECK(t2.effect_estimate(0) == Approx(0.23648191556374037).epsilon(1e-11));
  CHECK(t2.effect_estimate(1) == Approx(-0.066251613970475964).epsilon(1e-11));
  CHECK(t2.effect_standard_errors(1) == Approx(0.041303689196155562).epsilon(1e-11));
  CHECK(t2.p_value == Approx(3.308742595010258e-08).epsilon(1e-9));
  CHECK(*t2.confounding[1] == Approx(0.72661032069418774).epsilon(1e-12));

  ScoreTestOptions o;
  o.scale_by_residual_variance = true;
  const ScoreTest s2 = score_test(r, j, whiten(w, w.x_effect), o);
  CHECK(s2.lm == Approx(6.8881475213746315).epsilon(1e-12));
  CHECK(s2.p_value == Approx(0.031934327177555101).epsilon(1e-10));
}

TEST_CASE("Residuals not at the base optimum are projected before the score is formed", "[doe]") {
  // r shifted by a J-direction: Mr is unchanged, so LM is too; base_stationarity reports the shift.
  const VectorXd r0 = (VectorXd(4) << -2, -1, 1, 2).finished();
  const MatrixXd j = MatrixXd::Ones(4, 1);
  const MatrixXd g = (MatrixXd(4, 1) << 0, 1, 2, 3).finished();
  const ScoreTest t = score_test(r0 + VectorXd::Constant(4, 0.5), j, g);
  CHECK(t.lm == Approx(9.8).epsilon(1e-13));
  CHECK(t.base_stationarity == Approx(1.0 / std::sqrt(11.0)).epsilon(1e-12));  // ‖(.5,.5,.5,.5)‖ / ‖r‖
}

TEST_CASE("A degenerate candidate is reported in words, not as NaN", "[doe]") {
  const VectorXd r = (VectorXd(4) << -2, -1, 1, 2).finished();
  MatrixXd j(4, 2);
  j << 1, 0, 1, 1, 1, 2, 1, 3;
  const ScoreTest zero = score_test(r, j, MatrixXd::Zero(4, 1));
  CHECK_FALSE(zero.testable);
  CHECK(zero.lm == 0);
  CHECK(zero.p_value == 1);
  CHECK(zero.effect_estimate.size() == 0);
  CHECK_FALSE(zero.confounding[0].has_value());
  CHECK_THAT(zero.reason, Catch::StartsWith("column 0 of g is zero"));

  const MatrixXd inside = j * Eigen::Vector2d(2, -0.5);  // in span(J)
  const ScoreTest in = score_test(r, j, inside);
  CHECK_FALSE(in.testable);
  CHECK(*in.confounding[0] == Approx(1));
  CHECK_THAT(in.reason,
             Catch::Contains("inside the span of the base parameters") && Catch::Contains("add a condition"));

  MatrixXd two(4, 2);  // second column = first + a J-direction: dependent after projection
  two.col(0) << 0, 1, 4, 9;
  two.col(1) = two.col(0) * 3 + j.col(0);
  const ScoreTest dup = score_test(r, j, two);
  CHECK_FALSE(dup.testable);
  CHECK_THAT(dup.reason, Catch::StartsWith("column 1 of g is, once the base parameters are projected out"));

  MatrixXd three(4, 3);  // 3 effect parameters, 2 degrees of freedom left
  three << 0, 1, 0, 1, 0, 0, 4, 0, 1, 9, 1, 0;
  const ScoreTest many = score_test(r, j, three);
  CHECK_FALSE(many.testable);
  CHECK_THAT(many.reason, Catch::StartsWith("the effect has 3 parameters but only 2 residual degrees of freedom"));
}

TEST_CASE("Score test input errors name the array and entry", "[doe]") {
  const VectorXd r = VectorXd::Ones(4);
  const MatrixXd j = MatrixXd::Ones(4, 1);
  std::string what;
  CHECK(error_id([&] { score_test(r, MatrixXd::Ones(3, 1), j); }, &what) == "doe.score.411");
  CHECK(error_id([&] { score_test(r, j, MatrixXd(4, 0)); }) == "doe.score.411");
  CHECK(error_id([&] { score_test(r, MatrixXd::Ones(4, 4), j); }) == "doe.score.411");
  MatrixXd bad = j;
  bad(2, 0) = std::numeric_limits<double>::infinity();
  CHECK(error_id([&] { score_test(r, j, bad); }, &what) == "doe.score.412");
  CHECK_THAT(what, Catch::StartsWith("[doe.score.412] g(2,0): is inf"));
  MatrixXd sing(4, 2);
  sing << 1, 2, 1, 2, 1, 2, 1, 2;
  CHECK(error_id([&] { score_test(r, sing, j); }, &what) == "doe.score.413");
  CHECK_THAT(what, Catch::StartsWith("[doe.score.413] J column 1"));
}
