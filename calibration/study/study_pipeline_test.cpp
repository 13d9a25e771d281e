// Studies on the analytic simulators, whose answers are known, through every stage.
#include <catch2/catch.hpp>

#include "tests/scratch_dir.hpp"

#include <unistd.h>
#include <Eigen/Dense>
#include <filesystem>
#include <fstream>

#include "base/json_text.hpp"
#include "calibration/error.hpp"
#include "calibration/regression/study_check.hpp"
#include "calibration/study/design_runs.hpp"
#include "calibration/study/study.hpp"
#include "calibration/study/study_report.hpp"
#include "calibration/study/study_run.hpp"

using namespace ricecal::calibration;
using Json = nlohmann::ordered_json;
using nlohmann::json;

namespace {

std::filesystem::path scratch(const std::string& name) {
  return ricecal::testing::scratch_dir("study-test", name);
}

Json run(const json& j, const std::string& name) {
  RunStudyOptions o;
  o.output = scratch(name);
  o.progress = false;
  o.plots = false;
  o.jobs = 2;
  const Study s = parse_study(j, name + ".json", ".");
  return run_study(s, o);
}

const Json& stage(const Json& r, const std::string& kind) {
  for (const auto& s : r["stages"])
    if (s["kind"] == kind) return s;
  FAIL("no stage " << kind);
  throw;
}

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

// y = a · b² (c has no effect), target 100 from a screening region where y is 1..8.
json power_law() {
  return json::parse(R"({
    "format": "ricecal-study/1",
    "simulator": {"analytic": "power_law"},
    "factors": [
      {"name": "a", "low": 1, "high": 2, "setting": "/x/a", "scale": "log"},
      {"name": "b", "low": 1, "high": 2, "setting": "/x/b", "scale": "log"},
      {"name": "c", "low": 1, "high": 2, "setting": "/x/c", "scale": "log", "article": 1.5}
    ],
    "responses": [{"name": "y", "measured": {"mean": 100, "sd": 5, "n": 5}, "goal": "target"}],
    "stages": [{"kind": "screening"}, {"kind": "path"}, {"kind": "surface"}, {"kind": "optimum"},
               {"kind": "verification"}]
  })");
}

}  // namespace

TEST_CASE("A study on the analytic bowl recovers its minimum through screening, path, surface and optimum",
          "[calibration][study]") {
  const Json r = run(bowl(), "bowl");
  CHECK(r["status"] == "complete");
  const Json& scr = stage(r, "screening");
  CHECK(scr["significant"] == Json::array({"b", "a"}));  // c's effect is pure curvature, d and e have none
  CHECK(scr["no_effect"] == Json::array({"d", "e"}));
  CHECK(stage(r, "path")["reached"] == true);
  const Json& p = stage(r, "optimum")["point"];
  CHECK(p["a"].get<double>() == Approx(1.0).margin(1e-4));
  CHECK(p["b"].get<double>() == Approx(2.0).margin(1e-4));
  CHECK(stage(r, "verification")["responses"][0]["mean"].get<double>() == Approx(0.5).margin(1e-6));
  // The surface's quadratic is the bowl itself: the actual-unit equation has its coefficients.
  const Json& eq = stage(r, "surface")["attempts"].back()["analysis"]["responses"][0]["coefficients"]["actual"];
  CHECK(eq["a^2"].get<double>() == Approx(1.0).epsilon(1e-9));
  CHECK(eq["b^2"].get<double>() == Approx(0.5).epsilon(1e-9));
}

TEST_CASE("A target far outside the screening ranges is found along the path on log-scaled factors",
          "[calibration][study]") {
  const Json r = run(power_law(), "power");
  CHECK(r["status"] == "complete");
  const Json& path = stage(r, "path");
  CHECK(path["reached"] == true);
  CHECK(path["steps"].size() > 3);
  const Json& v = stage(r, "verification")["responses"][0];
  CHECK(v["rel_error_pct"].get<double>() < 1.0);
  const Json& p = stage(r, "optimum")["point"];
  CHECK(p["a"].get<double>() * std::pow(p["b"].get<double>(), 2) == Approx(100).epsilon(0.01));
  // c has no effect; the summary says so and compares it with its published value.
  const Json& c = r["calibration"]["factors"][2];
  CHECK(c["no_effect"] == true);
  CHECK(c["ratio_to_article"].get<double>() == Approx(std::sqrt(2.0) / 1.5));
}

TEST_CASE("A surface that cannot reach the target moves its region along the path and says so",
          "[calibration][study]") {
  json j = power_law();
  j["stages"][1]["max_steps"] = 2;  // the path stops short of the target
  const Json r = run(j, "extend");
  CHECK(r["status"] == "complete");
  CHECK(stage(r, "path")["reached"] == false);
  const Json& attempts = stage(r, "surface")["attempts"];
  REQUIRE(attempts.size() > 1);
  CHECK(attempts[0]["reachable"]["reached"] == false);
  CHECK(attempts.back()["reachable"]["reached"] == true);
  bool said = false;
  for (const auto& f : r["reachability"])
    if (f["stage"] == "surface" && f["reached"] == false)
      said = f["why"].get<std::string>().find("the region moves") != std::string::npos;
  CHECK(said);
  CHECK(stage(r, "verification")["responses"][0]["rel_error_pct"].get<double>() < 1.0);
}

TEST_CASE("An unreachable target stops the study with an error naming the target, after saving what finished",
          "[calibration][study]") {
  json j = power_law();
  for (auto& f : j["factors"]) f["limits"] = {0.5, 3};  // a·b² <= 27 inside the limits
  std::string where;
  try {
    run(j, "unreachable");
  } catch (const Error& e) {
    where = "[" + e.id() + "] " + e.location();
  }
  CHECK(where == "[study.stage.301] /responses/0/measured/mean");  // where the target comes from
  const auto saved =
      ricecal::read_json_file((scratch("unreachable-probe").parent_path() /
                               ("ricecal-study-test-" + std::to_string(::getpid()) + "-unreachable") / kStudyResultFile)
                                  .string(),
                              "test");
  CHECK(saved["status"] == "failed");
  CHECK(saved["stages"][0]["kind"] == "screening");
  CHECK(saved["reachability"][0]["reached"] == false);
}

TEST_CASE("A response that no factor changes stops the screening with a clear message", "[calibration][study]") {
  json j = power_law();
  j["fixed"] = {{"/power/a", 0}, {"/power/b", 0}};
  std::string msg;
  try {
    run(j, "flat");
  } catch (const Error& e) {
    msg = e.what();
  }
  CHECK_THAT(msg, Catch::StartsWith("[study.stage.302] /stages/0: the response y is 1 at every screening run") &&
                      Catch::Contains("\"scale\": \"log\""));
}

TEST_CASE("The corner path of equal coded steps is continued past its far corner when it misses the target",
          "[calibration][study]") {
  json j = power_law();
  j["stages"][1] = {{"kind", "path"}, {"method", "corner"}, {"max_steps", 30}};
  const Json r = run(j, "corner");
  const Json& path = stage(r, "path");
  CHECK(path["method"] == "corner");
  CHECK(path["reached"] == true);
  CHECK(path["steps"].size() > 5);
  CHECK(stage(r, "verification")["responses"][0]["rel_error_pct"].get<double>() < 1.0);
}

TEST_CASE("The seed scatter sits beside the effects, and replicated centre points measure pure error",
          "[calibration][study]") {
  json j = bowl();
  j["fixed"] = {{"/noise_sd", 0.05}};
  const Json r = run(j, "noisy");
  const Json& sc = stage(r, "screening")["seed_scatter"]["y"];
  CHECK(sc["sd"].get<double>() > 0.01);
  CHECK(sc["sd"].get<double>() < 0.15);
  bool pure_error = false;
  for (const auto& row : stage(r, "surface")["attempts"].back()["analysis"]["responses"][0]["anova"])
    if (row["source"] == "Pure Error") pure_error = row["ss"].get<double>() > 0;
  CHECK(pure_error);
}

TEST_CASE("A study rerun gives the same result, and check finds no moved value, a perturbed one moves",
          "[calibration][study]") {
  const Json a = run(power_law(), "again-1");
  const Json b = run(power_law(), "again-2");
  CHECK(check_study_result(b, a).empty());
  Json c = b;
  auto& coef = c["stages"][2]["attempts"].back()["analysis"]["responses"][0]["coefficients"]["coded"];
  coef.begin().value() = coef.begin().value().get<double>() * 1.001;
  const auto moved = check_study_result(c, a);
  REQUIRE(moved.size() == 1);
  CHECK_THAT(moved[0].path, Catch::StartsWith("surface[0]/y/coefficients/coded/"));
}

TEST_CASE("The report renders from the stored result alone", "[calibration][study]") {
  const Json r = run(bowl(), "render");
  const std::string md = render_report(r, {});
  CHECK_THAT(md, Catch::Contains("## Screening") && Catch::Contains("## Path") &&
                     Catch::Contains("## Response surface") && Catch::Contains("## Optimum") &&
                     Catch::Contains("## Verification") && Catch::Contains("## Time and runs") &&
                     Catch::Contains("Equation in actual factors"));
  const auto tables = study_tables(r);
  CHECK(tables.size() >= 5);
}

TEST_CASE("Least squares on two tests sharing the factors recovers them with the delta-method standard errors",
          "[calibration][study]") {
  // y1 = a·b² and y2 = a/b measured at a = 3, b = 2 (12 and 1.5, se 0.1 each): two equations, two unknowns.
  const json j = json::parse(R"({
    "format": "ricecal-study/1",
    "simulator": [{"name": "squared", "analytic": "power_law"},
                  {"name": "ratio", "analytic": "power_law"}],
    "factors": [
      {"name": "a", "low": 1, "high": 4, "setting": "/x/a", "scale": "log"},
      {"name": "b", "low": 1, "high": 4, "setting": "/x/b", "scale": "log"}
    ],
    "responses": [
      {"name": "y1", "key": "y", "test": "squared", "measured": {"mean": 12, "sd": 0.1}},
      {"name": "y2", "key": "y", "test": "ratio", "measured": {"mean": 1.5, "sd": 0.1}}
    ],
    "stages": [{"kind": "least_squares", "factors": ["a", "b"], "central_differences": true},
               {"kind": "verification", "runs": 1}]
  })");
  json k = j;  // the second test's own powers: a/b
  k["simulator"][1]["settings"] = {{"power", {{"a", 1}, {"b", -1}, {"c", 0}}}};
  const Json r = run(k, "lsq");
  REQUIRE(r["status"] == "complete");
  const Json& ls = stage(r, "least_squares");
  CHECK(ls["converged"] == true);
  const Json& pa = ls["parameters"][0];
  const Json& pb = ls["parameters"][1];
  CHECK(pa["value"].get<double>() == Approx(3.0).epsilon(1e-6));
  CHECK(pb["value"].get<double>() == Approx(2.0).epsilon(1e-6));
  CHECK(ls["chi2"].get<double>() < 1e-10);
  // Independent reference: J = ∂(f/σ)/∂(ln a, ln b) = [[12·1, 12·2], [1.5·1, 1.5·(−1)]]/0.1;
  // Cov(ln a, ln b) = (JᵀJ)⁻¹; se(a) = a·√Cov₁₁, se(b) = b·√Cov₂₂ (delta method).
  Eigen::Matrix2d J;
  J << 120, 240, 15, -15;
  const Eigen::Matrix2d cov = (J.transpose() * J).inverse();
  CHECK(pa["std_error"].get<double>() == Approx(3.0 * std::sqrt(cov(0, 0))).epsilon(1e-3));
  CHECK(pb["std_error"].get<double>() == Approx(2.0 * std::sqrt(cov(1, 1))).epsilon(1e-3));
  CHECK(ls["correlation"][0][1].get<double>() == Approx(cov(0, 1) / std::sqrt(cov(0, 0) * cov(1, 1))).epsilon(1e-3));
  const Json& v = stage(r, "verification");
  CHECK(v["at"] == "least_squares");
  CHECK(v["responses"][0]["mean"].get<double>() == Approx(12).epsilon(1e-6));
  CHECK(v["responses"][1]["mean"].get<double>() == Approx(1.5).epsilon(1e-6));
}

TEST_CASE("A coded point on a factor's physical limit decodes inside the limit despite round-off",
          "[calibration][study]") {
  // low 0.01, high 0.7 (linear): centre 0.355, half range 0.345. The lower limit 0 codes to
  // -0.355/0.345 and back to -5.55e-17 in IEEE doubles (checked by hand in Python: 0.355 +
  // 0.345 * (-0.355 / 0.345)), an ulp below the limit the run check enforces.
  Study s;
  StudyFactor f;
  f.name = "sigma_c";
  f.unit = "MPa";
  f.low = 0.01;
  f.high = 0.7;
  f.limit_low = 0;
  f.limit_high = 10;
  s.factors.push_back(f);
  const auto coding = factor_coding(f, f.low, f.high);
  const double lower = coding.to_coded(0.0);
  REQUIRE(coding.to_actual(lower) < 0);  // the round-off this guards against happens
  const auto p = point_from_coded(s, {0.3}, {0}, {coding}, Eigen::VectorXd::Constant(1, lower));
  CHECK(p[0] == 0.0);
  const auto q = point_from_coded(s, {0.3}, {0}, {coding}, Eigen::VectorXd::Constant(1, 0.5));
  CHECK(q[0] == Approx(0.5275).epsilon(1e-12));
}

TEST_CASE("A run's own warning reaches the study result and its notes, once per wording, with the runs that gave it",
          "[calibration][study]") {
  // An external beam whose runs above x = 0.5 say their number is not measurable (as a bending
  // run does when its loading curve is not quasi-static), with the seed in the words.
  const auto dir = scratch("warning-script");
  std::filesystem::create_directories(dir);
  const std::string script = (dir / "beam.py").string();
  std::ofstream(script) << R"py(import json, sys
run = json.load(open(sys.argv[1]))
x = run["settings"]["x"]
w = ["not quasi-static at its peak (seed %d, ratio %g)" % (run["seed"], x)] if x > 0.5 else []
json.dump({"responses": {"y": x * x}, "warnings": w}, open(sys.argv[2], "w"))
)py";
  auto study = [&](double x) {
    json j = json::parse(R"({
      "format": "ricecal-study/1",
      "factors": [{"name": "x", "low": 0, "high": 1, "setting": "/x"}],
      "responses": [{"name": "y", "goal": "minimize"}],
      "stages": [{"kind": "verification", "runs": 3}]
    })");
    j["simulator"] = {{"name", "beam"},
                      {"command", {"python3", script, "{input}", "{output}"}},
                      {"settings", {{"x", 0.5}}},
                      {"work_dir", (dir / "work").string()}};
    j["stages"][0]["point"] = {{"x", x}};
    return j;
  };
  const Json warned = run(study(0.8), "warned");
  REQUIRE(warned["status"] == "complete");
  // Three runs (three seeds), one wording: one entry counting three runs.
  REQUIRE(warned["run_warnings"].size() == 1);
  const Json& w = warned["run_warnings"][0];
  CHECK(w["test"] == "beam");
  CHECK(w["runs"] == 3);
  CHECK_THAT(w["warning"].get<std::string>(), Catch::Contains("not quasi-static at its peak (seed "));
  bool noted = false;
  for (const auto& n : warned["notes"])
    noted = noted || n.get<std::string>().find("3 runs of test beam warned") != std::string::npos;
  CHECK(noted);
  const Json quiet = run(study(0.2), "quiet");
  REQUIRE(quiet["status"] == "complete");
  CHECK(quiet["run_warnings"].empty());
  std::filesystem::remove_all(dir);
}
