#include "doe/elimination.hpp"

#include <catch2/catch.hpp>

#include "doe/factorial.hpp"
#include "doe/testdata/seed_article.hpp"
#include "doe/testdata/test_support.hpp"

using namespace ricecal::doe;
using namespace ricecal::doe::testing;

TEST_CASE("Backward elimination of the Table 8 primary force keeps the terms of Eq 15", "[doe]") {
  EliminationOptions o;  // alpha_out 0.10, hierarchy on
  const Elimination e = backward_eliminate(Model::quadratic(3), table8_coded(), table8_y1(), {}, o);
  const std::vector<std::string> expected = {"Intercept", "A", "B", "C", "BC", "A^2", "C^2"};
  CHECK(e.fit.model.labels() == expected);
  REQUIRE(e.steps.size() == 3);
  CHECK(e.steps[0].removed == "AC");  // largest p first (0.7364)
  for (const auto& s : e.steps) CHECK(s.p > 0.10);
  for (std::size_t j = 1; j < e.fit.coefficients.size(); ++j) CHECK(e.fit.coefficients[j].p <= 0.10);
}

TEST_CASE("Alpha-out decides whether a borderline term stays (Eq 17 drops BC at 0.05)", "[doe]") {
  EliminationOptions o;
  o.alpha_out = 0.05;
  const Elimination e = backward_eliminate(Model::quadratic(3), table8_coded(), table8_y3(), {}, o);
  const std::vector<std::string> eq17 = {"Intercept", "A", "B", "C", "AB", "A^2", "C^2"};
  CHECK(e.fit.model.labels() == eq17);
  o.alpha_out = 0.10;
  const Elimination loose = backward_eliminate(Model::quadratic(3), table8_coded(), table8_y3(), {}, o);
  CHECK(loose.fit.model.index_of(parse_term("BC", {"A", "B", "C"})) < loose.fit.model.size());
}

TEST_CASE("With hierarchy the parents of a kept interaction are never removed", "[doe]") {
  // y = 5 + 2·AB (+ small noise): A and B alone carry nothing.
  const Design d = full_factorial(default_coding(2), 3);
  Eigen::VectorXd y(7);
  const double noise[7] = {0.01, -0.02, 0.015, -0.01, 0.02, -0.015, 0.005};
  for (Eigen::Index i = 0; i < 7; ++i) y(i) = 5.0 + 2.0 * d.coded(i, 0) * d.coded(i, 1) + noise[i];
  EliminationOptions on;
  const Elimination kept = backward_eliminate(Model::two_factor_interaction(2), d.coded, y, {}, on);
  CHECK(kept.fit.model.size() == 4);
  CHECK(kept.steps.empty());
  EliminationOptions off;
  off.hierarchy = false;
  const Elimination removed = backward_eliminate(Model::two_factor_interaction(2), d.coded, y, {}, off);
  const std::vector<std::string> expected = {"Intercept", "AB"};
  CHECK(removed.fit.model.labels() == expected);
  off.alpha_out = 1.5;
  CHECK(error_id([&] { backward_eliminate(Model::linear(2), d.coded, y, {}, off); }) == "doe.fit.206");
}
