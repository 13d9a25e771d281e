// The calibration layer's outputs: JSON with a number that is not one is refused (naming the
// file and the JSON pointer) before anything is written; an undefined statistic is null
// beside its reason; the analyze result nulls only what the fit explains.
#include <catch2/catch.hpp>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <sstream>

#include "calibration/analysis/analysis.hpp"
#include "calibration/analysis/atomic_write.hpp"
#include "calibration/analysis/result_json.hpp"
#include "calibration/error.hpp"
#include "calibration/runner/testing/test_simulators.hpp"

using namespace ricecal::calibration;
namespace fs = std::filesystem;
using Json = nlohmann::ordered_json;

namespace {
std::string text(const fs::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}
}  // namespace

TEST_CASE("A JSON output with NaN is refused naming the file and the pointer, and the old file stays",
          "[calibration]") {
  const fs::path dir = testing::fresh_test_dir("finite-json");
  const fs::path path = dir / "result.json";
  Json doc = {{"fit", {{"r2", 0.9}, {"press", 1.5}}}};
  write_json_atomically(path, doc);
  CHECK(text(path) == doc.dump(1) + "\n");
  doc["fit"]["press"] = std::numeric_limits<double>::quiet_NaN();
  try {
    write_json_atomically(path, doc);
    FAIL("a NaN was written");
  } catch (const Error& e) {
    CHECK(e.id() == "calibration.output.300");
    CHECK(e.location() == "/fit/press");
    CHECK_THAT(e.message(), Catch::StartsWith("result.json would hold NaN here"));
  }
  CHECK(text(path) == Json{{"fit", {{"r2", 0.9}, {"press", 1.5}}}}.dump(1) + "\n");  // as it was
  std::size_t files = 0;
  for (const auto& e : fs::directory_iterator(dir)) files += e.is_regular_file();
  CHECK(files == 1);  // no temporary file left either
  CHECK_THROWS_WITH(json_text(nlohmann::json{{"x", -std::numeric_limits<double>::infinity()}}, "the result", 2),
                    Catch::StartsWith("[calibration.output.300] /x: the result would hold -Infinity"));
  CHECK(json_text(nlohmann::json{{"x", 1}}, "the result", 2) == "{\n  \"x\": 1\n}\n");
  CHECK_THROWS_WITH(require_finite_output(doc, "the study result"),
                    Catch::StartsWith("[calibration.output.300] /fit/press: the study result would hold NaN"));
  fs::remove_all(dir);
}

TEST_CASE("An undefined statistic is null beside its reason, a defined one is the number", "[calibration]") {
  Json r = Json::object();
  put_statistic(r, "t", 2.5, "unused");
  put_statistic(r, "p", std::nan(""), "the fit is exact");
  put_statistic(r, "rel_error_pct", std::numeric_limits<double>::infinity(), "the measured mean is 0");
  CHECK(r["t"] == 2.5);
  CHECK(r["p"].is_null());
  CHECK(r["rel_error_pct"].is_null());
  CHECK(r["undefined"] == Json{{"p", "the fit is exact"}, {"rel_error_pct", "the measured mean is 0"}});
  CHECK_NOTHROW(require_finite_output(r, "the record"));
  CHECK_FALSE(Json{{"t", 1}}.contains("undefined"));
}

TEST_CASE("The analyze result nulls only the statistics the fit explains, any other NaN is refused",
          "[calibration][analyze]") {
  // A saturated 2x2 factorial: std_dev, intervals, F and p undefined, each with its reason.
  const AnalyzeFile f = parse_analyze_file(R"({"format": "ricecal-analyze/1",
    "factors": [{"name": "x1", "low": 1, "high": 3}, {"name": "x2", "low": 10, "high": 20}],
    "runs": {"units": "coded", "levels": [[-1, -1], [1, -1], [-1, 1], [1, 1]]},
    "responses": [{"name": "y", "values": [1.0, 2.1, 2.9, 4.2]}], "model": "2fi"})",
                                           "saturated");
  Analysis a = analyze(f);
  const Json j = result_json(f, a);
  CHECK_NOTHROW(json_text(j, "the result"));
  const Json& r = j["responses"][0];
  CHECK(r["fit"]["std_dev"].is_null());
  CHECK_THAT(r["undefined"]["fit"]["std_dev"].get<std::string>(), Catch::Contains("saturated"));
  CHECK(r["coefficient_details"][1]["std_error"].is_null());
  CHECK_THAT(r["undefined"]["coefficient_details"].get<std::string>(), Catch::Contains("saturated"));
  CHECK(r["fit"]["r2"] == 1.0);
  // A NaN the fit does not explain (a corrupted estimate) is not hidden as null.
  a.responses[0].full.coefficients[1].estimate = std::nan("");
  CHECK_THROWS_WITH(json_text(result_json(f, a), "the result"),
                    Catch::StartsWith("[calibration.output.300] /responses/0/coefficient_details/1/estimate"));
  a = analyze(f);
  a.responses[0].full.statistics.r2 = std::nan("");  // r2 has no reason in FitStatistics::undefined
  CHECK_THROWS_WITH(json_text(result_json(f, a), "the result"), Catch::Contains("/fit/r2: the result would hold NaN"));
}

TEST_CASE("Analyze refuses inputs whose results would not be numbers, naming them", "[calibration][analyze]") {
  auto quadratic = [](const std::string& high) {
    return parse_analyze_file(R"({"format": "ricecal-analyze/1",
      "factors": [{"name": "x1", "low": 0, "high": )" +
                                  high + R"(}, {"name": "x2", "low": 0, "high": 1}],
      "runs": {"units": "coded", "levels": [[-1, -1], [1, -1], [-1, 1], [1, 1], [-1.414, 0], [1.414, 0],
                                            [0, -1.414], [0, 1.414], [0, 0], [0, 0], [0, 0]]},
      "responses": [{"name": "y", "values": [1.1, 2.0, 3.2, 4.1, 1.2, 3.6, 1.9, 4.4, 2.5, 2.6, 2.4]}],
      "model": "quadratic"})",
                              "q");
  };
  CHECK_NOTHROW(analyze(quadratic("1e-100")));  // x1^2 coefficient ~1e200: large, finite
  try {
    analyze(quadratic("1e-200"));
    FAIL("an infinite coefficient was computed without a word");
  } catch (const Error& e) {
    CHECK(e.id() == "analyze.fit.202");
    CHECK(e.location() == "/factors/0");
    CHECK_THAT(e.message(), Catch::Contains("x1^2") && Catch::Contains("give x1 in a smaller unit"));
  }
}
