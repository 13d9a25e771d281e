#include "doe/central_composite.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "doe/fit.hpp"
#include "doe/testdata/test_support.hpp"

using namespace ricecal::doe;
using ricecal::doe::testing::error_id;

TEST_CASE("Central composite run counts are 2^k + 2k + centre points", "[doe]") {
  CentralCompositeOptions o;
  o.centre_points = 5;
  CHECK(central_composite(default_coding(2), o).runs() == 13);
  CHECK(central_composite(default_coding(3), o).runs() == 19);
  o.centre_points = 6;
  CHECK(central_composite(default_coding(4), o).runs() == 30);
  o.generators = {"E=ABCD"};
  CHECK(central_composite(default_coding(5), o).runs() == 16 + 10 + 6);
}

TEST_CASE("Rotatable alpha is the fourth root of the factorial points and makes [iiii] = 3[iijj]", "[doe]") {
  CentralCompositeOptions o;
  o.alpha = CcdAlpha::rotatable;
  const Design d = central_composite(default_coding(3), o);
  CHECK(d.coded.col(0).maxCoeff() == Approx(std::pow(8.0, 0.25)).epsilon(1e-15));
  // Rotatability moment condition (Box & Hunter 1957): Σx_i⁴ = 3 Σx_i²x_j².
  const double iiii = d.coded.col(0).array().pow(4).sum();
  const double iijj = (d.coded.col(0).array().square() * d.coded.col(1).array().square()).sum();
  CHECK(iiii == Approx(3.0 * iijj).epsilon(1e-12));
  // axial points follow the factorial points: −α A, +α A, −α B ...
  CHECK(d.coded(8, 0) < 0.0);
  CHECK(d.coded(9, 0) > 0.0);
  CHECK(d.coded(10, 1) < 0.0);
}

TEST_CASE("Orthogonal alpha makes the centred pure-quadratic columns orthogonal", "[doe]") {
  for (std::size_t k : {2u, 3u, 4u}) {
    for (std::size_t n0 : {1u, 4u, 6u}) {
      INFO("k = " << k << ", n0 = " << n0);
      CentralCompositeOptions o;
      o.alpha = CcdAlpha::orthogonal;
      o.centre_points = n0;
      const Design d = central_composite(default_coding(k), o);
      Eigen::MatrixXd q = d.coded.array().square().matrix();
      q.rowwise() -= q.colwise().mean();
      const double cross = q.col(0).dot(q.col(1));
      CHECK(std::abs(cross) <= 1e-12 * q.col(0).squaredNorm());
    }
  }
}

TEST_CASE("Face-centred CCD has alpha 1 and supports the full quadratic model", "[doe]") {
  CentralCompositeOptions o;
  o.alpha = CcdAlpha::face_centred;
  const Design d = central_composite(default_coding(3), o);
  CHECK(d.coded.cwiseAbs().maxCoeff() == 1.0);
  CHECK(error_id([&] { fit_model(Model::quadratic(3), d, Eigen::VectorXd::LinSpaced(d.runs(), 1, 2)); }).empty());
}

TEST_CASE("Central composite rejects one factor and a non-positive custom alpha", "[doe]") {
  CHECK(error_id([] { central_composite(default_coding(1)); }) == "doe.design.114");
  CentralCompositeOptions o;
  o.alpha = CcdAlpha::custom;
  o.custom_alpha = 0.0;
  CHECK(error_id([&] { central_composite(default_coding(3), o); }) == "doe.design.115");
}
