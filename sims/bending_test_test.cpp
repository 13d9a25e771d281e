#include "bending_test.hpp"

#include <catch2/catch.hpp>

using namespace ricecal::sims;

namespace {
// A short primary-stalk sample (16 mm, 40 rings, 12 mm span) pressed 20 um and
// held until it is at rest. Stalk contact modulus raised to 280 MPa so the
// probe does not sink into the rings: the test is about the bonds.
BendingResult small_deflection(double stiffness_factor) {
  BendingOptions o = BendingOptions::article();
  o.sample_length_m = 0.016;
  o.span_m = 0.012;
  o.descent_m = 20e-6;
  o.loading_speed_m_s = 5e-4;
  o.probe_start_gap_m = 0;
  o.hold_s = 0.4;
  o.retract = false;
  o.record_interval_m = 1e-6;
  RunOptions run;
  run.density_scale = 1e6;
  run.damping = "local";
  MaterialSet m = MaterialSet::article();
  m.materials["stalk"].youngs_modulus_Pa = 2.8e8;
  BondTable b = BondTable::article();
  b[BondClass::primary_stalks].kn_N_m3 *= stiffness_factor;
  b[BondClass::primary_stalks].ks_N_m3 *= stiffness_factor;
  return run_bending(o, PlantOptions::article(), b, m, run);
}
}  // namespace

TEST_CASE("Ring-bond beam: EI = p S_n n (A_B R_c^2/2 + I_B) and the three-point stiffness 48EI/L^3 with shear", "[sims]") {
  const StalkOptions s = PlantOptions::article().primary_stalk;
  BondParameters b;
  b.kn_N_m3 = 1e12, b.ks_N_m3 = 4e11, b.radius_m = 0.5e-3;
  const RingBeam beam = ring_beam(s, b, 1e-7);
  const double A = M_PI * 0.25e-6, I = M_PI * std::pow(0.5e-3, 4) / 4;
  CHECK(beam.EI_N_m2 == Approx(0.4e-3 * 1e12 * 13 * (A * 0.64e-6 / 2 + I)).epsilon(1e-12));
  CHECK(three_point_stiffness(beam, 0.13) == Approx(1 / (std::pow(0.13, 3) / (48 * beam.EI_N_m2) + 0.13 / (4 * beam.GA_N))).epsilon(1e-12));
}

TEST_CASE("At small deflection the bending force equals the ring-bond beam formula and is linear in bond stiffness", "[sims]") {
  const BendingResult r1 = small_deflection(1.0);
  const BendingResult r2 = small_deflection(2.0);
  const CurvePoint& p1 = r1.curve.back();
  const CurvePoint& p2 = r2.curve.back();
  INFO("F/delta = " << p1.force_N / p1.deflection_m << " theory " << r1.beam_stiffness_N_m);
  REQUIRE(p1.deflection_m > 0);
  REQUIRE(p1.kinetic_J / p1.elastic_J < 1e-6);  // at rest
  CHECK(p1.force_N / p1.deflection_m == Approx(r1.beam_stiffness_N_m).epsilon(0.03));
  CHECK(p2.force_N / p2.deflection_m == Approx(r2.beam_stiffness_N_m).epsilon(0.03));
  // Linear in the bond stiffness: doubling S_n and S_t doubles F/delta.
  CHECK((p2.force_N / p2.deflection_m) / (p1.force_N / p1.deflection_m) == Approx(2.0).epsilon(0.02));
  CHECK(r1.bonds_broken == 0);
}

namespace {
BendingResult cheap_variant(double speed) {
  BendingOptions o = BendingOptions::article();
  o.sample_length_m = 0.010;  // 25 rings
  o.span_m = 0.008;
  o.descent_m = 0.2e-3;
  o.loading_speed_m_s = speed;
  o.retract = false;
  RunOptions run;
  run.density_scale = 1e4;
  run.damping = "local";
  return run_bending(o, PlantOptions::article(), BondTable::article(), MaterialSet::article(), run);
}
}  // namespace

// The article's 150 mm run costs ~1e6 steps over 4862 bonds (see sims/README.md):
// this cheaper variant checks the same criterion at its own settings.
TEST_CASE("Cheap bending variant: halving the loading speed changes the peak force by less than 2 %", "[sims]") {
  const BendingResult a = cheap_variant(2.5e-3);
  const BendingResult b = cheap_variant(1.25e-3);
  INFO("peaks " << a.peak_force_N << " " << b.peak_force_N);
  CHECK(a.peak_force_N > 0);
  CHECK(std::abs(a.peak_force_N / b.peak_force_N - 1) < 0.02);
  // The indicators say quasi-static too.
  CHECK(b.kinetic_over_elastic_at_peak < 0.01);
  CHECK(b.force_imbalance_at_peak < 0.02);
  CHECK(b.loading_time_over_period > 20);
}

TEST_CASE("The article's 2e-6 s step is reported as unstable for the bonded stalk and the run uses a stable step", "[sims]") {
  BendingOptions o = BendingOptions::article();
  o.sample_length_m = 0.004;  // 10 rings, a few steps
  o.span_m = 0.003;
  o.descent_m = 1e-7;
  o.probe_start_gap_m = 0;
  o.retract = false;
  RunOptions run;
  const BendingResult r = run_bending(o, PlantOptions::article(), BondTable::article(), MaterialSet::article(), run);
  REQUIRE(r.warnings.size() == 1);
  CHECK(r.warnings[0].find("exceeds this model's stable step") != std::string::npos);
  CHECK(r.physical_stable_step_s < 2e-6 / 10);
  CHECK(r.time_step_s <= r.physical_stable_step_s);
}


namespace {
// 45 primary rings (18 mm) on a 12 mm span: mid-span and support rings are
// the centres of 5-ring bodies.
double small_deflection_stiffness(int rings_per_body) {
  BendingOptions o = BendingOptions::article();
  o.sample_length_m = 0.018;
  o.span_m = 0.012;
  o.descent_m = 20e-6;
  o.loading_speed_m_s = 5e-4;
  o.probe_start_gap_m = 0;
  o.hold_s = 0.4;
  o.retract = false;
  o.record_interval_m = 1e-6;
  o.rings_per_body = rings_per_body;
  RunOptions run;
  run.density_scale = 1e6;
  run.damping = "local";
  MaterialSet m = MaterialSet::article();
  m.materials["stalk"].youngs_modulus_Pa = 2.8e8;
  const BendingResult r = run_bending(o, PlantOptions::article(), BondTable::article(), m, run);
  return r.curve.back().force_N / r.curve.back().deflection_m;
}
}  // namespace

TEST_CASE("Coarse stalk: rigid bodies of 3 and 5 rings with S/m bonds keep the bending stiffness (within 2 % and 4 %)", "[sims]") {
  const double fine = small_deflection_stiffness(1);
  const double c3 = small_deflection_stiffness(3);
  const double c5 = small_deflection_stiffness(5);
  INFO("F/delta fine " << fine << " m=3 " << c3 << " m=5 " << c5);
  CHECK(c3 / fine == Approx(1.0).epsilon(0.02));
  CHECK(c5 / fine == Approx(1.0).epsilon(0.04));
  CHECK(std::abs(c3 / fine - 1) < std::abs(c5 / fine - 1));  // converges as the bodies shrink
}
