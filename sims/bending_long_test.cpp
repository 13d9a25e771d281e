#include "bending_test.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace ricecal::sims;

// The article's own settings (150 mm primary stalk, 60 mm/min, 15 mm) with
// ricecal's default acceleration (density x 1e6, local damping 0.7) on the
// coarse stalk of 15 rings per body (25 bodies): ~3 min for both runs. The
// ring-resolved version (rings_per_body = 1) is ~20 and ~40 min.
TEST_CASE("Article bending at the default acceleration: halving the loading speed changes the peak by less than 2 %", "[sims][long]") {
  auto run = [](double speed) {
    BendingOptions o = BendingOptions::article();
    o.loading_speed_m_s = speed;
    o.rings_per_body = 15;
    o.retract = false;
    RunOptions r;
    r.density_scale = 1e6;
    r.damping = "local";
    r.max_bond_steps = 1e11;
    return run_bending(o, PlantOptions::article(), BondTable::article(), MaterialSet::article(), r);
  };
  const double v = BendingOptions::article().loading_speed_m_s;
  const BendingResult a = run(v), b = run(0.5 * v);
  INFO("peaks " << a.peak_force_N << " " << b.peak_force_N);
  CHECK(std::abs(a.peak_force_N / b.peak_force_N - 1) < 0.02);
  CHECK(a.kinetic_over_elastic_at_peak < 0.01);
  CHECK(a.force_imbalance_at_peak < 0.02);
}
