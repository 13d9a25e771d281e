#include <catch2/catch.hpp>

#include "calibration/audit/scale_factor.hpp"
#include "calibration/audit/slips.hpp"

using namespace ricecal::calibration;

TEST_CASE("Printed values agree to their printed precision", "[calibration][audit]") {
  const auto p = *parse_printed("0.4217");
  CHECK(p.half_unit == Approx(0.00005));
  CHECK(p.agrees(0.42174));
  CHECK_FALSE(p.agrees(0.42176));
  CHECK(parse_printed("<0.0001")->agrees(0.00003));
  CHECK_FALSE(parse_printed("<0.0001")->agrees(0.0002));
  CHECK(parse_printed("> 0.97")->agrees(0.978));
  CHECK(parse_printed("8.91703e-12")->agrees(8.917034e-12));
  CHECK_FALSE(parse_printed("93.0")->agrees(93.06));
  CHECK_FALSE(parse_printed("abc"));
}

TEST_CASE("Single-number slips are named: sign, power of ten, one digit", "[calibration][audit]") {
  CHECK(find_slip(*parse_printed("-0.0822"), 0.08217)->kind == "sign");
  CHECK(find_slip(*parse_printed("-1.95765e-08"), -1.957651e-09)->kind == "power_of_ten");
  const auto d = find_slip(*parse_printed("-1.647"), -1.641667);
  REQUIRE(d);
  CHECK(d->kind == "digit");
  CHECK(d->text.find("'1' dropped") != std::string::npos);
  CHECK(find_slip(*parse_printed("1.1025"), 1.0125)->text.find("swapped") != std::string::npos);
  CHECK_FALSE(find_slip(*parse_printed("2.5"), 3.7));
}

TEST_CASE("A uniform scale factor is found robustly despite one wrong cell", "[calibration][audit]") {
  std::vector<std::pair<PrintedValue, double>> cells;
  const double computed[] = {0.2528, 0.09974, 0.01570, 0.08102, 0.05631, 0.2731};
  for (double c : computed) cells.emplace_back(*parse_printed(std::to_string(25.0 * c).substr(0, 6)), c);
  cells.emplace_back(*parse_printed("0.0014"), 0.5);  // a cell that does not follow
  const auto s = find_scale_factor(cells, {5, 12});
  REQUIRE(s);
  CHECK(s->k == Approx(25.0).epsilon(1e-3));
  CHECK(s->cells.size() == 6);
  CHECK(s->nice == "25 = 5^2");
  // Values that already agree (k = 1) give no scale factor.
  std::vector<std::pair<PrintedValue, double>> same;
  for (double c : computed) same.emplace_back(*parse_printed(std::to_string(c).substr(0, 6)), c);
  CHECK_FALSE(find_scale_factor(same));
}
