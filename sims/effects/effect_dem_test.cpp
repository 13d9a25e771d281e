// Effects on a DEM run: the cheap bending sample (25 primary rings in 5 rigid
// bodies on an 8 mm span, 20 um descent, density x1e4, local damping; ~0.1 s).
#include "sims/effects/effect.hpp"
#include "sims/lab/virtual_test.hpp"

#include <catch2/catch.hpp>

#include <cmath>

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
