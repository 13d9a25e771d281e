#include "base/json_number.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using ricecal::check_integer;
using ricecal::check_real;
using ricecal::IntegerRange;
using ricecal::RealRange;
using nlohmann::json;

namespace {
std::string integer_problem(const json& v, const IntegerRange& r) { return check_integer(v, "/p", r).message(); }
std::string real_problem(const json& v, const RealRange& r) { return check_real(v, "/p", r).message(); }
}  // namespace

TEST_CASE("Integers are read as integers with bounds, never wrapped", "[base]") {
  const IntegerRange rings{1, 10000};
  CHECK(check_integer(json(600), "/p", rings).value == 600);
  CHECK(check_integer(json(1e3), "/p", rings).value == 1000);  // JSON has one number type
  CHECK(check_integer(json::parse("1000.0"), "/p", rings).ok());
  CHECK(integer_problem(json::parse("4294967903"), rings) == "/p: 4294967903 is out of range: give an integer in 1..10000");
  CHECK(integer_problem(json(2147483647), rings) == "/p: 2147483647 is out of range: give an integer in 1..10000");
  CHECK(integer_problem(json::parse("1e9"), rings) == "/p: 1000000000 is out of range: give an integer in 1..10000");
  CHECK(integer_problem(json(-1), rings) == "/p: -1 is out of range: give an integer in 1..10000");
  CHECK(integer_problem(json(0), rings) == "/p: 0 is out of range: give an integer in 1..10000");
  CHECK(integer_problem(json(1.5), rings) == "/p: 1.5 is not a whole number; give an integer in 1..10000");
  CHECK(integer_problem(json::parse("18446744073709551615"), rings) ==
        "/p: 18446744073709551615 is out of range: give an integer in 1..10000");
  CHECK(integer_problem(json::parse("1e30"), IntegerRange{}) ==
        "/p: 1e+30 is out of range: give an integer in -9223372036854775808..9223372036854775807");
  CHECK(integer_problem(json(-9223372036854775807.0 * 2), IntegerRange{}) ==
        "/p: -1.8446744073709552e+19 is out of range: give an integer in -9223372036854775808..9223372036854775807");
  CHECK(integer_problem(json("12"), rings) == "/p: expected an integer in 1..10000, found string \"12\"");
  CHECK(integer_problem(json(true), rings) == "/p: expected an integer in 1..10000, found true");
  CHECK(integer_problem(json(nullptr), rings) == "/p: expected an integer in 1..10000, found null");
  CHECK(integer_problem(json::array(), rings) == "/p: expected an integer in 1..10000, found an array");
  CHECK(integer_problem(json(std::nan("")), rings) == "/p: NaN is not a finite number; give an integer in 1..10000");
  // Extreme but representable values at the bounds.
  const IntegerRange all{};
  CHECK(check_integer(json(std::numeric_limits<std::int64_t>::min()), "/p", all).value ==
        std::numeric_limits<std::int64_t>::min());
  CHECK(check_integer(json::parse("9223372036854775807"), "/p", all).value == std::numeric_limits<std::int64_t>::max());
  CHECK_FALSE(check_integer(json::parse("9223372036854775808"), "/p", all).ok());
  CHECK_FALSE(check_integer(json(9223372036854775808.0), "/p", all).ok());
}

TEST_CASE("Real values are finite and inside their range, each end inclusive or not", "[base]") {
  const RealRange span{.min = 0, .max = 1, .min_inclusive = false};
  CHECK(check_real(json(0.16), "/p", span).value == 0.16);
  CHECK(check_real(json(1), "/p", span).ok());
  CHECK(real_problem(json(0), span) == "/p: 0 is out of range: give a value greater than 0 and at most 1");
  CHECK(real_problem(json(1e308), span) == "/p: 1e+308 is out of range: give a value greater than 0 and at most 1");
  CHECK(real_problem(json(-1e-300), span) ==
        "/p: -1e-300 is out of range: give a value greater than 0 and at most 1");
  CHECK(real_problem(json(std::numeric_limits<double>::infinity()), span) ==
        "/p: Infinity is not a finite number; give a value greater than 0 and at most 1");
  CHECK(real_problem(json("0.1"), span) ==
        "/p: expected a number (greater than 0 and at most 1), found string \"0.1\"");
  const RealRange below{.max = 90, .max_inclusive = false};
  CHECK(real_problem(json(90), below) == "/p: 90 is out of range: give a value less than 90");
  CHECK(RealRange{.min = -90, .max = 90}.text() == "at least -90 and at most 90");
  CHECK(RealRange{}.text() == "any finite value");
  CHECK(check_real(json(-1e308), "/p", RealRange{}).ok());
  // An integer beyond 2^53 is shown as written.
  CHECK(real_problem(json::parse("9007199254740993"), RealRange{.max = 0}) ==
        "/p: 9007199254740993 is out of range: give a value at most 0");
}

TEST_CASE("read_real and read_integer throw the caller's error id at the JSON path", "[base]") {
  const nlohmann::ordered_json j = nlohmann::ordered_json::parse(R"({"rings": 4294967903, "span_m": 0.2})");
  CHECK_THROWS_WITH(ricecal::read_integer(j["rings"], "/plant/primary_stalk/rings", IntegerRange{1, 10000},
                                          "sims.schema.104"),
                    "[sims.schema.104] /plant/primary_stalk/rings: 4294967903 is out of range: give an integer in "
                    "1..10000");
  CHECK(ricecal::read_real(j["span_m"], "/bending/span_m", RealRange{.min = 0, .max = 1}, "sims.schema.104") == 0.2);
  try {
    ricecal::read_real(j["span_m"], "/bending/span_m", RealRange{.min = 0.5, .max = 1}, "sims.schema.104");
    FAIL("no error");
  } catch (const ricecal::Error& e) {
    CHECK(e.id() == "sims.schema.104");
    CHECK(e.location() == "/bending/span_m");
    CHECK(e.message() == "0.2 is out of range: give a value at least 0.5 and at most 1");
  }
}

TEST_CASE("Shortest text reads back as the same double", "[base]") {
  CHECK(ricecal::shortest_text(0.1) == "0.1");
  CHECK(ricecal::shortest_text(1e308) == "1e+308");
  CHECK(ricecal::shortest_text(2.5e-7) == "2.5e-07");
  CHECK(ricecal::shortest_text(0.1 + 0.2) == "0.30000000000000004");
  CHECK(ricecal::shortest_text(-0.0) == "-0");
  CHECK(ricecal::shortest_text(90) == "90");
  CHECK(ricecal::shortest_text(123456.7) == "123456.7");
  CHECK(ricecal::shortest_text(1e15) == "1e+15");
}
