#include "sims/lab/bending_analytic.hpp"
#include "sims/lab/virtual_test.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

using namespace ricecal::sims;
using nlohmann::json;

namespace {
json run(const json& s) { return run_virtual_test("bending-analytic", s)["responses"]; }
// The article's primary stalk with a weak bond, so that the first bond failure ends the peak.
json weak() { return {{"bonds", {{"primary_stalks", {{"sigma_c_Pa", 1e7}}}}}}; }
}  // namespace

TEST_CASE("bending-analytic: K x descent below failure, the first bond failure 4 M_c / (L - p) above it", "[sims]") {
  const PlantOptions plant = PlantOptions::article();
  const BondTable bonds = BondTable::article();
  const BendingOptions o = BendingOptions::article();
  const AnalyticBendingResult r = run_bending_analytic(o, plant, bonds);
  const BondParameters& b = bonds[BondClass::primary_stalks];
  const StalkOptions& s = plant.primary_stalk;
  CHECK(r.beam_stiffness_N_m == three_point_stiffness(ring_beam(s, b, 0.0), o.span_m));
  // By hand: 13 spheres on R_c = 0.8 mm, the lowest two at cos(pi/13) R_c below the axis.
  const double pi = std::numbers::pi, A = pi * b.radius_m * b.radius_m, I = pi * std::pow(b.radius_m, 4) / 4;
  const double Mc =
      b.critical_normal_stress_pa * 13 * (A * 0.64e-6 / 2 + I) / (0.8e-3 * std::cos(pi / 13) + b.radius_m);
  // 375 rings: the midspan ring's two layers, p / 2 off the middle, carry (L - p) F / 4.
  CHECK(r.bending_failure_force_N == Approx(4 * Mc / (0.13 - 0.4e-3)).epsilon(1e-12));
  CHECK(r.shear_failure_force_N == Approx(2 * 13 * A * b.critical_shear_stress_pa).epsilon(1e-12));
  // The article's 15 mm descent stays below the first failure (~3.7 N): the peak is K x 15 mm.
  CHECK(r.limited_by == "descent");
  CHECK(r.peak_force_N == r.beam_stiffness_N_m * 0.015);
  CHECK(r.bending_failure_force_N == Approx(3.67).epsilon(0.01));
  const json w = run(weak());
  CHECK(w["limited_by"] == "bond_bending");
  CHECK(w["peak_force_N"].get<double>() == Approx(r.bending_failure_force_N * 1e7 / 5.045e7).epsilon(1e-12));
  CHECK(w["displacement_at_peak_m"].get<double>() < 0.015);
}

TEST_CASE("bending-analytic: the defaults' effects block (every effect at absent) is the base model bit for bit",
          "[sims]") {
  const json base = run(json::object());
  const json defaults = find_virtual_test("bending-analytic")->defaults();
  REQUIRE(defaults["effects"].size() >= 2);
  CHECK(run(defaults) == base);
  json listed = weak();
  listed["effects"] = defaults["effects"];
  listed["covariates"] = {{"moisture_content_pct", 20}};
  CHECK(run(listed) == run(weak()));
}

TEST_CASE("bending-analytic: loading_rate moves stiffness by exp(a_S x) and the failure force by exp(a_sigma x)",
          "[sims]") {
  const json base = run(weak());
  json s = weak();
  s["bending"] = {{"loading_speed_m_s", 5e-3}};  // one decade above the reference 5e-4 m/s
  s["effects"] = {{"loading_rate", {{"stiffness_per_decade", 0.08}, {"strength_per_decade", 0.05}}}};
  const json r = run(s);
  CHECK(r["beam_stiffness_N_m"].get<double>() / base["beam_stiffness_N_m"].get<double>() ==
        Approx(std::exp(0.08)).epsilon(1e-12));
  CHECK(r["peak_force_N"].get<double>() / base["peak_force_N"].get<double>() == Approx(std::exp(0.05)).epsilon(1e-12));
  // Slower than the reference: softer and weaker.
  s["bending"]["loading_speed_m_s"] = 5e-5;
  const json slow = run(s);
  CHECK(slow["beam_stiffness_N_m"].get<double>() / base["beam_stiffness_N_m"].get<double>() ==
        Approx(std::exp(-0.08)).epsilon(1e-12));
  // Below failure the peak follows the stiffness (K x descent).
  json d = {{"bending", {{"loading_speed_m_s", 5e-2}}},
            {"effects", {{"loading_rate", {{"stiffness_per_decade", 0.1}, {"strength_per_decade", 0.3}}}}}};
  CHECK(run(d)["peak_force_N"].get<double>() / run(json::object())["peak_force_N"].get<double>() ==
        Approx(std::exp(0.2)).epsilon(1e-12));
}

TEST_CASE("bending-analytic: moisture moves stiffness and strength by exp(b (M - M_ref)), no covariate, a warning",
          "[sims]") {
  const json base = run(weak());
  json s = weak();
  s["effects"] = {{"moisture", {{"stiffness_per_pct", -0.02}, {"strength_per_pct", -0.01}, {"reference_pct", 50}}}};
  s["covariates"] = {{"moisture_content_pct", 60}};
  const json out = run_virtual_test("bending-analytic", s);
  CHECK(out["warnings"].empty());
  CHECK(out["responses"]["beam_stiffness_N_m"].get<double>() / base["beam_stiffness_N_m"].get<double>() ==
        Approx(std::exp(-0.2)).epsilon(1e-12));
  CHECK(out["responses"]["peak_force_N"].get<double>() / base["peak_force_N"].get<double>() ==
        Approx(std::exp(-0.1)).epsilon(1e-12));
  s.erase("covariates");
  const json none = run_virtual_test("bending-analytic", s);
  CHECK(none["responses"] == base);
  REQUIRE(none["warnings"].size() == 1);
}
