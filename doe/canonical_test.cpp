#include "doe/canonical.hpp"

#include <catch2/catch.hpp>

#include "doe/fit.hpp"
#include "doe/testdata/test_support.hpp"

using namespace ricecal::doe;
using ricecal::doe::testing::error_id;

namespace {
Fit fit_of(double (*f)(double, double)) {
  Eigen::MatrixXd c(10, 2);
  Eigen::VectorXd y(10);
  int i = 0;
  for (double a : {-1.0, 0.0, 1.0})
    for (double b : {-1.0, 0.0, 1.0}) {
      c(i, 0) = a;
      c(i, 1) = b;
      y(i) = f(a, b) + 1e-4 * ((i * 3) % 5 - 2);
      ++i;
    }
  c.row(9).setZero();
  y(9) = f(0, 0) - 1e-4;
  return fit_model(Model::quadratic(2), c, y, {coding_from_range("T", "C", 20, 40), coding_from_range("t", "s", 1, 3)});
}
}  // namespace

TEST_CASE("Canonical analysis finds the maximum of a bowl and its value", "[doe]") {
  // f = 10 − (a − 0.3)² − 2(b + 0.4)² − 0.5ab: stationary point solves ∇f = 0 analytically.
  const Fit f =
      fit_of([](double a, double b) { return 10 - (a - 0.3) * (a - 0.3) - 2 * (b + 0.4) * (b + 0.4) - 0.5 * a * b; });
  const CanonicalAnalysis c = canonical_analysis(f);
  // ∇f = 0: −2a − 0.5b = −0.6 and −0.5a − 4b = 1.6, solved here directly:
  Eigen::Matrix2d H;
  H << -2.0, -0.5, -0.5, -4.0;
  const Eigen::Vector2d rhs(-0.6, 1.6);
  const Eigen::Vector2d xs = H.inverse() * rhs;
  CHECK((c.stationary_coded - xs).norm() < 1e-3);  // tiny noise in the data
  CHECK(c.nature == "maximum");
  CHECK(c.inside_region);
  CHECK(c.predicted == Approx(f.predict(c.stationary_coded)).epsilon(1e-12));
  CHECK(c.stationary_actual(0) == Approx(30.0 + 10.0 * c.stationary_coded(0)));
}

TEST_CASE("Canonical analysis recognises a saddle", "[doe]") {
  const Fit f = fit_of([](double a, double b) { return 5 + a * a - b * b + 0.2 * a; });
  const CanonicalAnalysis c = canonical_analysis(f);
  CHECK(c.nature == "saddle");
  CHECK(c.stationary_coded(0) == Approx(-0.1).margin(1e-3));
  CHECK(c.eigenvalues(0) < 0.0);
  CHECK(c.eigenvalues(1) > 0.0);
}

TEST_CASE("Canonical analysis refuses cubic models", "[doe]") {
  Eigen::MatrixXd c(8, 1);
  c << -1, -0.5, 0, 0.5, 1, 0.25, -0.25, 0.75;
  const Eigen::VectorXd y = c.col(0).array().cube() + 1.0 + 0.01 * c.col(0).array().square();
  const Fit f = fit_model(Model::parse({"A", "A^2", "A^3"}, {"A"}), c, y);
  CHECK(error_id([&] { canonical_analysis(f); }) == "doe.fit.207");
}
