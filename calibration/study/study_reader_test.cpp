// The study reader names the JSON path of every mistake and says what would be valid.
#include <catch2/catch.hpp>

#include "calibration/error.hpp"
#include "calibration/study/study.hpp"
#include "calibration/study/study_context.hpp"

using namespace ricecal::calibration;
using nlohmann::json;

namespace {

json valid() {
  return json::parse(R"({
    "format": "ricecal-study/1",
    "simulator": {"analytic": "power_law"},
    "factors": [
      {"name": "a", "unit": "MPa", "low": 1, "high": 2, "setting": "/x/a", "scale": "log"},
      {"name": "b", "low": 1, "high": 2, "setting": "/x/b"}
    ],
    "responses": [{"name": "y", "measured": {"mean": 3, "sd": 0.1, "n": 5}, "goal": "target", "target": 3}],
    "stages": [{"kind": "screening"}, {"kind": "path"}, {"kind": "surface"}, {"kind": "optimum"},
               {"kind": "verification"}]
  })");
}

// The error's id and location when parsing (and checking against the simulator) fails.
std::string failure(const json& j) {
  try {
    const Study s = parse_study(j, "test.json", ".");
    StudyContext ctx(s, 1);
  } catch (const Error& e) {
    return "[" + e.id() + "] " + e.location() + ": " + e.message();
  }
  return "no error";
}

}  // namespace

TEST_CASE("A valid study reads with its defaults filled in", "[calibration][study]") {
  const Study s = parse_study(valid(), "test.json", ".");
  REQUIRE(s.factors.size() == 2);
  CHECK(s.factors[0].log);
  CHECK(s.factors[0].to_setting == 1e6);  // MPa -> Pa
  CHECK(s.factors[0].limit_low == 0);
  CHECK(s.factors[0].centre() == Approx(std::sqrt(2.0)));  // geometric mean of a log factor
  CHECK(s.responses[0].test == "analytic");
  CHECK(s.stages.size() == 5);
  CHECK(std::get<ScreeningOptions>(s.stages[0].options).runs == 12);
  CHECK(std::get<SurfaceOptions>(s.stages[2].options).max_extensions == 3);
}

TEST_CASE("Study errors name the JSON path and the fix", "[calibration][study]") {
  json j = valid();
  j["factors"][1]["lo"] = 1;
  CHECK_THAT(failure(j), Catch::StartsWith("[study.schema.101] /factors/1/lo: unknown key \"lo\"; allowed here:"));

  j = valid();
  j["factors"][0].erase("high");
  CHECK(failure(j) == "[study.schema.102] /factors/0: missing required key \"high\"");

  j = valid();
  j["factors"][1]["high"] = 0.5;
  CHECK(failure(j) == "[study.schema.104] /factors/1/high: 0.5 must be greater than low 1");

  j = valid();
  j["factors"][0]["low"] = 0;
  CHECK_THAT(failure(j), Catch::StartsWith("[study.schema.104] /factors/0/low: a \"log\" factor needs low > 0"));

  j = valid();
  j["factors"][1]["high"] = "NaN";
  CHECK_THAT(failure(j), Catch::StartsWith("[study.schema.105] /factors/1/high: \"NaN\" is not a finite number"));

  j = valid();
  j["factors"][0]["unit"] = "furlong";
  CHECK_THAT(failure(j), Catch::StartsWith("[study.schema.107] /factors/0/unit: unknown unit \"furlong\"") &&
                             Catch::Contains("\"to_setting\""));

  j = valid();
  j["factors"][1]["setting"] = "/x/bb";
  CHECK(failure(j) ==
        "[study.schema.108] /factors/1/setting: \"/x/bb\" names no setting of the test (checked against its default "
        "settings: `ricecal sim TEST --defaults`); \"/x\" has: a, b, c");

  j = valid();
  j["factors"][1]["setting"] = "x/b";
  CHECK_THAT(failure(j), Catch::StartsWith("[study.schema.104] /factors/1/setting: \"x/b\" is not a JSON pointer"));

  j = valid();
  j["stages"] = json::parse(R"([{"kind": "path"}])");
  CHECK_THAT(failure(j), Catch::StartsWith("[study.schema.109] /stages/0: this stage needs a \"screening\" stage"));

  j = valid();
  j["stages"] = json::parse(R"([{"kind": "screening"}, {"kind": "optimum"}])");
  CHECK_THAT(failure(j), Catch::StartsWith("[study.schema.109] /stages/1: this stage needs a \"surface\" stage"));

  j = valid();
  j["stages"][0]["kind"] = "screen";
  CHECK_THAT(failure(j), Catch::StartsWith("[study.schema.107] /stages/0/kind: unknown stage kind \"screen\""));

  j = valid();
  j["stages"][0]["runs"] = 16;
  CHECK(failure(j) == "[study.schema.104] /stages/0/runs: Plackett-Burman designs have 12, 20 or 24 runs");

  j = valid();
  j["responses"][0]["range"] = {0, 2};
  CHECK_THAT(failure(j), Catch::StartsWith("[study.schema.110] /responses/0/target: target 3 lies outside the "
                                           "response's range [0, 2]"));

  j = valid();
  j["responses"][0]["test"] = "bending";
  CHECK_THAT(failure(j), Catch::StartsWith("[study.schema.107] /responses/0/test: no simulator is named \"bending\""));

  j = valid();
  j["format"] = "ricecal-analyze/1";
  CHECK_THAT(failure(j), Catch::StartsWith("[study.schema.104] /format:"));

  j = valid();
  j["simulator"] = {{"analytic", "teapot"}};
  CHECK_THAT(failure(j), Catch::StartsWith("[study.schema.107] /simulator/analytic: unknown analytic simulator"));

  j = valid();
  j["fixed"] = {{"/x/zz", 1}};
  CHECK_THAT(failure(j), Catch::StartsWith("[study.schema.108] /fixed/~1x~1zz: \"/x/zz\" names no setting"));

  j = valid();
  j["factors"][1]["name"] = "a";
  CHECK(failure(j) == "[study.schema.106] /factors/1/name: a second factor named \"a\"");
}

TEST_CASE("A built-in test's settings are checked against its defaults, bonds included", "[calibration][study]") {
  json j = valid();
  j["simulator"] = {{"test", "bending"}};
  j["factors"] = json::parse(R"([{"name": "kn", "unit": "N/m3", "low": 3.4e12, "high": 4.7e12,
                                   "setting": "/bonds/primary_stalks/kn_N_m3"},
                                  {"name": "r", "unit": "mm", "low": 0.3, "high": 0.8,
                                   "setting": "/bonds/primary_stalk/radius_m"}])");
  j["responses"] = json::parse(R"([{"name": "peak_force_N", "target": 1.013}])");
  CHECK_THAT(failure(j), Catch::StartsWith("[study.schema.108] /factors/1/setting: \"/bonds/primary_stalk/radius_m\" "
                                           "names no setting") &&
                             Catch::Contains("\"/bonds\" has: ") && Catch::Contains("primary_stalks"));
  j["factors"][1]["setting"] = "/bonds/primary_stalks/radius_m";
  CHECK(failure(j) == "no error");
}
