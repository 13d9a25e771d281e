#include "doe/desirability.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "doe/testdata/test_support.hpp"

using namespace ricecal::doe;
using ricecal::doe::testing::error_id;

namespace {
ResponseGoal goal(Goal g, double lo, double hi, double target = 0.0, double w = 1.0, int importance = 3) {
  ResponseGoal r;
  r.response = "y";
  r.goal = g;
  r.lower = lo;
  r.upper = hi;
  r.target = target;
  r.weight_lower = w;
  r.weight_upper = w;
  r.importance = importance;
  return r;
}
}  // namespace

TEST_CASE("Target desirability matches Minitab's worked example", "[doe]") {
  // Minitab: target 100, lower 0, weight 1 → y = 90 gives d = 0.90; lower 50 → d = 0.80 (doe_anchors §1.5).
  CHECK(desirability(goal(Goal::target, 0, 150, 100), 90) == Approx(0.90).epsilon(1e-15));
  CHECK(desirability(goal(Goal::target, 50, 150, 100), 90) == Approx(0.80).epsilon(1e-15));
  CHECK(desirability(goal(Goal::target, 50, 150, 100), 125) == Approx(0.50).epsilon(1e-15));
  CHECK(desirability(goal(Goal::target, 50, 150, 100), 160) == 0.0);
  CHECK(desirability(goal(Goal::target, 50, 150, 100), 100) == 1.0);
}

TEST_CASE("Maximise and minimise ramps with weights", "[doe]") {
  CHECK(desirability(goal(Goal::maximize, 0, 10), 5) == Approx(0.5));
  CHECK(desirability(goal(Goal::maximize, 0, 10, 0, 2.0), 5) == Approx(0.25));
  CHECK(desirability(goal(Goal::maximize, 0, 10, 0, 0.5), 5) == Approx(std::sqrt(0.5)));
  CHECK(desirability(goal(Goal::maximize, 0, 10), 12) == 1.0);
  CHECK(desirability(goal(Goal::maximize, 0, 10), -1) == 0.0);
  CHECK(desirability(goal(Goal::minimize, 0, 10), 2.5) == Approx(0.75));
  CHECK(desirability(goal(Goal::minimize, 0, 10), -1) == 1.0);
}

TEST_CASE("Overall desirability is the importance-weighted geometric mean and in-range goals do not count", "[doe]") {
  // qualityTools form: D = (d1^1 · d2^2 · d3^4)^(1/7)
  const std::vector<ResponseGoal> g = {goal(Goal::maximize, 0, 1, 0, 1, 1), goal(Goal::maximize, 0, 1, 0, 1, 2),
                                       goal(Goal::maximize, 0, 1, 0, 1, 4)};
  CHECK(overall_desirability(g, {0.5, 0.8, 0.9}) ==
        Approx(std::pow(0.5 * 0.8 * 0.8 * std::pow(0.9, 4), 1.0 / 7.0)).epsilon(1e-14));
  std::vector<ResponseGoal> h = {goal(Goal::maximize, 0, 1), goal(Goal::maximize, 0, 1), goal(Goal::in_range, 0, 1)};
  CHECK(overall_desirability(h, {0.25, 1.0, 0.5}) == Approx(0.5).epsilon(1e-14));  // (0.25·1)^(1/2), not ^(1/3)
  CHECK(overall_desirability(h, {0.25, 1.0, 1.5}) == 0.0);                         // out of range → 0
  h[2].goal = Goal::none;
  CHECK(overall_desirability(h, {0.25, 1.0, 99.0}) == Approx(0.5));
}

TEST_CASE("Invalid goals are refused with doe.optimize.301", "[doe]") {
  std::string what;
  CHECK(error_id([] { desirability(goal(Goal::maximize, 1, 1), 0.5); }, &what) == "doe.optimize.301");
  CHECK_THAT(what, Catch::Contains("must be greater than lower limit"));
  CHECK(error_id([] { desirability(goal(Goal::target, 0, 1, 2), 0.5); }) == "doe.optimize.301");
  CHECK(error_id([] { desirability(goal(Goal::maximize, 0, 1, 0, 20.0), 0.5); }) == "doe.optimize.301");
  CHECK(error_id([] { desirability(goal(Goal::maximize, 0, 1, 0, 1.0, 6), 0.5); }) == "doe.optimize.301");
  CHECK(error_id([] { overall_desirability({goal(Goal::maximize, 0, 1)}, {0.1, 0.2}); }) == "doe.optimize.302");
}
