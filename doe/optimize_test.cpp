#include "doe/optimize.hpp"

#include <catch2/catch.hpp>
#include <cmath>
#include <numbers>

#include "doe/factorial.hpp"
#include "doe/testdata/test_support.hpp"

using namespace ricecal::doe;
using ricecal::doe::testing::error_id;
using ricecal::doe::testing::matches_printed;

namespace {
bool matches_printed_1dp(double v, double printed) { return matches_printed(v, printed, 1); }
}  // namespace

namespace {
// Exact quadratic response on a 3×3 grid: f = 10 − (x1 − 0.3)² − 2(x2 + 0.4)², max 10 at (0.3, −0.4).
Fit bowl_fit() {
  Eigen::MatrixXd c(9, 2);
  Eigen::VectorXd y(9);
  int i = 0;
  for (double a : {-1.0, 0.0, 1.0})
    for (double b : {-1.0, 0.0, 1.0}) {
      c(i, 0) = a;
      c(i, 1) = b;
      y(i) = 10.0 - (a - 0.3) * (a - 0.3) - 2.0 * (b + 0.4) * (b + 0.4) + 1e-3 * ((i * 7) % 5 - 2);  // tiny noise
      ++i;
    }
  return fit_model(Model::quadratic(2), c, y, {coding_from_range("T", "C", 20, 40), coding_from_range("t", "s", 1, 3)});
}
ResponseGoal g(Goal goal, double lo, double hi, double target = 0.0) {
  ResponseGoal r;
  r.response = "y";
  r.goal = goal;
  r.lower = lo;
  r.upper = hi;
  r.target = target;
  return r;
}
}  // namespace

TEST_CASE("Maximising a fitted bowl finds its interior optimum", "[doe]") {
  const Fit f = bowl_fit();
  // the fitted stationary point: −½ B⁻¹ b from the fitted coefficients (independent of the optimiser)
  const Eigen::VectorXd b = f.beta.segment(1, 2);
  Eigen::Matrix2d B;
  B << f.beta(4), f.beta(3) / 2, f.beta(3) / 2, f.beta(5);
  const Eigen::Vector2d xs = -0.5 * B.inverse() * b;
  const auto sols = optimize({f}, {g(Goal::maximize, 0.0, 20.0)});
  REQUIRE_FALSE(sols.empty());
  CHECK((sols.front().coded - xs).norm() < 1e-5);
  CHECK(std::abs(xs(0) - 0.3) < 0.01);
  CHECK(sols.front().actual(0) == Approx(30.0 + 10.0 * sols.front().coded(0)));
  CHECK(sols.front().desirability == Approx(f.predict(xs) / 20.0).epsilon(1e-9));
  // prediction interval brackets the prediction
  CHECK(sols.front().responses.front().pi_low < sols.front().responses.front().mean);
  CHECK(sols.front().responses.front().pi_high > sols.front().responses.front().mean);
}

TEST_CASE("Minimising the bowl goes to the worst corner of the cuboidal region", "[doe]") {
  const Fit f = bowl_fit();
  const auto sols = optimize({f}, {g(Goal::minimize, 0.0, 20.0)});
  REQUIRE_FALSE(sols.empty());
  // f(−1, 1) = 10 − 1.69 − 3.92 = 4.39 is the minimum over the box
  CHECK(sols.front().coded(0) == Approx(-1.0).margin(1e-6));
  CHECK(sols.front().coded(1) == Approx(1.0).margin(1e-6));
}

TEST_CASE("A target goal reaches D = 1 on the target contour, and results are deterministic", "[doe]") {
  const Fit f = bowl_fit();
  OptimizeOptions o;
  o.seed = 99;
  const auto a = optimize({f}, {g(Goal::target, 5.0, 10.0, 9.0)}, o);
  const auto b = optimize({f}, {g(Goal::target, 5.0, 10.0, 9.0)}, o);
  REQUIRE(a.size() > 1);  // a contour gives many distinct solutions
  CHECK(a.front().desirability == Approx(1.0).margin(1e-6));
  CHECK(a.front().responses.front().mean == Approx(9.0).margin(1e-5));
  REQUIRE(a.size() == b.size());
  for (std::size_t i = 0; i < a.size(); ++i) CHECK(a[i].coded == b[i].coded);
  for (std::size_t i = 1; i < a.size(); ++i) CHECK((a[i].coded - a[0].coded).norm() > o.duplicate_distance);
}

TEST_CASE("Starting on D's zero plateau still reaches the desirable region", "[doe]") {
  const Fit f = bowl_fit();
  OptimizeOptions o;
  o.random_starts = 5;
  // every design point predicts below 9.9, so d = 0 there; only a small cap near the top is desirable
  const auto s = optimize({f}, {g(Goal::maximize, 9.9, 10.0)}, o);
  REQUIRE_FALSE(s.empty());
  CHECK(s.front().desirability > 0.5);
}

TEST_CASE("Multi-start search finds the global maximum of a multimodal function", "[doe]") {
  // f = cos(3π x1)·cos(3π x2)·exp(−(x1−0.66)²−(x2+0.66)²): global max 1·e^{-small} near (2/3, −2/3)
  const auto f = [](const Eigen::VectorXd& x) {
    return std::cos(3 * std::numbers::pi * x(0)) * std::cos(3 * std::numbers::pi * x(1)) *
           std::exp(-(x(0) - 0.66) * (x(0) - 0.66) - (x(1) + 0.66) * (x(1) + 0.66));
  };
  OptimizeOptions o;
  o.random_starts = 200;  // the global basin is ~3% of the square
  const auto r = multistart_maximize(f, 2, {}, o);
  REQUIRE(r.size() > 3);
  CHECK(std::abs(r.front().x(0) - 2.0 / 3.0) < 0.01);
  CHECK(std::abs(r.front().x(1) + 2.0 / 3.0) < 0.01);
}

TEST_CASE("Spherical region keeps the optimum on the sphere", "[doe]") {
  const auto f = [](const Eigen::VectorXd& x) { return x(0) + x(1); };
  OptimizeOptions o;
  o.region = Region::spherical;
  o.radius = 1.0;
  o.random_starts = 10;
  const auto r = multistart_maximize(f, 2, {}, o);
  CHECK(r.front().value == Approx(std::sqrt(2.0)).epsilon(1e-5));
  CHECK(r.front().x.norm() <= 1.0 + 1e-12);
}

TEST_CASE("Optimiser input errors are reported", "[doe]") {
  const Fit f = bowl_fit();
  CHECK(error_id([&] { optimize({}, {}); }) == "doe.optimize.302");
  CHECK(error_id([&] { optimize({f}, {g(Goal::maximize, 0, 1), g(Goal::maximize, 0, 1)}); }) == "doe.optimize.302");
  CHECK(error_id([&] { optimize({f}, {g(Goal::maximize, 1, 0)}); }) == "doe.optimize.301");
  OptimizeOptions o;
  o.max_solutions = 0;
  CHECK(error_id([&] { optimize({f}, {g(Goal::maximize, 0, 1)}, o); }) == "doe.optimize.302");
}

namespace {
// Fit that reproduces a given coded quadratic exactly: its values on a rotatable CCD.
Fit exact_quadratic(const std::function<double(const Eigen::VectorXd&)>& f) {
  Eigen::MatrixXd c(20, 3);
  int i = 0;
  for (int r = 0; r < 8; ++r, ++i)
    for (int j = 0; j < 3; ++j) c(i, j) = ((r >> j) & 1) ? 1.0 : -1.0;
  for (int j = 0; j < 3; ++j)
    for (double s : {-1.682, 1.682}) {
      c.row(i).setZero();
      c(i++, j) = s;
    }
  while (i < 20) c.row(i++).setZero();
  Eigen::VectorXd y(20);
  for (int r = 0; r < 20; ++r) y(r) = f(c.row(r).transpose()) + 1e-6 * ((r * 5) % 7 - 3);  // tiny noise: s > 0
  return fit_model(Model::quadratic(3), c, y);
}
}  // namespace

TEST_CASE("Myers-Montgomery conversion/activity optimum matches Kuhn's desirability vignette", "[doe]") {
  // Fitted equations as printed in Kuhn's desirability vignette (topepo/desirability, §An Example),
  // goals dMax(80, 97) and dTarget(55, 57.5, 60), cube |x| <= 1.682. Printed result of optim():
  // par (−0.5117132, 1.6820000, −0.5863863), D = 0.9425094, conversion 95.1, activity 57.5.
  const Fit conversion = exact_quadratic([](const Eigen::VectorXd& x) {
    return 81.09 + 1.0284 * x(0) + 4.043 * x(1) + 6.2037 * x(2) - 1.8366 * x(0) * x(0) + 2.9382 * x(1) * x(1) -
           5.1915 * x(2) * x(2) + 2.2150 * x(0) * x(1) + 11.375 * x(0) * x(2) - 3.875 * x(1) * x(2);
  });
  const Fit activity = exact_quadratic([](const Eigen::VectorXd& x) {
    return 59.85 + 3.583 * x(0) + 0.2546 * x(1) + 2.2298 * x(2) + 0.83479 * x(0) * x(0) + 0.07484 * x(1) * x(1) +
           0.05716 * x(2) * x(2) - 0.3875 * x(0) * x(1) - 0.375 * x(0) * x(2) + 0.3125 * x(1) * x(2);
  });
  ResponseGoal conv = g(Goal::maximize, 80, 97);
  ResponseGoal act = g(Goal::target, 55, 60, 57.5);
  OptimizeOptions o;
  o.radius = 1.682;
  o.random_starts = 60;
  const auto s = optimize({conversion, activity}, {conv, act}, o);
  REQUIRE_FALSE(s.empty());
  CHECK(s.front().desirability == Approx(0.9425094).epsilon(1e-4));
  CHECK(s.front().coded(0) == Approx(-0.5117132).margin(0.01));
  CHECK(s.front().coded(1) == Approx(1.682).margin(1e-6));
  CHECK(s.front().coded(2) == Approx(-0.5863863).margin(0.01));
  CHECK(matches_printed_1dp(s.front().responses[0].mean, 95.1));
  CHECK(matches_printed_1dp(s.front().responses[1].mean, 57.5));
}
