#include "doe/report.hpp"

#include <catch2/catch.hpp>

#include "doe/testdata/seed_article.hpp"

using namespace ricecal::doe;
using namespace ricecal::doe::testing;

TEST_CASE("The ANOVA page lists every source in Design-Expert's layout", "[doe]") {
  const Fit f = fit_model(Model::quadratic(3), table8_coded(), table8_y1());
  const std::string s = format_anova(f, "primary force");
  for (const char* src : {"Model", "A^2", "Residual", "Lack of Fit", "Pure Error", "Cor Total", "Type III - Partial"})
    CHECK_THAT(s, Catch::Contains(src));
  CHECK_THAT(s, Catch::Contains("< 0.0001"));
  CHECK_THAT(format_fit_statistics(f), Catch::Contains("Adeq Precision"));
  CHECK_THAT(format_coefficients(f), Catch::Contains("VIF"));
  CHECK_THAT(format_equation(coded_equation(f), {}, "F1"), Catch::StartsWith("F1 = 1.0488 + 0.12325*A"));
}

TEST_CASE("The fit summary page names the suggested order", "[doe]") {
  const std::string s = format_fit_summary(fit_summary(table8_coded(), table8_y1()));
  CHECK_THAT(
      s, Catch::Contains("Quadratic vs 2FI") && Catch::Contains("Aliased") && Catch::Contains("Suggested: Quadratic"));
}

TEST_CASE("Numbers print with 4 significant digits like Design-Expert", "[doe]") {
  CHECK(format_number(0.123456) == "0.1235");
  CHECK(format_number(0.99996) == "1.000");
  CHECK(format_number(26.6444) == "26.64");
  CHECK(format_number(1.0e12) == "1.000e+12");
  CHECK(format_number(0.0) == "0.0000");
}
