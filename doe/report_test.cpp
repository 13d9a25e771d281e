#include "doe/report.hpp"

#include <catch2/catch.hpp>

#include <limits>
#include <regex>
#include <sstream>

#include "doe/testdata/collinear_reference.hpp"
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

TEST_CASE("Columns stay apart for any magnitude (VIF 1e15, intervals of 1e8)", "[doe]") {
  // A near copy of a factor (testdata/collinear_reference.hpp, VIF 9.8e14): every number in
  // the coefficient table is wider than its column.
  const auto& c = collinear_cases()[8];
  Eigen::MatrixXd x(static_cast<Eigen::Index>(c.y.size()), c.factors);
  for (Eigen::Index i = 0; i < x.rows(); ++i)
    for (Eigen::Index j = 0; j < x.cols(); ++j)
      x(i, j) = c.settings[static_cast<std::size_t>(i)][static_cast<std::size_t>(j)];
  const Fit f = fit_model(Model::linear(3), x, Eigen::Map<const Eigen::VectorXd>(c.y.data(), x.rows()));
  const std::string table = format_coefficients(f);
  std::istringstream lines(table);
  std::string line;
  std::getline(lines, line);  // header
  while (std::getline(lines, line)) {
    if (line.rfind("Intercept", 0) == 0 || line.rfind("N/A", 0) == 0) continue;
    INFO(line);
    // Factor, coefficient, df, std error, CI low, CI high, VIF: seven cells apart.
    std::istringstream cells(line);
    std::vector<std::string> v;
    for (std::string cell; cells >> cell;) v.push_back(cell);
    CHECK(v.size() == 7);
    CHECK_FALSE(std::regex_search(line, std::regex("e[+-][0-9]{2,3}[-0-9]")));
  }
  CHECK(format_number(std::numeric_limits<double>::infinity()) == "N/A");
  CHECK(format_number(std::numeric_limits<double>::quiet_NaN()) == "N/A");
}

TEST_CASE("Computed levels print without their round-off, user numbers as given", "[doe]") {
  CHECK(shortest_text(36.1) == "36.1");
  CHECK(shortest_text(37.05 - 0.95) == "36.099999999999994");  // centre − half-range
  CHECK(rounded_text(37.05 - 0.95) == "36.1");
  CHECK(rounded_text(1.045e12) == "1.045e+12");
  CHECK(rounded_text(0.1 + 0.2) == "0.3");
}
