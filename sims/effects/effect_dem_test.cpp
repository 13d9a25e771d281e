// Effects on a DEM run: the cheap bending sample (25 primary rings in 5 rigid
// bodies on an 8 mm span, 20 um descent, density x1e4, local damping; ~0.1 s).
#include "sims/effects/effect.hpp"
#include "sims/lab/threshing.hpp"
#include "sims/lab/virtual_test.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

using namespace ricecal::sims;
using nlohmann::json;

namespace {
json cheap_bending() {
  return {{"bending",
           {{"sample_length_m", 0.010},
            {"span_m", 0.008},
            {"descent_m", 0.02e-3},
            {"probe_start_gap_m", 0.0},
            {"loading_speed_m_s", 2.5e-3},
            {"rings_per_body", 5},
            {"retract", false}}},
          {"run", {{"density_scale", 1e4}, {"damping", "local"}}}};
}
// The run's output without its clocks.
json physics(json out) {
  out["responses"].erase("wall_seconds");
  out["responses"].erase("cpu_seconds");
  return out;
}
}  // namespace

TEST_CASE("DEM bending: every effect listed at its absent values is the base model bit for bit", "[sims]") {
  const json base = physics(run_virtual_test("bending", cheap_bending()));
  json s = cheap_bending();
  s["effects"] = find_virtual_test("bending")->defaults()["effects"];
  s["covariates"] = {{"moisture_content_pct", 20}};
  const json with = physics(run_virtual_test("bending", s));
  CHECK(with == base);  // exact: curve, peak, every response
  CHECK(base["responses"]["peak_force_N"].get<double>() > 0);
}

TEST_CASE("DEM bending: loading_rate acts as the bond table it computes, bit for bit, and stiffens the sample",
          "[sims]") {
  json s = cheap_bending();
  s["effects"] = {{"loading_rate", {{"stiffness_per_decade", 0.2}, {"strength_per_decade", 0.1}}}};
  const json with = physics(run_virtual_test("bending", s));
  // The same run with the transformed primary-stalk bonds written into the bond table.
  const double x = std::log10(2.5e-3 / 5e-4), fs = std::exp(0.2 * x), fc = std::exp(0.1 * x);
  const BondParameters b = BondTable::article()[BondClass::primary_stalks];
  json manual = cheap_bending();
  manual["bonds"] = {{"primary_stalks",
                      {{"kn_N_m3", b.normal_stiffness_pa_per_m * fs},
                       {"ks_N_m3", b.shear_stiffness_pa_per_m * fs},
                       {"sigma_c_Pa", b.critical_normal_stress_pa * fc},
                       {"tau_c_Pa", b.critical_shear_stress_pa * fc}}}};
  const json by_hand = physics(run_virtual_test("bending", manual));
  CHECK(with["curve"] == by_hand["curve"]);
  CHECK(with["responses"]["peak_force_N"] == by_hand["responses"]["peak_force_N"]);
  const json base = physics(run_virtual_test("bending", cheap_bending()));
  CHECK(with["responses"]["beam_stiffness_N_m"].get<double>() / base["responses"]["beam_stiffness_N_m"].get<double>() ==
        Approx(fs).epsilon(1e-12));
}

TEST_CASE("DEM bending: node_stiffening over the whole sample and unscattered strength scaling act as their bond table",
          "[sims]") {
  const BondParameters b = BondTable::article()[BondClass::primary_stalks];
  auto with_bonds = [&](double fs, double fc) {
    json s = cheap_bending();
    s["bonds"] = {{"primary_stalks",
                   {{"kn_N_m3", b.normal_stiffness_pa_per_m * fs},
                    {"ks_N_m3", b.shear_stiffness_pa_per_m * fs},
                    {"sigma_c_Pa", b.critical_normal_stress_pa * fc},
                    {"tau_c_Pa", b.critical_shear_stress_pa * fc}}}};
    return physics(run_virtual_test("bending", s));
  };
  json node = cheap_bending();
  node["effects"] = {
      {"node_stiffening",
       {{"stiffness_factor", 2.0}, {"strength_factor", 0.5}, {"node_length_m", 0.05}, {"internode_length_m", 0.05}}}};
  const json n = physics(run_virtual_test("bending", node)), by_hand = with_bonds(2.0, 0.5);
  CHECK(n["curve"] == by_hand["curve"]);
  CHECK(n["responses"]["peak_force_N"] == by_hand["responses"]["peak_force_N"]);
  json scatter = cheap_bending();
  scatter["effects"] = {{"bond_strength_scatter", {{"scale_ratio", 0.5}}}};
  const json sc = physics(run_virtual_test("bending", scatter)), halved = with_bonds(1.0, 0.5);
  CHECK(sc["curve"] == halved["curve"]);
  CHECK(sc["responses"]["bonds_broken"] == halved["responses"]["bonds_broken"]);
}

namespace {
// One plant with 8-ring stalks, the first 0.05 ms from the head's start 0.1 mm before the spike (~1 s CPU).
ThreshingResult short_strike(const json& effects) {
  PlantOptions p = PlantOptions::article();
  for (StalkOptions* s : {&p.tertiary_stalk, &p.secondary_stalk, &p.primary_stalk}) {
    s->rings = 8;
    s->length_m = 8 * s->sphere_diameter_m;
  }
  ThreshingOptions o = ThreshingOptions::article();
  o.plants = 1;
  o.contact_phase_s = 5e-5;
  return run_threshing(o, p, BondTable::article(), MaterialSet::article(), RunOptions{}, 5, {},
                       read_effects({{"effects", effects}}, "threshing"));
}
}  // namespace

TEST_CASE("DEM threshing: pivot losses at absent are the base run bit for bit, friction slows the swing by its work",
          "[sims]") {
  const ThreshingResult base = short_strike(json::object());
  const ThreshingResult absent =
      short_strike({{"pivot_friction", {{"friction_torque_N_m", 0.0}}}, {"air_drag", {{"head_drag_area_m2", 0.0}}}});
  auto physics_of = [](const ThreshingResult& r) {
    json j = r.responses();
    j.erase("timing");
    return j;
  };
  CHECK(physics_of(absent) == physics_of(base));
  const double Tf = 0.05, L = 0.25, m = 0.3, g = 9.81, release = std::numbers::pi / 4;
  const ThreshingResult f = short_strike({{"pivot_friction", {{"friction_torque_N_m", Tf}}}});
  // The free swing to the same start angle: 1/2 m v^2 = m g L (cos theta_c - cos theta_0) - T_f (theta_c + theta_0).
  const double th = base.pendulum_angle_start_deg * std::numbers::pi / 180;
  const double v2 = 2 * (m * g * L * (std::cos(th) - std::cos(release)) - Tf * (th + release)) / m;
  CHECK(f.pendulum_angle_start_deg == base.pendulum_angle_start_deg);
  CHECK(f.impact_speed_m_s == Approx(std::sqrt(v2)).epsilon(1e-7));
  CHECK(f.impact_speed_m_s < base.impact_speed_m_s);
  CHECK(f.free_swing_s > base.free_swing_s);
}

TEST_CASE(
    "DEM bending: bond_plasticity makes the sample's bonds yield through core's bond law, so weak bonds fail later",
    "[sims]") {
  json weak = cheap_bending();
  weak["bonds"] = {{"primary_stalks", {{"sigma_c_Pa", 1e3}}}};  // bonds fail within the 20 um descent
  const json base = physics(run_virtual_test("bending", weak));
  REQUIRE(base["responses"]["bonds_broken"].get<int>() > 0);
  weak["effects"] = {{"bond_plasticity", {{"yield_fraction", 0.2}, {"hardening_ratio", 0.05}}}};
  const json plastic = physics(run_virtual_test("bending", weak));
  // Yielding at 0.2 sigma_c, the bonds reach sigma_c only after 1 + 0.8 / 0.05 = 17x the elastic travel:
  // the sample carries more force at the end of the descent.
  CHECK(plastic["curve"]["force_N"].back().get<double>() > base["curve"]["force_N"].back().get<double>());
  CHECK(plastic["curve"] != base["curve"]);
}
