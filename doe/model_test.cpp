#include "doe/model.hpp"

#include <catch2/catch.hpp>

#include "doe/testdata/test_support.hpp"

using namespace ricecal::doe;
using ricecal::doe::testing::error_id;

TEST_CASE("Quadratic model in Design-Expert order has (k+1)(k+2)/2 terms", "[doe]") {
  const Model m = Model::quadratic(3);
  CHECK(m.size() == 10);
  const std::vector<std::string> expected = {"Intercept", "A", "B", "C", "AB", "AC", "BC", "A^2", "B^2", "C^2"};
  CHECK(m.labels() == expected);
  CHECK(m.labels({"x1", "x2", "x3"})[4] == "x1*x2");
  CHECK(m.labels({"x1", "x2", "x3"})[7] == "x1^2");
  CHECK(Model::two_factor_interaction(4).size() == 11);
  CHECK(Model::linear(5).size() == 6);
  CHECK(m.hierarchical());
}

TEST_CASE("Terms parse from letters and from factor names", "[doe]") {
  const std::vector<std::string> names = {"kn", "ks", "sigma"};
  CHECK(parse_term("AB", names) == product_term(3, {0, 1}));
  CHECK(parse_term("A^2", names) == product_term(3, {0, 0}));
  CHECK(parse_term("A^2C", names) == product_term(3, {0, 0, 2}));
  CHECK(parse_term("kn*sigma", names) == product_term(3, {0, 2}));
  CHECK(parse_term("ks^2", names) == product_term(3, {1, 1}));
  CHECK(parse_term("ks * ks", names) == product_term(3, {1, 1}));
  CHECK(parse_term("Intercept", names).is_intercept());
  const Model m = Model::parse({"kn", "ks", "kn*ks", "sigma^2"}, names);
  CHECK(m.size() == 5);
  CHECK_FALSE(m.hierarchical());  // sigma^2 without sigma
}

TEST_CASE("Unknown factor names, malformed terms and duplicates give clear errors", "[doe]") {
  const std::vector<std::string> names = {"x1", "x2"};
  std::string what;
  CHECK(error_id([&] { parse_term("x1*x9", names); }, &what) == "doe.model.121");
  CHECK_THAT(what, Catch::Contains("unknown factor 'x9'") && Catch::Contains("x1 (A), x2 (B)"));
  CHECK(error_id([&] { parse_term("x1**x2", names); }) == "doe.model.122");
  CHECK(error_id([&] { parse_term("x1^", names); }) == "doe.model.122");
  CHECK(error_id([&] { parse_term("x1^0", names); }) == "doe.model.122");
  CHECK(error_id([&] { parse_term("", names); }) == "doe.model.122");
  CHECK(error_id([&] { Model::parse({"x1", "A"}, names); }) == "doe.model.123");
}

TEST_CASE("Model matrix evaluates every term at the coded settings", "[doe]") {
  const Model m = Model::quadratic(2);
  Eigen::MatrixXd c(1, 2);
  c << 0.5, -2.0;
  const Eigen::MatrixXd x = m.matrix(c);
  CHECK(x(0, 0) == 1.0);
  CHECK(x(0, 3) == -1.0);  // AB
  CHECK(x(0, 5) == 4.0);   // B^2
  CHECK(error_id([&] { m.matrix(Eigen::MatrixXd::Zero(2, 3)); }) == "doe.fit.204");
}
