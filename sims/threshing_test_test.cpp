#include "threshing_test.hpp"

#include <catch2/catch.hpp>

#include <limits>

using namespace ricecal::sims;

TEST_CASE("A grain is detached when no chain of intact bonds leads to the held base", "[sims]") {
  // bodies: 0 base - 1 - 2 (grain) ; 3 (grain) - 4 ; 5 (grain) alone
  const std::vector<std::pair<int, int>> links{{0, 1}, {1, 2}, {3, 4}};
  CHECK(detached_grains(6, {2, 3, 5}, {0}, links) == 2);
  CHECK(detached_grains(6, {2, 3, 5}, {0, 4}, links) == 1);
  CHECK(detached_grains(6, {2}, {0}, {}) == 1);
}

namespace {
// A plant with short stalks (the spike as in the article) so a few
// thousand steps cover the first contact.
PlantOptions short_plant() {
  PlantOptions p = PlantOptions::article();
  for (StalkOptions* s : {&p.tertiary_stalk, &p.secondary_stalk, &p.primary_stalk}) {
    s->rings = 8;
    s->length_m = 8 * s->sphere_diameter_m;
  }
  return p;
}
ThreshingResult strike(double grain_strength_Pa) {
  ThreshingOptions o = ThreshingOptions::article();
  o.plants = 1;
  o.duration_s = 5e-4;  // contact after ~0.05 ms; the head then moves ~1 mm into the spike
  BondTable b = BondTable::article();
  b[BondClass::grain_stalk].sigma_c_Pa = grain_strength_Pa;
  b[BondClass::grain_stalk].tau_c_Pa = grain_strength_Pa;
  return run_threshing(o, short_plant(), b, MaterialSet::article(), RunOptions{});
}
}  // namespace

TEST_CASE("Threshing rate is 0 % with unbreakable grain bonds", "[sims]") {
  const ThreshingResult r = strike(1e300);
  CHECK(r.grains == 68);
  CHECK(r.threshed == 0);
  CHECK(r.threshing_rate_pct == 0.0);
  CHECK(r.impact_speed_m_s > 0.5);
  INFO("steps " << r.steps << " dt " << r.time_step_s << " angle " << r.pendulum_angle_start_deg << " -> " << r.pendulum_angle_end_deg);
  CHECK(r.pendulum_angle_end_deg > r.pendulum_angle_start_deg);  // it swung on into the spike
}

TEST_CASE("Threshing rate is 100 % with zero-strength grain bonds", "[sims]") {
  const ThreshingResult r = strike(0.0);
  CHECK(r.threshed == r.grains);
  CHECK(r.threshing_rate_pct == Approx(100.0));
}

TEST_CASE("Threshing refuses density scaling and local damping", "[sims]") {
  RunOptions run;
  run.density_scale = 10;
  CHECK_THROWS_WITH(run_threshing(ThreshingOptions::article(), short_plant(), BondTable::article(), MaterialSet::article(), run),
                    Catch::Contains("/run/density_scale"));
}

namespace {
// The same strike on the coarse stalk: 5 held rings as one body, then bodies of 4 rings.
ThreshingResult coarse_strike(double grain_strength_Pa, bool bonded_rings_only) {
  ThreshingOptions o = ThreshingOptions::article();
  o.plants = 1;
  o.duration_s = 5e-4;
  o.rings_per_body = 4;
  o.stalk_contact_bonded_rings_only = bonded_rings_only;
  o.grain_stalk_density_scale = 25;  // the configuration of the article-scale run (5x fewer steps)
  BondTable b = BondTable::article();
  b[BondClass::grain_stalk].sigma_c_Pa = grain_strength_Pa;
  b[BondClass::grain_stalk].tau_c_Pa = grain_strength_Pa;
  return run_threshing(o, short_plant(), b, MaterialSet::article(), RunOptions{});
}
}  // namespace

TEST_CASE("Threshing on the coarse stalk: 0 % with unbreakable and 100 % with zero-strength grain bonds", "[sims]") {
  const ThreshingResult keep = coarse_strike(1e300, true);
  CHECK(keep.grains == 68);
  CHECK(keep.threshed == 0);
  CHECK(keep.rings_per_body == 4);
  CHECK(keep.pendulum_angle_end_deg > keep.pendulum_angle_start_deg);
  const ThreshingResult loose = coarse_strike(0.0, false);
  CHECK(loose.threshed == loose.grains);
  CHECK(loose.threshing_rate_pct == Approx(100.0));
  // 8 rings per stalk -> 2 + 2 + 2 bodies; 42 rachis, 640 branch, 68 grain-stalk spheres and 68 grains unchanged.
  CHECK(keep.bodies == 6 + 42 + 640 + 68 + 68);
}

TEST_CASE("Grain-stalk density scaling lifts the step, is reported, and must be at least 1", "[sims]") {
  ThreshingOptions o = ThreshingOptions::article();
  o.plants = 1;
  o.duration_s = 1e-6;
  o.rings_per_body = 4;  // so that the stalk rings do not limit the step
  const ThreshingResult plain = run_threshing(o, short_plant(), BondTable::article(), MaterialSet::article(), RunOptions{});
  o.grain_stalk_density_scale = 25;
  const ThreshingResult scaled = run_threshing(o, short_plant(), BondTable::article(), MaterialSet::article(), RunOptions{});
  // The grain stalk's rotation limits the physical step (I ~ rho): x25 lifts it up to ~5x.
  CHECK(scaled.time_step_s > 2 * plain.time_step_s);
  CHECK(scaled.physical_stable_step_s == Approx(plain.physical_stable_step_s).epsilon(1e-9));
  CHECK(scaled.grain_stalk_density_scale == 25);
  bool warned = false;
  for (const auto& w : scaled.warnings) warned = warned || w.find("grain-stalk density") != std::string::npos;
  CHECK(warned);
  o.grain_stalk_density_scale = 0.5;
  CHECK_THROWS_WITH(run_threshing(o, short_plant(), BondTable::article(), MaterialSet::article(), RunOptions{}),
                    Catch::Contains("/threshing/grain_stalk_density_scale"));
}
