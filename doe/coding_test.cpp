#include "doe/coding.hpp"

#include <catch2/catch.hpp>
#include <limits>

#include "doe/testdata/test_support.hpp"

using namespace ricecal::doe;
using ricecal::doe::testing::error_id;

TEST_CASE("Coding maps low, centre and high to -1, 0 and +1", "[doe]") {
  const Coding c = coding_from_range("z2", "N/m3", 1.2e12, 1.45e12);
  CHECK(c.centre == 1.325e12);
  CHECK(c.half_range == 1.25e11);
  CHECK(c.to_coded(1.45e12) == 1.0);
  CHECK(c.to_actual(-1.0) == 1.2e12);
  CHECK_FALSE(c.asymmetric());
}

TEST_CASE("Asymmetric three-level coding is reported with the stated centre", "[doe]") {
  const Coding c = coding_from_levels("z1", "N/m3", 0.99e12, 1.0e12, 1.1e12);
  REQUIRE(c.asymmetric());
  CHECK(c.centre == Approx(1.045e12).epsilon(1e-15));
  CHECK(c.to_coded(*c.stated_centre) == Approx(-0.8181818181818).epsilon(1e-12));
  CHECK_THAT(c.asymmetry_note(), Catch::Contains("not the midpoint"));
  CHECK_FALSE(coding_from_levels("z", "", 1, 2, 3).asymmetric());
}

TEST_CASE("Design-Expert letters skip I", "[doe]") {
  CHECK(factor_letter(0) == "A");
  CHECK(factor_letter(7) == "H");
  CHECK(factor_letter(8) == "J");
  CHECK(factor_letter(24) == "Z");
  CHECK(factor_letter(25) == "A'");
}

TEST_CASE("Low not below high, or a NaN level, is refused", "[doe]") {
  std::string what;
  CHECK(error_id([] { coding_from_range("x1", "", 0.8, 0.3); }, &what) == "doe.coding.101");
  CHECK_THAT(what, Catch::Contains("x1/high") && Catch::Contains("must be greater than low 0.8"));
  CHECK(error_id([] { coding_from_range("x1", "", 1, 1); }) == "doe.coding.101");
  CHECK(error_id([] { coding_from_range("x1", "", std::numeric_limits<double>::quiet_NaN(), 1); }) == "doe.coding.102");
}
