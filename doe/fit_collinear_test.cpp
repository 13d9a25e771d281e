// The fit at severe collinearity, against statistics computed in exact rational arithmetic
// (testdata/make_collinear_reference.py → testdata/collinear_reference.hpp): ten designs
// with one factor a near copy of another, VIFs from 5.5e2 to 9.8e14.
#include <catch2/catch.hpp>

#include <cmath>

#include "doe/detail/collinearity.hpp"
#include "doe/fit.hpp"
#include "doe/testdata/collinear_reference.hpp"

using namespace ricecal::doe;
using ricecal::doe::testing::collinear_cases;

namespace {
Fit fit_case(const ricecal::doe::testing::CollinearCase& c) {
  const auto n = static_cast<Eigen::Index>(c.y.size());
  Eigen::MatrixXd x(n, c.factors);
  for (Eigen::Index i = 0; i < n; ++i)
    for (int j = 0; j < c.factors; ++j) x(i, j) = c.settings[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
  const Eigen::VectorXd y = Eigen::Map<const Eigen::VectorXd>(c.y.data(), n);
  std::vector<std::string> terms(c.terms.begin(), c.terms.end());
  const auto coding = default_coding(static_cast<std::size_t>(c.factors));
  std::vector<std::string> names;
  for (const auto& k : coding) names.push_back(k.name);
  return fit_model(Model::parse(terms, names), x, y, coding);
}

double rel(double value, double exact) { return std::abs(value - exact) / std::abs(exact); }
}  // namespace

// A backward-stable QR computes these statistics to about ε·κ with κ ≈ √VIF; forming (XᵀX)⁻¹
// or the correlation matrix loses ε·κ² ≈ ε·VIF instead (leverages off by 3e-2 and VIFs by 30 %
// at VIF 1e15). The tolerance is 1000·ε·√VIF of the case: it holds for the QR route and fails
// for the formed inverses from VIF ≈ 1e9 on.
TEST_CASE("Leverage, VIF, PRESS and the coefficients stay accurate up to VIF 1e15 (exact rational reference)",
          "[doe]") {
  REQUIRE(collinear_cases().size() == 10);
  for (std::size_t k = 0; k < collinear_cases().size(); ++k) {
    const auto& c = collinear_cases()[k];
    const Fit f = fit_case(c);
    double vif_max = 1.0;
    for (double v : c.vif) vif_max = std::max(vif_max, v);
    const double tol = 1000.0 * 2.2e-16 * std::sqrt(vif_max);
    INFO("case " << k << ", VIF " << vif_max << ", tolerance " << tol);
    for (std::size_t i = 0; i < c.leverage.size(); ++i)
      CHECK(std::abs(f.diagnostics.leverage(static_cast<Eigen::Index>(i)) - c.leverage[i]) <= tol);
    for (std::size_t j = 0; j < c.vif.size(); ++j) {
      CHECK(rel(f.coefficients[j + 1].vif, c.vif[j]) <= tol);
      CHECK(rel(f.anova.rows[j + 1].ss, c.ss_type3[j]) <= tol);
    }
    for (std::size_t j = 0; j < c.beta.size(); ++j) {
      CHECK(rel(f.beta(static_cast<Eigen::Index>(j)), c.beta[j]) <= tol);
      CHECK(rel(f.coefficients[j].std_error, c.se[j]) <= tol);
    }
    CHECK(rel(f.statistics.press, c.press) <= tol);
    CHECK(rel(f.statistics.pred_r2, c.pred_r2) <= tol);
    CHECK(rel(f.statistics.r2, c.r2) <= tol);
    CHECK(rel(f.statistics.adj_r2, c.adj_r2) <= tol);
    CHECK(rel(f.anova.row("Model")->ss, c.ss_model) <= tol);
    CHECK(rel(f.anova.row("Residual")->ss, c.ss_residual) <= tol);
    CHECK(f.statistics.undefined.empty());
  }
}

TEST_CASE("Near-aliased terms are named in a warning, with the term they nearly copy", "[doe]") {
  for (std::size_t k = 0; k < collinear_cases().size(); ++k) {
    const auto& c = collinear_cases()[k];
    const Fit f = fit_case(c);
    double vif_max = 1.0;
    for (double v : c.vif) vif_max = std::max(vif_max, v);
    INFO("case " << k << ", VIF " << vif_max);
    std::string near;
    for (const auto& w : f.warnings)
      if (w.find("near-aliased terms") != std::string::npos) near = w;
    if (vif_max <= 1000.0) {
      CHECK(near.empty());
      continue;
    }
    // The last factor was made a near copy of another: both carry VIF > 1000 and are named.
    const std::string copy(1, static_cast<char>('A' + c.factors - 1));
    CHECK_THAT(near, Catch::Contains(copy + " (VIF ") && Catch::Contains("remove one of them or add runs"));
    for (std::size_t j = 0; j < c.vif.size(); ++j)
      if (c.vif[j] > 1000.0) CHECK_THAT(near, Catch::Contains(std::string(c.terms[j]) + " (VIF "));
  }
}

TEST_CASE("A term nearly constant over the runs is named as nearly aliased with the intercept", "[doe]") {
  // A in raw units 1000 ± 1: ‖x‖²/‖x − x̄‖² ≈ 1.5e6 > 1000 (coding the factor removes it).
  Eigen::MatrixXd x(6, 2);
  x << 999, -1, 1000, 1, 1001, -1, 999, 1, 1000, -1, 1001, 1;
  Eigen::VectorXd y(6);
  y << 1.0, 2.1, 2.9, 1.2, 2.0, 3.1;
  const Fit f = fit_model(Model::linear(2), x, y);
  REQUIRE(f.warnings.size() == 1);
  CHECK_THAT(f.warnings[0], Catch::StartsWith("nearly constant over the runs (nearly aliased with the intercept): A;"));
  CHECK(f.coefficients[1].vif == Approx(1.0));  // A and B are uncorrelated
  x.col(0).array() -= 1000.0;
  CHECK(fit_model(Model::linear(2), x, y).warnings.empty());
}

TEST_CASE("VIFs are not computed past the rank tolerance of the centred columns", "[doe]") {
  // B = A on the runs: the centred columns are dependent; VIF is N/A with the reason.
  Eigen::MatrixXd x(5, 3);
  x << 1, -1, -1, 1, 0, 0, 1, 1, 1, 1, 0.5, 0.5, 1, -0.5, -0.5;
  const detail::Collinearity c = detail::collinearity(Model::linear(2), {"A", "B"}, x, 1000.0, 1e-10);
  CHECK(c.vif(0) == 1.0);
  CHECK(std::isnan(c.vif(1)));
  CHECK(std::isnan(c.vif(2)));
  REQUIRE(c.warnings.size() == 1);
  CHECK_THAT(c.warnings[0], Catch::Contains("VIF not computable") && Catch::Contains("rank tolerance 1e-10"));
}
