#include "doe/equation.hpp"

#include <catch2/catch.hpp>

#include "doe/fit.hpp"
#include "doe/testdata/seed_article.hpp"
#include "doe/testdata/test_support.hpp"

using namespace ricecal::doe;
using namespace ricecal::doe::testing;

namespace {
// Reduced model of Eqs 15-17 refitted to Table 8, expanded to actual units with the coding of
// Table 7 (centre = midpoint of low/high, as Design-Expert codes).
Polynomial reduced_actual(const Eigen::VectorXd& y, const std::vector<Coding>& coding,
                          const std::vector<std::string>& terms) {
  std::vector<std::string> names;
  for (const auto& c : coding) names.push_back(c.name);
  const Fit f = fit_model(Model::parse(terms, names), table8_coded(), y, coding);
  return actual_equation(f);
}
double coef(const Polynomial& p, const std::string& term, const std::vector<std::string>& names) {
  return p.coefficient(parse_term(term, names));
}
}  // namespace

TEST_CASE("Eq 15 (primary bending force, actual units) reproduces at printed precision", "[doe]") {
  // Table 7 primary: z2 1.2e12..1.45e12 N/m3, z4 36.1..38 MPa, z5 0.3..0.55 mm.
  const std::vector<Coding> c = {coding_from_levels("z2", "N/m3", 1.2e12, 1.325e12, 1.45e12),
                                 coding_from_levels("z4", "MPa", 36.1, 37.05, 38.0),
                                 coding_from_levels("z5", "mm", 0.3, 0.425, 0.55)};
  const std::vector<std::string> n = {"z2", "z4", "z5"};
  const Polynomial p = reduced_actual(table8_y1(), c, {"z2", "z4", "z5", "z4*z5", "z2^2", "z5^2"});
  CHECK(matches_significant(coef(p, "Intercept", n), -5.12252, 6));
  CHECK(matches_significant(coef(p, "z2", n), 8.91703e-12, 6));
  CHECK(matches_significant(coef(p, "z4", n), -0.059895, 5));
  CHECK(matches_significant(coef(p, "z5", n), -6.12928, 6));
  CHECK(matches_significant(coef(p, "z4*z5", n), 0.387368, 6));
  CHECK(matches_significant(coef(p, "z2^2", n), -2.99284e-24, 6));
  CHECK(matches_significant(coef(p, "z5^2", n), -9.20084, 6));
}

TEST_CASE("Eq 16 (secondary bending force) reproduces with the midpoint coding of asymmetric z1 levels", "[doe]") {
  // Table 7 secondary: z1 levels 0.99e12 / 1.0e12 / 1.1e12 are asymmetric; coded 0 = midpoint 1.045e12.
  const std::vector<Coding> c = {coding_from_levels("z1", "N/m3", 0.99e12, 1.0e12, 1.1e12),
                                 coding_from_levels("z4", "MPa", 23.275, 24.35, 25.425),
                                 coding_from_levels("z5", "mm", 0.53125, 0.6875, 0.84375)};
  CHECK(c[0].asymmetric());
  const std::vector<std::string> n = {"z1", "z4", "z5"};
  const Polynomial p = reduced_actual(table8_y2(), c, {"z1", "z4", "z5", "z4*z5", "z1^2", "z5^2"});
  CHECK(matches_significant(coef(p, "Intercept", n), -33.47524, 7));
  CHECK(matches_significant(coef(p, "z1", n), 6.95909e-11, 6));
  CHECK(matches_significant(coef(p, "z4", n), -0.151767, 6));
  CHECK(matches_significant(coef(p, "z5", n), -2.80166, 6));
  CHECK(matches_significant(coef(p, "z4*z5", n), 0.348279, 6));
  CHECK(matches_significant(coef(p, "z1^2", n), -3.21444e-23, 6));
  CHECK(matches_significant(coef(p, "z5^2", n), -3.7985, 5));
}

TEST_CASE("Eq 17 (tertiary bending force) reproduces except the z5 coefficient's last digits", "[doe]") {
  // Table 7 tertiary: z5 levels 0.6375 / 0.825 / 1.1025 are asymmetric; coded 0 = midpoint 0.87.
  const std::vector<Coding> c = {coding_from_levels("z2", "N/m3", 2.475e11, 2.65e11, 2.825e11),
                                 coding_from_levels("z3", "MPa", 20.7, 21.3, 21.9),
                                 coding_from_levels("z5", "mm", 0.6375, 0.825, 1.1025)};
  const std::vector<std::string> n = {"z2", "z3", "z5"};
  const Polynomial p = reduced_actual(table8_y3(), c, {"z2", "z3", "z5", "z2*z3", "z2^2", "z5^2"});
  CHECK(matches_significant(coef(p, "Intercept", n), 16.16817, 7));
  CHECK(matches_significant(coef(p, "z2", n), -1.11429e-12, 6));
  CHECK(matches_significant(coef(p, "z3", n), -1.57661, 6));
  CHECK(matches_significant(coef(p, "z2*z3", n), 6.80952e-12, 6));
  CHECK(matches_significant(coef(p, "z2^2", n), -2.51429e-22, 6));
  CHECK(matches_significant(coef(p, "z5^2", n), -2.87663, 6));
  // NOT reproduced: printed 4.542998; the data imply 4.5429761 (exact rational expansion with
  // Python fractions of the numpy refit), a difference of 2.2e-5 in the 6th digit.
  CHECK(coef(p, "z5", n) == Approx(4.5429761).epsilon(1e-7));
}

TEST_CASE("Actual-unit expansion is exact for a one-factor quadratic around 1e12", "[doe]") {
  // y = b0 + b1 x + b2 x², x = (z − c)/h ⇒ a2 = b2/h², a1 = b1/h − 2 b2 c/h², a0 = b0 − b1 c/h + b2 c²/h².
  const double b0 = 1.25, b1 = -0.5, b2 = 0.375;
  const double c = 1.325e12, h = 1.25e11;
  Polynomial coded;
  coded.terms = {Term{{0}}, Term{{1}}, Term{{2}}};
  coded.coefficients = {b0, b1, b2};
  const Polynomial a = to_actual_units(coded, {coding_from_range("z", "N/m3", c - h, c + h)});
  const long double C = c, H = h;
  CHECK(a.coefficients[2] == Approx(static_cast<double>(b2 / (H * H))).epsilon(1e-15));
  CHECK(a.coefficients[1] == Approx(static_cast<double>(b1 / H - 2 * b2 * C / (H * H))).epsilon(1e-15));
  CHECK(a.coefficients[0] == Approx(static_cast<double>(b0 - b1 * C / H + b2 * C * C / (H * H))).epsilon(1e-15));
  // evaluating the actual polynomial at raw values reproduces the coded one
  for (double x : {-1.0, -0.3, 0.0, 0.7, 1.0}) {
    Eigen::VectorXd z(1), xc(1);
    z << c + h * x;
    xc << x;
    CHECK(a.evaluate(z) == Approx(coded.evaluate(xc)).epsilon(1e-12));
  }
}

TEST_CASE("Actual-unit expansion of a cubic three-factor polynomial with 1e12 factors matches the coded one", "[doe]") {
  const std::vector<Coding> c = {coding_from_range("kn", "N/m3", 6e11, 1e12),
                                 coding_from_range("ks", "N/m3", 2.1e12, 3.6e12),
                                 coding_from_range("r", "mm", 1.875, 5.0)};
  Polynomial coded;
  const std::vector<std::string> n = {"kn", "ks", "r"};
  for (const char* t : {"Intercept", "kn", "ks", "r", "kn*ks", "kn*r", "ks^2", "kn^2*ks", "r^3", "kn*ks*r"})
    coded.terms.push_back(parse_term(t, n));
  coded.coefficients = {3.0, -1.5, 0.25, 2.0, 0.75, -0.125, 1.0, -0.5, 0.3, 0.9};
  const Polynomial a = to_actual_units(coded, c);
  for (double u : {-1.0, -0.25, 0.5, 1.0}) {
    Eigen::VectorXd x(3), z(3);
    x << u, -u * 0.5, 0.8 - u * 0.2;
    for (int j = 0; j < 3; ++j) z(j) = c[j].to_actual(x(j));
    CHECK(a.evaluate(z) == Approx(coded.evaluate(x)).epsilon(1e-12));
  }
}

TEST_CASE("A non-hierarchical coded model gains lower-order terms in actual units", "[doe]") {
  Polynomial coded;
  coded.terms = {Term{{0}}, Term{{2}}};  // intercept + A² only
  coded.coefficients = {1.0, 1.0};
  const Polynomial a = to_actual_units(coded, {coding_from_range("z", "", 1.0, 3.0)});  // x = z − 2
  REQUIRE(a.terms.size() == 3);
  CHECK(a.coefficient(Term{{1}}) == Approx(-4.0));
  CHECK(a.coefficient(Term{{0}}) == Approx(5.0));
  CHECK(a.coefficient(Term{{2}}) == Approx(1.0));
}
