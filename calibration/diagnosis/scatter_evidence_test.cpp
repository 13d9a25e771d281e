// The model's own scatter in compare, the least_squares stage and diagnose: the seeds a
// condition runs by default, the Welch–Satterthwaite degrees of freedom of the specimen
// adjustment, the F test of the specimens' scatter against the model's seeds, and the scatter
// as evidence between two effects that fit the means alike. The in-process simulator below
// writes its seed dependence out: seeds 1, 2, 3 add −sd, 0, +sd to the mean, so the mean
// over them is the mean and their sd is sd, exactly.
#include <gsl/gsl_cdf.h>
#include <unistd.h>

#include <catch2/catch.hpp>

#include "tests/scratch_dir.hpp"
#include <cmath>
#include <filesystem>
#include <fstream>

#include "calibration/diagnosis/diagnosis.hpp"
#include "calibration/diagnosis/model_comparison.hpp"
#include "calibration/runner/runner.hpp"
#include "calibration/study/study.hpp"
#include "calibration/study/study_context.hpp"
#include "calibration/study/study_run.hpp"

using namespace ricecal::calibration;
using Json = nlohmann::ordered_json;
using nlohmann::json;

namespace {

std::filesystem::path scratch(const std::string& name) {
  return ricecal::testing::scratch_dir("scatter-test", name, ricecal::testing::Scratch::created);
}

void write(const std::filesystem::path& p, const json& j) { std::ofstream(p) << j.dump(1); }

// A beam whose mean falls with the load through either of two effects alike, and whose
// scatter over the seeds grows with one of them only:
//   mean = strength·(1 − 0.1·(spread + slope)·load),  sd = base_sd + 0.2·spread,
//   response = mean + sd·g(seed), g = −1, 0, +1 for seeds 1, 2, 3 (and so on, cyclically).
class ScatterBeam final : public Simulator {
 public:
  std::string identity() const override { return "test/scatter_beam"; }
  json default_settings() const override {
    return {{"x", {{"strength", 1.0}}},
            {"cond", {{"load", 1.0}}},
            {"effects", {{"weakest_link", {{"spread", 0.0}}}, {"softening", {{"slope", 0.0}}}}},
            {"base_sd", 0.02}};
  }
  json effect_catalog() const override {
    auto effect = [](const char* name, const char* param) {
      return json{{"name", name},
                  {"description", "the strength falls with the load"},
                  {"kind", "parameter_transform"},
                  {"parameters",
                   {{{"name", param}, {"unit", "1"}, {"low", 0.0}, {"high", 1.0}, {"absent", 0.0}, {"help", ""}}}},
                  {"covariates", {"/cond/load"}},
                  {"tests", {"scatter_beam"}}};
    };
    return json::array({effect("weakest_link", "spread"), effect("softening", "slope")});
  }
  bool seed_dependent(const json& s) const override { return s.value("base_sd", 0.02) > 0; }
  RunOutput run(const json& s, std::uint64_t seed) const override {
    const double strength = s["x"]["strength"].get<double>(), load = s["cond"]["load"].get<double>();
    const double spread = s["effects"]["weakest_link"]["spread"].get<double>();
    const double slope = s["effects"]["softening"]["slope"].get<double>();
    const double mean = strength * (1 - 0.1 * (spread + slope) * load);
    const double sd = s["base_sd"].get<double>() + 0.2 * spread;
    const double g = static_cast<double>((seed + 2) % 3) - 1.0;  // seed 1: −1, 2: 0, 3: +1
    RunOutput out;
    out.ok = true;
    out.responses = {{"peak_force_N", mean + sd * g}};
    return out;
  }
};

SimulatorFactory scatter_factory() {
  return [](const json& spec, const std::string& path) -> std::unique_ptr<Simulator> {
    if (spec.contains("scatter_beam")) return std::make_unique<ScatterBeam>();
    return make_simulator(spec, path);
  };
}

// The study of measurements `conditions` (covariate "load"), read as a planted_beam study and
// then pointed at `spec`.
Study beam_study(const std::filesystem::path& dir, const json& conditions, const json& spec, const json& seeds) {
  write(dir / "m.json", {{"format", "ricecal-measurements/1"},
                         {"test", "planted_beam"},
                         {"response", "peak_force_N"},
                         {"unit", "N"},
                         {"covariates", {{{"name", "load"}, {"unit", "1"}, {"setting", "/cond/load"}}}},
                         {"conditions", conditions}});
  json st = {
      {"format", "ricecal-study/1"},
      {"title", "scatter beam"},
      {"simulator", {{"analytic", "planted_beam"}}},
      {"factors", {{{"name", "strength"}, {"unit", "1"}, {"low", 0.5}, {"high", 2}, {"setting", "/x/strength"}}}},
      {"responses", {{{"name", "peak_force_N"}, {"unit", "N"}}}},
      {"measurements", "m.json"},
      {"stages", {{{"kind", "least_squares"}, {"data", "measurements"}}}}};
  if (!seeds.is_null()) st["seeds"] = seeds;
  Study s = parse_study(st, (dir / "study.json").string(), dir);
  s.tests[0].spec = spec;
  return s;
}

// Loads 1..6, 10 specimens each, the means of strength 1 and spread 0.5 and their scatter 0.12.
json beam_conditions() {
  json c = json::array();
  for (int load = 1; load <= 6; ++load)
    c.push_back({{"covariates", {{"load", load}}}, {"mean", 1 - 0.1 * 0.5 * load}, {"sd", 0.12}, {"n", 10}});
  return c;
}

struct Session {
  Runner runner;
  StudyContext context;
  Session(const Study& s)
      : runner([] {
          RunnerOptions o;
          o.jobs = 1;
          o.progress = false;
          o.mpi = false;
          o.factory = scatter_factory();
          return o;
        }()),
        context(s, 1, scatter_factory()) {
    context.attach(runner);
  }
};

}  // namespace

TEST_CASE("A condition of a seed-dependent test runs 3 seeds by default and a deterministic one 1", "[calibration]") {
  const auto dir = scratch("seeds");
  const Study noisy = beam_study(dir, beam_conditions(), {{"scatter_beam", true}}, nullptr);
  Session a(noisy);
  std::vector<Observation> obs = study_observations(noisy);
  decide_condition_seeds(a.context, obs, {1.0});
  for (const auto& o : obs) CHECK(o.seeds == 3);
  CHECK(condition_seeds(noisy) == std::vector<std::uint64_t>{1, 2, 3});
  // The same test with base_sd = 0 is deterministic there: one seed.
  Study quiet = noisy;
  quiet.tests[0].settings = {{"base_sd", 0.0}};
  Session b(quiet);
  std::vector<Observation> q = study_observations(quiet);
  decide_condition_seeds(b.context, q, {1.0});
  for (const auto& o : q) CHECK(o.seeds == 1);
  // The study's explicit "seeds": {"replicates": 2} wins either way.
  const Study two = beam_study(dir, beam_conditions(), {{"scatter_beam", true}}, {{"replicates", 2}});
  Session c(two);
  std::vector<Observation> t = study_observations(two);
  decide_condition_seeds(c.context, t, {1.0});
  for (const auto& o : t) CHECK(o.seeds == 2);
  CHECK(condition_seeds(two).size() == 2);
  // The runs follow: 3 values per condition, their sd the simulator's 0.02 exactly.
  const auto v = model_at_conditions(a.context, obs, {{1.0}}, {}, condition_seeds(noisy), "test");
  CHECK(v[0].values[0].size() == 3);
  CHECK(v[0].seed_sd[0] == Approx(0.02));
}

TEST_CASE("The built-in tests declare their seed dependence as their code draws from the seed", "[calibration]") {
  auto dependent = [](const char* test, const json& patch) {
    const auto sim = make_simulator({{"test", test}});
    json s = sim->default_settings();
    s.merge_patch(patch);
    return sim->seed_dependent(s);
  };
  const json scatter = {{"effects", {{"bond_strength_scatter", {{"inverse_weibull_modulus", 0.2}}}}}};
  for (const char* t : {"tensile", "shear", "bending", "bending-analytic", "junction-tensile", "junction-shear"}) {
    INFO(t);
    CHECK_FALSE(dependent(t, json::object()));
    CHECK(dependent(t, scatter));
  }
  // A scale of every bond's strength alike draws nothing.
  CHECK_FALSE(dependent("tensile", {{"effects", {{"bond_strength_scatter", {{"scale_ratio", 1.2}}}}}}));
  CHECK(dependent("threshing", json::object()));  // the plants' placement jitter
  CHECK_FALSE(dependent("threshing", {{"threshing", {{"placement_jitter_m", 0.0}}}}));
  CHECK(dependent("threshing", json{{"threshing", {{"placement_jitter_m", 0.0}}}, {"effects", scatter["effects"]}}));
  CHECK(dependent("stack-grain-grain", json::object()));  // a seeded fill
  CHECK_FALSE(dependent("derive-bonds", json::object()));
  // An external program: deterministic unless its spec says "seed_dependent": true.
  CHECK_FALSE(make_simulator({{"command", json::array({"/bin/true"})}})->seed_dependent(json::object()));
  const json declared = {{"command", json::array({"/bin/true"})}, {"seed_dependent", true}};
  CHECK(make_simulator(declared)->seed_dependent(json::object()));
  CHECK_THROWS_WITH(make_simulator({{"command", json::array({"/bin/true"})}, {"seed_dependent", "yes"}}),
                    Catch::Contains("/simulator/seed_dependent"));
}

TEST_CASE("The specimen adjustment takes the Welch-Satterthwaite degrees of freedom of SE and seed scatter",
          "[calibration]") {
  // n = 5, SE = 0.2; 3 seeds with sd 0.3: SE² = 0.04 on 4 df, s²/m = 0.03 on 2 df, so
  // ν = 0.07²/(0.04²/4 + 0.03²/2) = 5.764706 (hand). z = 1.5 goes to Φ⁻¹(F_t(1.5; ν)).
  Observation o;
  o.n = 5;
  o.se = 0.2;
  o.seeds = 3;
  o.seed_sd = 0.3;
  CHECK(specimen_dof(o) == Approx(5.764706).epsilon(1e-6));
  Eigen::VectorXd z(1);
  z << 1.5;
  const double expected = -gsl_cdf_ugaussian_Pinv(gsl_cdf_tdist_Q(1.5, 5.764706));
  CHECK(specimen_adjusted_z(z, {o})(0) == Approx(expected).epsilon(1e-6));
  CHECK(specimen_unadjusted_z(specimen_adjusted_z(z, {o}), {o})(0) == Approx(1.5));
  // Without seed scatter the t keeps n − 1 = 4 df; n = 1 (an instrument sd) stays normal.
  Observation plain = o;
  plain.seed_sd = 0;
  CHECK(specimen_dof(plain) == 4.0);
  CHECK(specimen_adjusted_z(z, {plain})(0) == Approx(-gsl_cdf_ugaussian_Pinv(gsl_cdf_tdist_Q(1.5, 4))));
  Observation one = o;
  one.n = 1;
  CHECK(specimen_adjusted_z(z, {one})(0) == 1.5);
}

TEST_CASE("compare reports the F test of the specimens' scatter against the model's seeds", "[calibration]") {
  const auto dir = scratch("ftest");
  json conds = json::array();
  conds.push_back({{"covariates", {{"load", 1}}}, {"mean", 1.0}, {"sd", 0.12}, {"n", 10}});
  conds.push_back({{"covariates", {{"load", 2}}}, {"mean", 1.0}, {"sd", 0.02}, {"n", 10}});
  conds.push_back({{"covariates", {{"load", 3}}}, {"mean", 1.0}, {"sd", 0.05}, {"n", 10}});
  const Study s = beam_study(dir, conds, {{"scatter_beam", true}}, nullptr);
  const std::vector<Observation> obs = study_observations(s);
  // The model: sd 0.02 over 3 seeds at loads 1 and 2, one seed (deterministic) at load 3.
  ConditionValues v;
  v.values = {{0.98, 1.0, 1.02}, {0.98, 1.0, 1.02}, {1.0}};
  v.mean = {1.0, 1.0, 1.0};
  v.seed_sd = {0.02, 0.02, 0.0};
  v.warnings.resize(3);
  const Comparison c = compare_conditions(s, obs, v, 1);
  const auto& t0 = c.scatter.conditions[0];
  REQUIRE(t0.applies);
  // Hand: F = 0.12²/0.02² = 36 on 9 and 2 df; the sd ratio 6.
  CHECK(t0.f.f == Approx(36.0));
  CHECK(t0.f.df1 == 9);
  CHECK(t0.f.df2 == 2);
  const double p0 = 2 * gsl_cdf_fdist_Q(36.0, 9, 2), p1 = std::min(1.0, 2 * gsl_cdf_fdist_Q(1.0, 9, 2));
  CHECK(t0.f.p_two_sided == Approx(p0));
  // Holm over the two conditions tested: the smaller p times 2, then monotone.
  CHECK(t0.p_holm == Approx(std::min(1.0, 2 * std::min(p0, p1))));
  CHECK(t0.words.find("scatters 6× less than the specimens") != std::string::npos);
  CHECK(c.scatter.conditions[1].f.f == Approx(1.0));
  CHECK_FALSE(c.scatter.conditions[2].applies);
  CHECK(c.scatter.conditions[2].reason.find("one seed per condition") != std::string::npos);
  CHECK(c.scatter.tested == 2);
  const Json j = comparison_json(c);
  CHECK(j["scatter"]["conditions"][0]["f"].get<double>() == Approx(36.0));
  CHECK(j["scatter"]["conditions"][2]["applies"] == false);
  CHECK(j["conditions"][0]["model_seeds"] == 3);
  CHECK(j["seeds"]["per_condition"].is_null());  // 3, 3 and 1
  // σ and the t's df: SE² + 0.02²/3 and the Welch–Satterthwaite df at load 1 (hand:
  // SE² = 0.00144 on 9 df, s²/m = 0.000133 on 2 df: ν = 10.34), n − 1 = 9 at load 3.
  const double se2 = 0.12 * 0.12 / 10, s2m = 0.02 * 0.02 / 3;
  CHECK(c.conditions[0].sigma == Approx(std::sqrt(se2 + s2m)));
  CHECK(c.conditions[0].dof == Approx((se2 + s2m) * (se2 + s2m) / (se2 * se2 / 9 + s2m * s2m / 2)));
  CHECK(c.conditions[0].dof == Approx(10.34).epsilon(1e-3));
  CHECK(c.conditions[2].dof == 9.0);
  const std::string text = comparison_text(c);
  CHECK(text.find("The model ran 3 seeds per condition") == std::string::npos);  // not all alike here
  CHECK(text.find("peak_force_N: 1 to 3 seeds per condition") != std::string::npos);
  CHECK(text.find("F = 36 on 9 and 2 df") != std::string::npos);
}

TEST_CASE("The least_squares stage on measurements divides by the sigma compare takes", "[calibration]") {
  // planted_beam with 5 % noise follows its seed: 3 seeds per condition, σ² = SE² + s²/3.
  const auto dir = scratch("lsq");
  json conds = json::array();
  for (double v : {1e-5, 1e-4, 1e-3, 1e-2})
    conds.push_back({{"covariates", {{"speed", v}}}, {"mean", 1.2}, {"sd", 0.05}, {"n", 5}});
  write(dir / "m.json",
        {{"format", "ricecal-measurements/1"},
         {"test", "planted_beam"},
         {"response", "peak_force_N"},
         {"unit", "N"},
         {"covariates", {{{"name", "speed"}, {"unit", "m/s"}, {"setting", "/bending/loading_speed_m_s"}}}},
         {"conditions", conds}});
  write(dir / "study.json",
        {{"format", "ricecal-study/1"},
         {"title", "noisy planted beam"},
         {"simulator", {{"analytic", "planted_beam"}, {"settings", {{"noise_rel", 0.05}}}}},
         {"factors", {{{"name", "strength"}, {"unit", "1"}, {"low", 0.5}, {"high", 2}, {"setting", "/x/strength"}}}},
         {"responses", {{{"name", "peak_force_N"}, {"unit", "N"}}}},
         {"measurements", "m.json"},
         {"stages", {{{"kind", "least_squares"}, {"data", "measurements"}}}}});
  const Study s = read_study(dir / "study.json");
  RunStudyOptions ro;
  ro.jobs = 1;
  ro.progress = false;
  ro.plots = false;
  ro.output = dir / "out";
  const Json r = run_study(s, ro);
  const Json& st = r["stages"][0];
  CHECK(st["seeds_per_condition"]["per_condition"] == 3);
  // The start point's scatter, from the simulator itself: the sample sd of 3 seeds at the
  // held strength (every condition alike: planted_beam's noise does not see the speed).
  const auto sim = make_simulator({{"analytic", "planted_beam"}});
  json settings = {{"noise_rel", 0.05}, {"x", {{"strength", 1.25}}}};
  double m = 0, ss = 0;
  std::vector<double> y;
  for (std::uint64_t seed = 1; seed <= 3; ++seed) y.push_back(sim->run(settings, seed).responses["peak_force_N"].get<double>());
  for (double x : y) m += x / 3;
  for (double x : y) ss += (x - m) * (x - m);
  const double sd_start = std::sqrt(ss / 2);
  REQUIRE(sd_start > 0);
  double chi2 = 0;
  for (const auto& row : st["residuals"]) {
    const double se = row["se"].get<double>(), sd = row["seed_sd"].get<double>();
    CHECK(row["seeds"] == 3);
    CHECK(sd == Approx(sd_start));
    CHECK(row["sigma"].get<double>() == Approx(std::sqrt(se * se + sd * sd / 3)));
    const double z = (row["measured"].get<double>() - row["simulated"].get<double>()) / row["sigma"].get<double>();
    CHECK(z == Approx(row["standardized"].get<double>()));
    chi2 += z * z;
  }
  CHECK(st["chi2"].get<double>() == Approx(chi2));
}

TEST_CASE("The scatter decides between two effects that fit the means alike", "[calibration]") {
  // Both effects lower the mean by 0.1·p·load; only weakest_link widens the seeds' scatter
  // (sd 0.02 + 0.2·spread), as the specimens' 0.12 asks. On the means alone the refits are
  // identical (same χ², same ΔBIC, Vuong cannot tell them apart: ambiguous); the scatter χ²
  // falls for weakest_link from 6·2.268369² = 30.873 (hand: doe/variance_ratio_test.cpp's r of
  // a 6 to 1 sd on 9 and 2 df) to that of equal variances, 6·(0.115206 − 0.577216)²/1.893659
  // = 0.6764 (the log-χ² biases of 9 and 2 df do not cancel), and stays for softening, so
  // weakest_link is named.
  const auto dir = scratch("decide");
  const Study s = beam_study(dir, beam_conditions(), {{"scatter_beam", true}}, nullptr);
  Session a(s);
  DiagnoseOptions o;
  o.cross_validation = false;
  const Json d = diagnose_conditions(a.context, study_observations(s), {0}, {1.0}, o);
  CHECK(d["seeds"]["per_condition"] == 3);
  const Json* wl = nullptr;
  const Json* so = nullptr;
  for (const auto& c : d["candidates"]) (c["effect"] == "weakest_link" ? wl : so) = &c;
  REQUIRE(wl);
  REQUIRE(so);
  REQUIRE((*wl)["scatter_applies"] == true);
  REQUIRE((*so)["scatter_applies"] == true);
  const double hand = 6 * 2.268369 * 2.268369, equal = 6 * std::pow(0.115206 - 0.577216, 2) / 1.893659;
  CHECK((*wl)["scatter_chi2_before"].get<double>() == Approx(hand).epsilon(1e-5));
  CHECK((*so)["scatter_chi2_before"].get<double>() == Approx(hand).epsilon(1e-5));
  CHECK((*wl)["scatter_chi2_after"].get<double>() == Approx(equal).epsilon(1e-3));
  CHECK((*so)["scatter_chi2_after"].get<double>() == Approx(hand).epsilon(1e-6));
  CHECK((*wl)["scatter_dof"] == 6);
  // The means alone: a tie.
  CHECK((*wl)["chi2_after"].get<double>() == Approx((*so)["chi2_after"].get<double>()).margin(1e-6));
  CHECK((*wl)["delta_bic"].get<double>() == Approx((*so)["delta_bic"].get<double>()).margin(1e-6));
  CHECK((*wl)["joint_delta_bic"].get<double>() < (*so)["joint_delta_bic"].get<double>() - 2);
  CHECK(d["verdict"]["missing_effect"] == "weakest_link");
  CHECK(d["verdict"]["ambiguous_with"].is_null());
  // The comparison at the base fit: the model scatters 6× less than the specimens, but one F
  // test on 2 seed df cannot say so (two-sided p = 2·P(F(9, 2) > 36) > 0.05 before Holm; the
  // upper 2.5 % point is 39.39) — the pooled log-variance χ² above can.
  CHECK(d["comparison"]["scatter"]["tested"] == 6);
  CHECK(d["comparison"]["scatter"]["differ"] == 0);
  CHECK(d["comparison"]["scatter"]["words"].get<std::string>().find("scatters 6× less than the specimens") !=
        std::string::npos);
  CHECK(diagnosis_text(d).find("3 seeds per condition") != std::string::npos);
}

TEST_CASE("A refit that fits the means but makes the scatter worse is not kept", "[calibration]") {
  // The specimens scatter as the base model does (0.02); weakest_link fits the means but would
  // widen the seeds' scatter to 0.12, softening fits them as well and leaves it: softening is
  // named and weakest_link is reported as vetoed on its scatter.
  const auto dir = scratch("veto");
  json conds = json::array();
  for (int load = 1; load <= 6; ++load)
    conds.push_back({{"covariates", {{"load", load}}}, {"mean", 1 - 0.1 * 0.5 * load}, {"sd", 0.02}, {"n", 10}});
  const Study s = beam_study(dir, conds, {{"scatter_beam", true}}, nullptr);
  Session a(s);
  DiagnoseOptions o;
  o.cross_validation = false;
  const Json d = diagnose_conditions(a.context, study_observations(s), {0}, {1.0}, o);
  CHECK(d["verdict"]["missing_effect"] == "softening");
  REQUIRE(d["verdict"]["scatter_vetoed"].size() == 1);
  CHECK(d["verdict"]["scatter_vetoed"][0] == "weakest_link");
  CHECK(d["verdict"]["words"].get<std::string>().find("makes the model's scatter agree worse") != std::string::npos);
  for (const auto& c : d["candidates"])
    if (c["effect"] == "weakest_link") {
      CHECK(c["scatter_worse"] == true);
      CHECK(c["significant"] == false);
    }
}
