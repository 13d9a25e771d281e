#include <catch2/catch.hpp>

#include "calibration/error.hpp"
#include "calibration/runner/run_key.hpp"
#include "calibration/runner/testing/test_simulators.hpp"

#include <cmath>
#include <cstdlib>
#include <fstream>
#include <limits>

using namespace ricecal::calibration;
using nlohmann::json;

TEST_CASE("canonical JSON sorts keys, drops whitespace and keeps 1 and 1.0 apart", "[calibration][runner]") {
  const json a = json::parse(R"({"b": {"y": [1, 2.5, true, null], "x": "s"}, "a": 1})");
  CHECK(canonical_json(a) == R"({"a":1,"b":{"x":"s","y":[1,2.5,true,null]}})");
  CHECK(canonical_json(json(1)) == "1");
  CHECK(canonical_json(json(1.0)) == "1.0");
  CHECK(canonical_json(json(-0.0)) == "-0.0");
  CHECK(canonical_json(json(std::uint64_t{18446744073709551615ULL})) == "18446744073709551615");
  // Strings are escaped as JSON requires (the same text nlohmann writes).
  const json odd = {{"a\"b", "\u00fc\n\t\\"}, {"plain", "x/y~z"}};
  CHECK(canonical_json(odd) == odd.dump());
}

TEST_CASE("canonical JSON writes the shortest text that reads back to the same double", "[calibration][runner]") {
  for (const double v : {0.1, 1.0 / 3.0, 0.1 + 0.2, 1e300, 5e-324, -2.5e-8, 123456789.125}) {
    const std::string t = canonical_json(json(v));
    CHECK(std::strtod(t.c_str(), nullptr) == v);
    CHECK(t.size() <= 24);
  }
  CHECK(canonical_json(json(0.1 + 0.2)) == "0.30000000000000004");
  CHECK(canonical_json(json(1e300)) == "1e+300");
}

TEST_CASE("a NaN or infinite setting is an error naming its JSON pointer", "[calibration][runner]") {
  json s = {{"bonds", {{"a/b", {1.0, std::numeric_limits<double>::quiet_NaN()}}}}};
  try {
    canonical_json(s, "run 3 /settings");
    FAIL("no error");
  } catch (const Error& e) {
    CHECK(e.id() == "runner.settings.311");
    CHECK(e.location() == "run 3 /settings/bonds/a~1b/1");
  }
  CHECK_THROWS_AS(canonical_json(json(std::numeric_limits<double>::infinity())), Error);
}

TEST_CASE("the run key changes with identity, settings or seed, and only with them", "[calibration][runner]") {
  const std::string k = run_key("sim/1", R"({"x":1})", 7);
  CHECK(k.size() == 32);
  CHECK(k.find_first_not_of("0123456789abcdef") == std::string::npos);
  CHECK(run_key("sim/1", R"({"x":1})", 7) == k);
  CHECK(run_key("sim/2", R"({"x":1})", 7) != k);
  CHECK(run_key("sim/1", R"({"x":1.0})", 7) != k);
  CHECK(run_key("sim/1", R"({"x":1})", 8) != k);
  // The parts are length-prefixed: moving a character from one to the other is a new key.
  CHECK(run_key("ab", "c", 1) != run_key("a", "bc", 1));
  CHECK(content_hash("") != content_hash(" "));
}

TEST_CASE("a file's content hash follows its bytes, and a folder or missing file has none", "[calibration][runner]") {
  const auto dir = testing::fresh_test_dir("filehash");
  const auto f = dir / "script.sh";
  std::ofstream(f) << "echo 1\n";
  const auto h1 = file_content_hash(f);
  REQUIRE(h1);
  CHECK(*h1 == content_hash("echo 1\n"));
  std::ofstream(f) << "echo 2\n";
  CHECK(file_content_hash(f) != h1);
  CHECK_FALSE(file_content_hash(dir));
  CHECK_FALSE(file_content_hash(dir / "missing"));
  std::filesystem::remove_all(dir);
}
