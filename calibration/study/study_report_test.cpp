// The study report's tables and timing, and every measured response at the calibrated point,
// on the analytic simulators (answers known in closed form).
#include <catch2/catch.hpp>

#include "tests/scratch_dir.hpp"

#include <unistd.h>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>

#include "calibration/study/responses_at_calibration.hpp"
#include "calibration/study/study.hpp"
#include "calibration/study/study_report.hpp"
#include "calibration/study/study_run.hpp"

using namespace ricecal::calibration;
using Json = nlohmann::ordered_json;
using nlohmann::json;

namespace {

std::filesystem::path scratch(const std::string& name) {
  return ricecal::testing::scratch_dir("report-test", name);
}

Json run(const json& j, const std::string& name, int jobs = 2) {
  RunStudyOptions o;
  o.output = scratch(name);
  o.progress = false;
  o.plots = false;
  o.jobs = jobs;
  return run_study(parse_study(j, name + ".json", "."), o);
}

const Json& stage(const Json& r, const std::string& kind) {
  for (const auto& s : r["stages"])
    if (s["kind"] == kind) return s;
  FAIL("no stage " << kind);
  throw;
}

std::string read(const std::filesystem::path& p) {
  std::ifstream in(p);
  std::stringstream s;
  s << in.rdbuf();
  return s.str();
}

// y = 0.5 + (a − 1)² + 0.5 (b − 2)² + 0.2 c² with a target; two verification runs.
json bowl() {
  return json::parse(R"({
    "format": "ricecal-study/1",
    "simulator": {"analytic": "bowl"},
    "factors": [
      {"name": "a", "low": -1, "high": 0, "setting": "/x/a"},
      {"name": "b", "low": -1, "high": 0.5, "setting": "/x/b"},
      {"name": "c", "low": -0.5, "high": 0.5, "setting": "/x/c"},
      {"name": "d", "low": 0, "high": 1, "setting": "/x/d"},
      {"name": "e", "low": 0, "high": 1, "setting": "/x/e"}
    ],
    "responses": [{"name": "y", "goal": "minimize"}],
    "stages": [{"kind": "screening"}, {"kind": "path"}, {"kind": "surface"}, {"kind": "optimum"},
               {"kind": "verification", "runs": 2}]
  })");
}

// Three tests of one structure sharing a and b: y1 = a·b², y2 = a/b, y3 = a, measured so that
// no point meets all three (a = 3, b = 2 gives y1, y2 exactly; y3 wants a = 3.3).
json three_tests() {
  json j = json::parse(R"({
    "format": "ricecal-study/1",
    "simulator": [{"name": "squared", "analytic": "power_law"},
                  {"name": "ratio", "analytic": "power_law"},
                  {"name": "linear", "analytic": "power_law"}],
    "factors": [
      {"name": "a", "low": 1, "high": 4, "setting": "/x/a", "scale": "log"},
      {"name": "b", "low": 1, "high": 4, "setting": "/x/b", "scale": "log"}
    ],
    "responses": [
      {"name": "y1", "key": "y", "test": "squared", "unit": "N", "measured": {"mean": 12, "sd": 0.2, "n": 4}},
      {"name": "y2", "key": "y", "test": "ratio", "unit": "N/m", "measured": {"mean": 1.5, "sd": 0.1}},
      {"name": "y3", "key": "y", "test": "linear", "unit": "mm", "measured": {"mean": 3.3, "sd": 0.1}}
    ],
    "stages": [{"kind": "least_squares", "factors": ["a", "b"], "central_differences": true},
               {"kind": "verification", "runs": 1}]
  })");
  j["simulator"][1]["settings"] = {{"power", {{"a", 1}, {"b", -1}, {"c", 0}}}};
  j["simulator"][2]["settings"] = {{"power", {{"a", 1}, {"b", 0}, {"c", 0}}}};
  return j;
}

}  // namespace

TEST_CASE("The verification table gives the number of runs beside their mean", "[calibration][study]") {
  const Json r = run(bowl(), "verification-runs");
  const Json& v = stage(r, "verification")["responses"][0];
  REQUIRE(v["values"].size() == 2);
  const std::string md = render_report(r, {});
  CHECK_THAT(md, Catch::Contains("| y | 2 | " + readable(v["mean"].get<double>()) + " |"));
  // Not the runs' values in the runs column.
  CHECK_THAT(md, !Catch::Contains("| y | " + readable(v["values"][0].get<double>()) + ", "));
}

TEST_CASE("Runner overhead leaves out the cores that batches smaller than the jobs left idle", "[calibration][study]") {
  Json r = run(bowl(), "overhead");
  // By hand: 2 jobs for 8 s of runner wall time are 16 core-seconds; 10 of them ran the 10
  // runs, 4 were idle in one-run batches, so the overhead is (16 − 10 − 4)/10 = 0.2 per run.
  // (Counting the idle cores as overhead would say (8 − 10/2)/10 = 0.3 s.)
  r["timing"] = {{"wall_s", 10.0},     {"runner_s", 8.0}, {"simulation_s", 10.0}, {"statistics_s", 1.0},
                 {"idle_core_s", 4.0}, {"other_s", 1.0},  {"cpu_s", 12.0},        {"jobs", 2}};
  r["runs"] = {{"executed", 10}, {"from_store", 0}, {"retried", 0}};
  const std::string md = render_report(r, {});
  CHECK_THAT(md, Catch::Contains("Runner overhead per executed run: 0.2 core-seconds"));
  CHECK_THAT(md, Catch::Contains("| idle core time: jobs left without a run by batches of fewer runs than jobs "
                                 "(core-seconds) | 4 |"));
}

TEST_CASE("A study counts the idle core time of its one-run batches, and none with one job", "[calibration][study]") {
  // One verification run: with 2 jobs one job waits for it.
  json one_run = bowl();
  one_run["stages"][4]["runs"] = 1;
  const Json two = run(one_run, "idle-2", 2);
  const Json one = run(one_run, "idle-1", 1);
  CHECK(two["timing"]["idle_core_s"].get<double>() > 0);
  CHECK(two["timing"]["idle_core_s"].get<double>() <= two["timing"]["runner_s"].get<double>());
  CHECK(one["timing"]["idle_core_s"].get<double>() == 0);
}

TEST_CASE("Every measured response of a multi-test study is given at the calibration in standard errors",
          "[calibration][study]") {
  const Json r = run(three_tests(), "responses-at-calibration");
  REQUIRE(r["status"] == "complete");
  const Json& a = r["responses_at_calibration"];
  REQUIRE(a.size() == 3);
  // The model at the calibrated point by the formulas, apart from the simulators.
  const double pa = r["calibration"]["factors"][0]["value"].get<double>();
  const double pb = r["calibration"]["factors"][1]["value"].get<double>();
  const double model[] = {pa * pb * pb, pa / pb, pa};
  const double measured[] = {12, 1.5, 3.3}, se[] = {0.2 / 2, 0.1, 0.1};
  double chi2 = 0;
  for (int i = 0; i < 3; ++i) {
    INFO(a[i].dump());
    CHECK(a[i]["response"] == "y" + std::to_string(i + 1));
    CHECK(a[i]["measured"].get<double>() == measured[i]);
    CHECK(a[i]["se"].get<double>() == Approx(se[i]).epsilon(1e-12));
    CHECK(a[i]["model"].get<double>() == Approx(model[i]).epsilon(1e-9));
    CHECK_THAT(a[i]["model_from"].get<std::string>(), Catch::StartsWith("verification"));
    CHECK(a[i]["residual"].get<double>() == Approx(model[i] - measured[i]).margin(1e-9));
    CHECK(a[i]["z"].get<double>() == Approx((model[i] - measured[i]) / se[i]).margin(1e-7));
    CHECK(a[i]["ratio"].get<double>() == Approx(model[i] / measured[i]).epsilon(1e-9));
    CHECK(a[i]["ratio_se"].get<double>() == Approx(se[i] / measured[i]).epsilon(1e-12));
    chi2 += std::pow(a[i]["z"].get<double>(), 2);
  }
  // No point meets all three, and the z's are the least-squares fit's own: Σ z² is its chi2.
  CHECK(std::abs(a[2]["z"].get<double>()) > 0.5);
  CHECK(chi2 == Approx(stage(r, "least_squares")["chi2"].get<double>()).epsilon(1e-6));

  const auto folder = scratch("responses-at-calibration-plots");
  const PlotSet plots = write_plots(r, folder, false);
  const std::string data = read(folder / (std::string(kResponsesPlot) + ".dat"));
  for (int i = 0; i < 3; ++i) CHECK_THAT(data, Catch::Contains("\"y" + std::to_string(i + 1) + "\""));
  CHECK_THAT(read(folder / (std::string(kResponsesPlot) + ".gp")), Catch::Contains("1 with lines"));
  const std::string md = render_report(r, plots);
  CHECK_THAT(md, Catch::Contains("## Every measured response at the calibrated point"));
  CHECK_THAT(md, Catch::Contains("| y3 | linear | 3.3 mm | 0.1 | " + readable(model[2]) + " mm |"));
  CHECK_THAT(md, Catch::Contains("plots/responses_at_calibration.gp"));
}

TEST_CASE("A measured response without an sd has no z, and says why", "[calibration][study]") {
  Json r = Json::parse(R"({"responses": [{"name": "y", "unit": "N", "test": "t", "measured": {"mean": 2.0}}],
    "stages": [{"kind": "verification", "responses": [{"name": "y", "values": [2.5], "mean": 2.5}]}]})");
  const Json a = responses_at_calibration(r);
  REQUIRE(a.size() == 1);
  CHECK(a[0]["residual"].get<double>() == 0.5);
  CHECK(a[0]["ratio"].get<double>() == 1.25);
  CHECK(a[0]["z"].is_null());
  CHECK(a[0]["se"].is_null());
  CHECK_THAT(a[0]["undefined"]["z"].get<std::string>(), Catch::Contains("no sd"));
  r["responses_at_calibration"] = a;
  CHECK_THAT(responses_at_calibration_section(r, {}), Catch::Contains("n/a (the measurement gives no sd"));
}
