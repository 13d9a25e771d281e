#include "doe/steepest_path.hpp"

#include <catch2/catch.hpp>

#include "doe/factorial.hpp"
#include "doe/fit.hpp"
#include "doe/testdata/test_support.hpp"

using namespace ricecal::doe;
using ricecal::doe::testing::error_id;

TEST_CASE("Steepest ascent steps are proportional to the coded coefficients, base = largest |b|", "[doe]") {
  std::vector<Coding> c = {coding_from_range("x1", "N", 10, 20), coding_from_range("x2", "mm", 1, 3),
                           coding_from_range("x3", "", -1, 1)};
  Eigen::VectorXd b(3);
  b << 2.0, -1.0, 0.5;
  SteepestPathOptions o;
  o.steps = 4;
  const Design p = steepest_path(b, c, o);
  REQUIRE(p.runs() == 5);
  CHECK(p.coded.row(0).isZero());
  // Δx = b·(1/|b_max|) = (1, −0.5, 0.25) per step
  CHECK(p.coded(2, 0) == Approx(2.0).epsilon(1e-15));
  CHECK(p.coded(2, 1) == Approx(-1.0).epsilon(1e-15));
  CHECK(p.coded(2, 2) == Approx(0.5).epsilon(1e-15));
  const Eigen::MatrixXd a = p.actual();
  CHECK(a(2, 0) == Approx(25.0).epsilon(1e-15));  // 15 + 5·2
  CHECK(a(2, 1) == Approx(1.0).epsilon(1e-15));   // 2 + 1·(−1)
}

TEST_CASE("Steepest descent with a named base factor and step", "[doe]") {
  Eigen::VectorXd b(2);
  b << 4.0, 1.0;
  SteepestPathOptions o;
  o.base_factor = 1;
  o.base_step = 0.5;
  o.steps = 2;
  o.descent = true;
  o.include_origin = false;
  const Design p = steepest_path(b, default_coding(2), o);
  REQUIRE(p.runs() == 2);
  CHECK(p.coded(0, 1) == Approx(-0.5));
  CHECK(p.coded(0, 0) == Approx(-2.0));
  CHECK(p.coded(1, 0) == Approx(-4.0));
}

TEST_CASE("Steepest ascent from a first-order fit uses its linear coefficients", "[doe]") {
  const Design d = full_factorial(default_coding(2));
  Eigen::VectorXd y(4);
  y << 10 - 3 - 1, 10 + 3 - 1, 10 - 3 + 1, 10 + 3 + 1;  // y = 10 + 3A + 1B
  const Fit f = fit_model(Model::linear(2), d, y);
  const Design p = steepest_path(f);
  CHECK(p.coded(1, 0) == Approx(1.0));
  CHECK(p.coded(1, 1) == Approx(1.0 / 3.0));
}

TEST_CASE("Corner path moves in equal coded steps between two corners", "[doe]") {
  Eigen::VectorXd from(2), to(2);
  from << -1, -1;
  to << 1, 1;
  const Design p = corner_path(from, to, default_coding(2), 4);
  REQUIRE(p.runs() == 5);
  CHECK(p.coded(1, 0) == Approx(-0.5));
  CHECK(p.coded(4, 1) == Approx(1.0));
}

TEST_CASE("Steepest path rejects zero coefficients and mismatched sizes", "[doe]") {
  CHECK(error_id([] { steepest_path(Eigen::VectorXd::Zero(2), default_coding(2)); }) == "doe.design.116");
  CHECK(error_id([] { steepest_path(Eigen::VectorXd::Ones(3), default_coding(2)); }) == "doe.design.117");
  SteepestPathOptions o;
  o.base_step = -1.0;
  CHECK(error_id([&] { steepest_path(Eigen::VectorXd::Ones(2), default_coding(2), o); }) == "doe.design.116");
}
