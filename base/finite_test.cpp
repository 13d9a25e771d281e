#include "base/finite.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using nlohmann::json;

TEST_CASE("The first non-finite number is named by its JSON pointer", "[base]") {
  const double inf = std::numeric_limits<double>::infinity();
  json doc = {{"anova", json::array({{{"source", "x1"}, {"f", 2.5}}, {{"source", "x2"}, {"f", std::nan("")}}})},
              {"fit", {{"r2", 0.9}, {"press", -inf}}}};
  auto bad = ricecal::find_non_finite(doc);
  REQUIRE(bad);
  CHECK(bad->pointer == "/anova/1/f");
  CHECK(bad->text() == "NaN");
  doc["anova"][1]["f"] = 1.0;
  bad = ricecal::find_non_finite(doc);
  REQUIRE(bad);
  CHECK(bad->pointer == "/fit/press");
  CHECK(bad->text() == "-Infinity");
  doc["fit"]["press"] = nullptr;
  CHECK_FALSE(ricecal::find_non_finite(doc));
  CHECK(ricecal::find_non_finite(json(inf))->pointer == "/");
  CHECK_FALSE(ricecal::find_non_finite(json::object()));
  CHECK_FALSE(ricecal::find_non_finite(json::array({json::array(), json::object(), 1, "x"})));
}

TEST_CASE("Ordered documents are walked in their key order, keys are escaped", "[base]") {
  nlohmann::ordered_json doc;
  doc["z"] = std::nan("");
  doc["a/b"] = std::numeric_limits<double>::infinity();
  CHECK(ricecal::find_non_finite(doc)->pointer == "/z");
  doc["z"] = 0;
  CHECK(ricecal::find_non_finite(doc)->pointer == "/a~1b");
  CHECK_THROWS_WITH(ricecal::require_finite(doc, "the result", "analyze.output.300"),
                    "[analyze.output.300] /a~1b: the result would hold Infinity here; JSON has no NaN or infinity "
                    "(the library would write null), so it is not written");
}

TEST_CASE("A deep document is walked without recursion", "[base]") {
  json doc = std::nan("");
  for (int i = 0; i < 100000; ++i) doc = json::array({std::move(doc)});
  const auto bad = ricecal::find_non_finite(doc);
  REQUIRE(bad);
  CHECK(bad->pointer.size() == 2 * 100000);
  // nlohmann's destructor is iterative too; the document leaves scope here.
}

TEST_CASE("finite_or_null keeps finite values and turns the rest into null", "[base]") {
  CHECK(ricecal::finite_or_null(1.5) == 1.5);
  CHECK(ricecal::finite_or_null(-0.0) == 0.0);
  CHECK(ricecal::finite_or_null(std::nan("")).is_null());
  CHECK(ricecal::finite_or_null(-std::numeric_limits<double>::infinity()).is_null());
  CHECK(ricecal::finite_or_null(std::numeric_limits<double>::max()) == std::numeric_limits<double>::max());
}

TEST_CASE("finite_json_text dumps a finite document and refuses one that holds NaN", "[base]") {
  nlohmann::ordered_json doc;
  doc["name"] = "y";
  doc["r2"] = 0.5;
  doc["undefined"] = nullptr;
  CHECK(ricecal::finite_json_text(doc, 1, "the result", "t.output.300") == doc.dump(1) + "\n");
  CHECK(ricecal::finite_json_text(json{{"a", 1}}, 2, "the result", "t.output.300") == "{\n  \"a\": 1\n}\n");
  doc["fit"] = {{"press", std::nan("")}};
  // Without the check the library would print "press": null and nothing would tell.
  CHECK(doc.dump(1).find("\"press\": null") != std::string::npos);
  CHECK_THROWS_WITH(ricecal::finite_json_text(doc, 1, "study-result.json", "t.output.300"),
                    Catch::StartsWith("[t.output.300] /fit/press: study-result.json would hold NaN here"));
  CHECK_THROWS_WITH(
      ricecal::finite_json_text(json{{"x", -std::numeric_limits<double>::infinity()}}, 2, "the result", "t.output.300"),
      Catch::StartsWith("[t.output.300] /x: the result would hold -Infinity here"));
}
