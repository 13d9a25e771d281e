#pragma once
// Impact threshing (Section 2.6.1): the plant stands in a support device
// (the bottom rings of its tertiary stalk are held), a pendulum (point mass
// on a massless arm, striking head a cylinder across the spike) released at
// `release_angle_deg` swings down under gravity and strikes the spike. A
// grain counts as threshed when its bond path to the held base is broken.
// Threshing rate = threshed / total (Eq 11).
//
// The free swing before contact is not simulated: the article neglects air
// drag and pivot friction, so the pendulum is started just before contact
// with the angular velocity of energy conservation,
//   omega = sqrt(2 g (cos theta_c - cos theta_0) / L)   (point mass),
// at the time the exact (large-amplitude) swing takes to get there
// (free_swing_time_s); `duration_s` counts from the release, as the article's
// 0.3 s does, and only the rest after contact is integrated.
#include "sims/lab/test_options.hpp"
#include "sims/plant/bond_classes.hpp"
#include "sims/plant/material_set.hpp"
#include "sims/plant/plant_options.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace ricecal::sims {

struct ThreshingResult {
  int grains = 0;    // total over the plants
  int threshed = 0;  // detached from their plant's base
  double threshing_rate_pct = 0;
  double impact_speed_m_s = 0;          // head speed at contact
  double pendulum_angle_start_deg = 0;  // at the simulated start, just before contact (negative: on the approach side)
  double pendulum_angle_end_deg = 0;
  double free_swing_s = 0;  // release to the simulated start (exact, not integrated)
  double simulated_s = 0;   // integrated time from just before contact
  double total_time_s = 0;  // free_swing_s + simulated_s: time after release covered
  // Peak stresses of each grain's grain-stalk bonds while intact (sampled every
  // stress_sample_interval_s), median and max over the grains: continuous
  // responses for the equivalence of two models, where the threshed count of a
  // partial rate is a few borderline grains.
  double grain_bond_peak_normal_stress_median_Pa = 0, grain_bond_peak_shear_stress_median_Pa = 0;
  double grain_bond_peak_normal_stress_max_Pa = 0, grain_bond_peak_shear_stress_max_Pa = 0;
  double cpu_s = 0, wall_s = 0;  // of the integration (the only fields that differ between identical runs)
  int bonds_broken = 0;
  long steps = 0;
  double time_step_s = 0;
  double physical_stable_step_s = 0;  // of the model at physical densities
  std::string step_limited_by;        // what limits the stable step (core's estimate)
  std::vector<std::string>
      step_limiting_bodies;  // the three bodies with the smallest bond limits, in the plant's words (threshing_step.hpp)
  int branch_spheres_per_body = 1, rachis_spheres_per_body = 1;  // coarse spike settings used
  bool grain_stalk_on_branch = false;
  double twist_inertia_scale = 1;
  int rings_per_body = 1;                // coarse stalk setting used
  double grain_stalk_density_scale = 1;  // acceleration used (1 = none)
  // Share of the pendulum's mechanical energy (kinetic + potential, point
  // mass) given to the plant over the run: with threshing_rate_pct the check
  // of an acceleration (compare runs at two settings).
  double pendulum_energy_transfer_pct = 0;
  int bodies = 0, spheres_in_scene = 0, bond_count = 0;
  std::vector<std::string> warnings;
  nlohmann::json responses() const;
};

// Time a point-mass pendulum of arm L released at rest at -release_rad takes
// to swing to -contact_rad (0 <= contact_rad < release_rad), without drag:
//   t = sqrt(L / g) * integral_{psi_c}^{pi/2} dpsi / sqrt(1 - k^2 sin^2 psi),
// k = sin(release / 2), sin(psi_c) = sin(contact / 2) / k (the substitution
// sin(theta / 2) = k sin(psi) of the exact pendulum; K(k) for contact = 0).
double free_swing_time_s(double arm_length_m, double release_rad, double contact_rad, double g = 9.81);

// Grains (bodies of Part::grain) not connected to any body in `roots`
// through intact bonds. Pure graph function (tested alone).
int detached_grains(int bodies, const std::vector<int>& grain_bodies, const std::vector<int>& roots,
                    const std::vector<std::pair<int, int>>& intact_body_links);

ThreshingResult run_threshing(const ThreshingOptions& options, const PlantOptions& plant, const BondTable& bonds,
                              const MaterialSet& materials, const RunOptions& run, int held_rings = 5);

}  // namespace ricecal::sims
