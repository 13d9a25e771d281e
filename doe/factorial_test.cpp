#include "doe/factorial.hpp"

#include <catch2/catch.hpp>

#include "doe/testdata/test_support.hpp"

using namespace ricecal::doe;
using ricecal::doe::testing::error_id;

TEST_CASE("Full factorial 2^3 is in Yates standard order with the first factor fastest", "[doe]") {
  const Design d = full_factorial(default_coding(3), 2);
  REQUIRE(d.runs() == 10);
  const double expected[8][3] = {{-1, -1, -1}, {1, -1, -1}, {-1, 1, -1}, {1, 1, -1},
                                 {-1, -1, 1},  {1, -1, 1},  {-1, 1, 1},  {1, 1, 1}};
  for (int i = 0; i < 8; ++i)
    for (int j = 0; j < 3; ++j) CHECK(d.coded(i, j) == expected[i][j]);
  CHECK(d.coded.bottomRows(2).isZero());
}

TEST_CASE("Full factorial columns and their products are balanced and orthogonal", "[doe]") {
  const Design d = full_factorial(default_coding(4));
  Eigen::MatrixXd x(16, 5);
  x << d.coded, d.coded.col(0).cwiseProduct(d.coded.col(1));
  const Eigen::MatrixXd xtx = x.transpose() * x;
  CHECK((xtx - 16.0 * Eigen::MatrixXd::Identity(5, 5)).cwiseAbs().maxCoeff() == 0.0);
}

TEST_CASE("Fractional factorial 2^(4-1) with D=ABC has 8 runs and D equal to the ABC product", "[doe]") {
  const Design d = fractional_factorial(default_coding(4), {"D=ABC"});
  REQUIRE(d.runs() == 8);
  for (Eigen::Index i = 0; i < 8; ++i) CHECK(d.coded(i, 3) == d.coded(i, 0) * d.coded(i, 1) * d.coded(i, 2));
  const Eigen::MatrixXd xtx = d.coded.transpose() * d.coded;
  CHECK((xtx - 8.0 * Eigen::MatrixXd::Identity(4, 4)).cwiseAbs().maxCoeff() == 0.0);
}

TEST_CASE("Fractional factorial generators accept a sign and factor names", "[doe]") {
  std::vector<Coding> f = {coding_from_range("x1", "", 0, 1), coding_from_range("x2", "", 0, 1),
                           coding_from_range("x3", "", 0, 1), coding_from_range("x4", "", 0, 1),
                           coding_from_range("x5", "", 0, 1)};
  const Design d = fractional_factorial(f, {"x4=x1*x2", "E=-ABC"});
  REQUIRE(d.runs() == 8);
  for (Eigen::Index i = 0; i < 8; ++i) {
    CHECK(d.coded(i, 3) == d.coded(i, 0) * d.coded(i, 1));
    CHECK(d.coded(i, 4) == -d.coded(i, 0) * d.coded(i, 1) * d.coded(i, 2));
  }
}

TEST_CASE("Malformed fractional-factorial generators are refused with doe.design.113", "[doe]") {
  std::string what;
  CHECK(error_id([] { fractional_factorial(default_coding(4), {"ABC"}); }) == "doe.design.113");
  CHECK(error_id([] { fractional_factorial(default_coding(4), {"C=AB"}); }, &what) == "doe.design.113");
  CHECK_THAT(what, Catch::Contains("must define factor D"));
  CHECK(error_id([] { fractional_factorial(default_coding(4), {"D=ABX"}); }) == "doe.design.113");
  CHECK(error_id([] { fractional_factorial(default_coding(4), {"D=AAB"}); }) == "doe.design.113");
  CHECK(error_id([] { fractional_factorial(default_coding(4), {"D=ABD"}); }) == "doe.design.113");
  CHECK(error_id([] { full_factorial(default_coding(0)); }) == "doe.design.114");
}
