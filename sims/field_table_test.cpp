#include "sims/field_table.hpp"

#include <catch2/catch.hpp>

#include <array>
#include <limits>

using namespace ricecal::sims;
using nlohmann::json;

namespace {
struct Sample {
  double length_m = 0.1;
  int count = 3;
  std::int64_t seed = 1;
  bool flag = false;
  std::string mode = "a";
  std::vector<double> sizes_m{0.001};
};
const std::array<Field<Sample>, 6> kFields{{
    {"length_m", &Sample::length_m, "m", above(0, 1), "a length"},
    {"count", &Sample::count, "", closed(1, 100), "a count"},
    {"seed", &Sample::seed, "", closed(0, 9007199254740991.0), "a seed"},
    {"flag", &Sample::flag, "", yes_no(), "a flag"},
    {"mode", &Sample::mode, "", one_of("a|b"), "a mode"},
    {"sizes_m", &Sample::sizes_m, "m", above(0, 0.01), "sizes"},
}};
Sample read(const char* text) {
  Sample s;
  read_fields<Sample>(json::parse(text), "/sample", kFields, s);
  return s;
}
std::string problem(const Sample& s) {
  const auto p = validate_fields<Sample>(s, "/sample", kFields);
  return p.empty() ? "" : p.front().text();
}
}  // namespace

TEST_CASE("Field table: a row reads, writes and validates its member", "[sims]") {
  const Sample s = read(R"({"length_m": 0.5, "count": 7, "seed": 9007199254740991, "flag": true, "mode": "b"})");
  CHECK(s.length_m == 0.5);
  CHECK(s.count == 7);
  CHECK(s.seed == 9007199254740991);
  CHECK(s.flag);
  CHECK(problem(s).empty());
  CHECK(write_fields<Sample>(s, kFields).at("mode") == "b");
  CHECK(read(R"({"note": "free text"})").count == 3);
}

TEST_CASE("Field table: ranges are checked with their bounds, open or closed", "[sims]") {
  Sample s;
  s.length_m = 0;
  CHECK(problem(s) ==
        "[sims.settings.113] /sample/length_m: 0 m is outside the range (0, 1] m (a length): it must be greater than 0 "
        "m");
  s.length_m = 1;
  CHECK(problem(s).empty());
  s.length_m = std::numeric_limits<double>::quiet_NaN();
  CHECK(problem(s).find("[sims.settings.110] /sample/length_m: nan is not a finite number") == 0);
  s = Sample{};
  s.sizes_m = {0.001, 0.02};
  CHECK(problem(s).find("/sample/sizes_m/1: 0.02 m is outside the range (0, 0.01] m") != std::string::npos);
  s = Sample{};
  s.mode = "c";
  CHECK(problem(s) == "[sims.settings.115] /sample/mode: 'c' is not one of a|b (a mode)");
}

TEST_CASE("Field table: integers are read as integers and bounded before they are stored, never wrapped", "[sims]") {
  CHECK(read(R"({"count": 7.0})").count == 7);  // JSON has one number type
  CHECK(read(R"({"count": 5e1})").count == 50);
  CHECK_THROWS_WITH(read(R"({"count": 4294967299})"),
                    Catch::Contains("[sims.settings.113] /sample/count: 4294967299 is outside the range [1, 100]"));
  CHECK_THROWS_WITH(read(R"({"count": 0})"), Catch::Contains("/sample/count") && Catch::Contains("at least 1"));
  CHECK_THROWS_WITH(read(R"({"seed": 18446744073709551615})"), Catch::Contains("/sample/seed"));
  CHECK_THROWS_WITH(read(R"({"seed": -1})"), Catch::Contains("/sample/seed"));
  CHECK_THROWS_WITH(read(R"({"count": 2.5})"),
                    Catch::Contains("[sims.settings.103] /sample/count: expected an integer, got number 2.5"));
  // A whole number written as 1e9 or 1000000000.0 is an integer, out of range here, not "not an integer".
  for (const char* big : {R"({"count": 1e9})", R"({"count": 1000000000.0})"})
    CHECK_THROWS_WITH(read(big), Catch::Contains("[sims.settings.113] /sample/count: 1e+09 is outside the range "
                                                 "[1, 100]") &&
                                     Catch::Contains("it must be at most 100"));
  CHECK_THROWS_WITH(read(R"({"count": 1e300})"),
                    Catch::Contains("[sims.settings.113] /sample/count: 1e+300 is outside"));
  CHECK_THROWS_WITH(read(R"({"count": -0.5})"),
                    Catch::Contains("[sims.settings.103] /sample/count: expected an integer"));
  CHECK_THROWS_WITH(read(R"({"flag": 1})"), Catch::Contains("expected true or false"));
  CHECK_THROWS_WITH(read(R"({"lenght_m": 1})"), Catch::Contains("[sims.settings.102] /sample/lenght_m: unknown key") &&
                                                    Catch::Contains("length_m"));
}

TEST_CASE("Field table: --list lines show key, unit, range and help", "[sims]") {
  const auto lines = describe_fields<Sample>(kFields);
  REQUIRE(lines.size() == 6);
  CHECK(lines[0].find("length_m") == 0);
  CHECK(lines[0].find(" m ") != std::string::npos);
  CHECK(lines[0].find("(0, 1]") != std::string::npos);
  CHECK(lines[0].find("a length") != std::string::npos);
  CHECK(lines[3].find("true|false") != std::string::npos);
  CHECK(lines[4].find("a|b") != std::string::npos);
}

TEST_CASE("Field table: numbers in messages keep a count's digits and stay short otherwise", "[sims]") {
  CHECK(format_number(1000000) == "1000000");
  CHECK(format_number(2147483647.0) == "2147483647");  // 2.14748e+09 would hide which count it was
  CHECK(format_number(4294967299.0) == "4294967299");
  CHECK(format_number(1e9) == "1e+09");
  CHECK(format_number(0.0025) == "0.0025");
  CHECK(format_number(1e308) == "1e+308");
  CHECK(format_number(-3) == "-3");
}
