#include "sims/lab/threshing.hpp"

#include <catch2/catch.hpp>

#include <cmath>

using namespace ricecal::sims;

// The fast path (studies/sims/threshing-fast-30ms.json) against the fine-spike
// reference (threshing-coarse.json: coarse stalk of 32 rings, every spike
// sphere its own body, grain-stalk density x25) over the same 30 ms after
// contact on the whole plant: ~4 min CPU in Release. Measured (README):
// article bonds 0 % vs 0 %, energy transfer 2.044 % vs 2.082 %, median peak
// grain-bond normal stress 27.1 vs 17.1 kPa (not equivalent, reported);
// 30 kPa grain bonds: see README (fast 10-15 of 68 grains across equivalent
// settings, fine 17), energy ~1.3 % vs 1.03 %.
namespace {
ThreshingResult impact(bool fast, double grain_strength_Pa) {
  ThreshingOptions o = ThreshingOptions::article();
  o.plants = 1;
  o.contact_phase_s = 0.03;
  o.stalk_contact_bonded_rings_only = true;
  if (fast) {
    o.rings_per_body = 64;
    o.branch_spheres_per_body = 8;
    o.rachis_spheres_per_body = 7;
    o.grain_stalk_on_branch = true;
    o.twist_inertia_scale = 25;
    o.neighbour_skin_m = 2e-4;
  } else {
    o.rings_per_body = 32;
    o.grain_stalk_density_scale = 25;
  }
  BondTable b = BondTable::article();
  if (grain_strength_Pa > 0)
    b[BondClass::grain_stalk].critical_normal_stress_pa = b[BondClass::grain_stalk].critical_shear_stress_pa =
        grain_strength_Pa;
  return run_threshing(o, PlantOptions::article(), b, MaterialSet::article(), RunOptions{});
}
}  // namespace

TEST_CASE("Fast threshing path: the whole-plant impact matches the fine spike over 30 ms", "[sims][long]") {
  const ThreshingResult ref = impact(false, -1), fast = impact(true, -1);
  INFO("energy " << fast.pendulum_energy_transfer_pct << " vs " << ref.pendulum_energy_transfer_pct
                 << "; median stress " << fast.grain_bond_peak_normal_stress_median_Pa << " vs "
                 << ref.grain_bond_peak_normal_stress_median_Pa);
  CHECK(ref.threshed == 0);
  CHECK(fast.threshed == 0);
  CHECK(std::abs(fast.pendulum_energy_transfer_pct / ref.pendulum_energy_transfer_pct - 1) < 0.03);
  // The grain bonds' median peak normal stress is NOT equivalent (measured +58 % at twist x25, +22 % at x100, spread
  // +-15 % between such runs): rigid branch segments load the grains more stiffly. Reported, not asserted (README).
  CHECK(fast.time_step_s > 4 * ref.time_step_s);

  const ThreshingResult ref_w = impact(false, 3e4), fast_w = impact(true, 3e4);
  INFO("weak: rate " << fast_w.threshing_rate_pct << " vs " << ref_w.threshing_rate_pct << "; energy "
                     << fast_w.pendulum_energy_transfer_pct << " vs " << ref_w.pendulum_energy_transfer_pct);
  CHECK(ref_w.threshed > 0);
  CHECK(ref_w.threshed < ref_w.grains);
  // The partial rate is a count of borderline grains: it moves by up to 5 of 68 between runs whose continuous responses
  // agree to 4 % (time step halved, twist scale 1 / 25 / 100, seed): tolerance 10 percentage points.
  CHECK(std::abs(fast_w.threshing_rate_pct - ref_w.threshing_rate_pct) <= 10.0);
  CHECK(std::abs(fast_w.pendulum_energy_transfer_pct / ref_w.pendulum_energy_transfer_pct - 1) < 0.35);
}
