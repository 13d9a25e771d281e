#include "doe/fit_summary.hpp"

#include <catch2/catch.hpp>

#include "doe/testdata/seed_article.hpp"

using namespace ricecal::doe;
using namespace ricecal::doe::testing;

TEST_CASE("Fit summary of a Box-Behnken suggests the quadratic and marks the cubic aliased", "[doe]") {
  const FitSummary s = fit_summary(table8_coded(), table8_y1());
  REQUIRE(s.sequential.size() == 5);
  // Orthogonal BBD: sequential SS are sums of the term SS, 8·b² for the linear terms
  // (b = 0.12325, 0.0995, 0.05025 from numpy lstsq) and 4·b² for the interactions.
  const double linear = 8 * (0.12325 * 0.12325 + 0.0995 * 0.0995 + 0.05025 * 0.05025);
  CHECK(s.sequential[1].source == "Linear vs Mean");
  CHECK(s.sequential[1].ss == Approx(linear).epsilon(1e-12));
  CHECK(s.sequential[1].df == 3);
  // F against the linear model's residual: (0.2209275/3) / ((0.339871 − 0.2209275)/13)
  CHECK(*s.sequential[1].f == Approx((linear / 3) / ((0.339871059 - linear) / 13)).epsilon(1e-6));
  CHECK(s.sequential[2].ss == Approx(4 * (0.011 * 0.011 + 0.0065 * 0.0065 + 0.046 * 0.046)).epsilon(1e-12));
  CHECK(s.sequential[3].ss == Approx(0.330231 - linear - 0.009117).epsilon(1e-5));
  CHECK(*s.sequential[3].p < 0.05);
  CHECK(s.sequential[4].aliased);  // A³ = A on three levels
  CHECK(s.orders[3].aliased);
  CHECK(s.orders[2].statistics.r2 == Approx(0.971637).epsilon(1e-5));
  REQUIRE(s.orders[2].lack_of_fit_p.has_value());
  CHECK(*s.orders[2].lack_of_fit_p == Approx(0.4872).margin(5e-5));
  CHECK(s.suggested == "Quadratic");
}

TEST_CASE("Polynomial orders have the expected numbers of terms", "[doe]") {
  CHECK(polynomial_order(3, 0).size() == 1);
  CHECK(polynomial_order(3, 2).size() == 7);
  CHECK(polynomial_order(3, 4).size() == 20);  // C(3+3, 3)
}
