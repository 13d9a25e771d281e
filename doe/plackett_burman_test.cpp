#include "doe/plackett_burman.hpp"

#include <catch2/catch.hpp>

#include "doe/testdata/test_support.hpp"

using namespace ricecal::doe;
using ricecal::doe::testing::error_id;

TEST_CASE("Plackett-Burman 12-run design is the 1946 cyclic design with a final all-minus row", "[doe]") {
  // FrF2 pb(12, randomize = FALSE) rows 1, 2, 11 and 12 (doe_anchors §2.2).
  const Design d = plackett_burman(default_coding(11), 12);
  REQUIRE(d.runs() == 12);
  const double r1[11] = {1, 1, -1, 1, 1, 1, -1, -1, -1, 1, -1};
  const double r2[11] = {-1, 1, 1, -1, 1, 1, 1, -1, -1, -1, 1};
  const double r11[11] = {1, -1, 1, 1, 1, -1, -1, -1, 1, -1, 1};
  for (int j = 0; j < 11; ++j) {
    CHECK(d.coded(0, j) == r1[j]);
    CHECK(d.coded(1, j) == r2[j]);
    CHECK(d.coded(10, j) == r11[j]);
    CHECK(d.coded(11, j) == -1.0);
  }
}

TEST_CASE("Plackett-Burman designs with N = 12, 20, 24 are balanced and orthogonal", "[doe]") {
  for (std::size_t n : {12u, 20u, 24u}) {
    INFO("N = " << n);
    const Design d = plackett_burman(default_coding(n - 1), n);
    CHECK(d.runs() == n);
    const Eigen::MatrixXd xtx = d.coded.transpose() * d.coded;
    // exact integer arithmetic: XᵀX = N·I
    CHECK((xtx - static_cast<double>(n) * Eigen::MatrixXd::Identity(n - 1, n - 1)).cwiseAbs().maxCoeff() == 0.0);
    CHECK(d.coded.colwise().sum().cwiseAbs().maxCoeff() == 0.0);
  }
}

TEST_CASE("Plackett-Burman with 5 factors takes the first 5 columns (the article's Table 10 order)", "[doe]") {
  // Table 10 (threshing PB screening), coded settings as printed.
  const double table10[12][5] = {{1, 1, -1, 1, 1},   {-1, 1, 1, -1, 1},   {1, -1, 1, 1, -1},  {-1, 1, -1, 1, 1},
                                 {-1, -1, 1, -1, 1}, {-1, -1, -1, 1, -1}, {1, -1, -1, -1, 1}, {1, 1, -1, -1, -1},
                                 {1, 1, 1, -1, -1},  {-1, 1, 1, 1, -1},   {1, -1, 1, 1, 1},   {-1, -1, -1, -1, -1}};
  const Design d = plackett_burman(default_coding(5), 12, 0);
  REQUIRE(d.factors() == 5);
  for (int i = 0; i < 12; ++i)
    for (int j = 0; j < 5; ++j) CHECK(d.coded(i, j) == table10[i][j]);
}

TEST_CASE("Plackett-Burman centre points are appended", "[doe]") {
  CHECK(plackett_burman(default_coding(7), 20, 3).runs() == 23);
}

TEST_CASE("Plackett-Burman with more factors than N-1 or an unsupported N is refused", "[doe]") {
  std::string what;
  CHECK(error_id([] { plackett_burman(default_coding(12), 12); }, &what) == "doe.design.112");
  CHECK_THAT(what, Catch::Contains("1..11"));
  CHECK(error_id([] { plackett_burman(default_coding(5), 16); }) == "doe.design.112");
}
