#pragma once
// Impact threshing (Section 2.6.1): the plants stand in a support device
// (the bottom rings of each tertiary stalk are held), a pendulum (point mass
// on a massless arm, striking head a cylinder across the spikes) released at
// `release_angle_deg` swings down under gravity and strikes the spikes. A
// grain counts as threshed when its bond path to its plant's held base is
// broken. Threshing rate = threshed / total (Eq 11).
//
// The free swing before contact is not simulated (pendulum.hpp): the article
// neglects air drag and pivot friction, so the pendulum is started just
// before contact with the angular velocity of energy conservation at the time
// the exact swing takes to get there; `duration_s` counts from the release,
// as the article's 0.3 s does, and only the rest after contact is integrated.
//
// `seeds` > 1 repeats the impact at run.seed, run.seed + 1, ... (the seed
// moves each plant by placement_jitter_m) and reports the rates' mean,
// standard deviation and every seed's rate: a partial rate scatters by a few
// grains between seeds.
//
// A run is three steps: build the rig (plants, their held bases, the
// pendulum), drive it (time stepping, sampling the grain bonds' stresses),
// measure (threshed grains, energy given by the pendulum).
#include "sims/effects/effect.hpp"
#include "sims/lab/pendulum.hpp"
#include "sims/lab/progress.hpp"
#include "sims/lab/run_options.hpp"
#include "sims/lab/threshing_count.hpp"
#include "sims/plant/bond_classes.hpp"
#include "sims/plant/material_set.hpp"
#include "sims/plant/plant_options.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace ricecal::sims {

// The settings block "threshing". Defaults: the article's (data/article_defaults.json "tests").
struct ThreshingOptions {
  double pendulum_mass_kg = 0;       // pendulum mass (arm + head as a point mass at arm length)
  double arm_length_m = 0;           // hinge to the head's centre
  double release_angle_deg = 0;      // release angle from the vertical, (0, 90]
  double head_radius_m = 0.01;       // radius of the striking head (a cylinder across the spikes)
  double strike_height_m = 0;        // height of the strike above the plants' base; 0 = middle of the spike
  int plants = 0;                    // plants per run, side by side along the hinge axis (the article: 2)
  double plant_spacing_m = 0;        // distance between two plants along the hinge axis; their spikes must stand apart
  double duration_s = 0;             // time after release (the article: 0.3 s); the free swing to contact is exact
  double contact_phase_s = 0;        // > 0: simulate exactly this long from just before contact instead (short checks)
  double placement_jitter_m = 1e-4;  // seed-driven random shift of each plant (varies the run)
  double article_time_step_s = 0;    // the article's step, checked against the ring-resolved plant's stable step
  int rings_per_body = 1;            // coarse stalk: rings per rigid body (1 = ring-resolved; coarse_stalk.hpp)
  bool stalk_contact_bonded_rings_only =
      false;                             // coarse stalk: only bonded boundary rings touch (all rings' mass kept)
  double grain_stalk_density_scale = 1;  // grain-stalk density x this (checked acceleration: compare two scales)
  double neighbour_skin_m = 0;  // Verlet skin (0 = core's default): the head's travel / skin sets the rebuild count
  double stress_sample_interval_s = 1e-5;  // grain-bond stresses sampled this often for their peaks
  int branch_spheres_per_body = 1;         // coarse spike: primary-branch spheres per rigid segment (coarse_spike.hpp)
  int rachis_spheres_per_body = 1;         // coarse spike: rachis spheres per rigid segment (1 = resolved)
  bool grain_stalk_on_branch = false;  // coarse spike: grain stalk rigid on its branch, grain-stalk - grain bond S/2
  double twist_inertia_scale = 1;      // smallest principal moment of elongated bodies x this, capped at the middle one
  double stalk_rotation_inertia_scale = 1;  // coarse stalk bodies: all three moments x this after the twist cap
  double spike_rotation_inertia_scale = 1;  // rachis and branch segments: all three moments x this after the twist cap
  int seeds = 1;                       // impacts at run.seed, run.seed + 1, ...: mean, standard deviation, each rate
  bool stop_when_settled = false;      // end the run at the first settled window (impact_settle.hpp), not at duration_s
  double settle_window_s = 5e-3;       // the settling criteria must hold over this much simulated time
  double settle_stress_ratio = 0.5;    // settled: intact grain bonds below this share of sigma_c and tau_c
  double settle_rest_speed_m_s = 0.01;  // settled: a detached grain slower than this is at rest
  static ThreshingOptions article();
  std::vector<Problem> validate(const std::string& path = "/threshing") const;
};

ThreshingOptions threshing_options_from_json(const nlohmann::json& j, const std::string& path,
                                             ThreshingOptions base = ThreshingOptions::article());
nlohmann::json to_json(const ThreshingOptions& o);

struct ThreshingResult {
  int grains = 0;    // total over the plants
  int threshed = 0;  // detached from their plant's base
  std::vector<int> threshed_per_plant;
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
  double physical_stable_step_s = 0;       // of this model at physical densities and inertia
  double ring_resolved_stable_step_s = 0;  // of the ring-resolved plant with the fine spike (the article's model)
  std::string step_limited_by;             // what limits the stable step (core's estimate)
  std::vector<std::string> step_limiting_bodies;  // the three smallest per-body limits (threshing_step.hpp)
  nlohmann::json step_limits;                     // what sets the step (step_limits_json, threshing_step.hpp)
  int branch_spheres_per_body = 1, rachis_spheres_per_body = 1;  // coarse spike settings used
  bool grain_stalk_on_branch = false;
  double twist_inertia_scale = 1;
  int rings_per_body = 1;                // coarse stalk setting used
  double grain_stalk_density_scale = 1;  // acceleration used (1 = none)
  // Share of the pendulum's mechanical energy (kinetic + potential, point
  // mass) given to the plants over the run: with threshing_rate_pct the check
  // of an acceleration (compare runs at two settings).
  double pendulum_energy_transfer_pct = 0;
  int bodies = 0, spheres_in_scene = 0, bond_count = 0;
  // The impact's settling (impact_settle.hpp), watched in every run: the time
  // after release of the first settled window (< 0: none), and the count and
  // energy transfer then; with stop_when_settled the run ends there.
  double settled_s = -1;
  int threshed_at_settled = 0;
  double pendulum_energy_transfer_at_settled_pct = 0;
  bool stopped_early = false;
  std::vector<std::string> warnings;
  nlohmann::json responses() const;
};

// One impact at run.seed. `effects` with a pivot hook (pivot_friction,
// air_drag) load the pendulum: its free swing to the plants is integrated
// with them (pendulum.hpp) and the DEM pendulum carries their torque, updated
// every stress_sample_interval_s.
ThreshingResult run_threshing(const ThreshingOptions& options, const PlantOptions& plant, const BondTable& bonds,
                              const MaterialSet& materials, const RunOptions& run, int held_rings = 5,
                              const ProgressObserver& progress = {}, const ActiveEffects& effects = {});

// `options.seeds` impacts at run.seed, run.seed + 1, ...
struct ThreshingSeeds {
  std::vector<std::int64_t> seeds;
  std::vector<ThreshingResult> runs;
  double rate_mean_pct = 0, rate_sd_pct = 0;      // sample standard deviation (n - 1)
  double energy_mean_pct = 0, energy_sd_pct = 0;  // of pendulum_energy_transfer_pct
  std::vector<std::string> warnings;              // every run's, once each
  nlohmann::json responses() const;
};
ThreshingSeeds run_threshing_seeds(const ThreshingOptions& options, const PlantOptions& plant, const BondTable& bonds,
                                   const MaterialSet& materials, const RunOptions& run,
                                   const ProgressObserver& progress = {}, const ActiveEffects& effects = {});

// `ricecal sim threshing`: the block's field lines, the complete default
// settings, and a run from a settings file's JSON (seeds = 1: one impact's
// responses; seeds > 1: ThreshingSeeds::responses()).
std::vector<std::string> threshing_fields();
nlohmann::json threshing_defaults();
nlohmann::json run_threshing_settings(const nlohmann::json& settings, const ProgressObserver& progress);

}  // namespace ricecal::sims
