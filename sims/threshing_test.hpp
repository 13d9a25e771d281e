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
//   omega = sqrt(2 g (cos theta_c - cos theta_0) / L)   (point mass).
#include "bond_classes.hpp"
#include "material_set.hpp"
#include "plant_options.hpp"
#include "test_options.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace ricecal::sims {

struct ThreshingResult {
  int grains = 0;             // total over the plants
  int threshed = 0;           // detached from their plant's base
  double threshing_rate_pct = 0;
  double impact_speed_m_s = 0;    // head speed at contact
  double pendulum_angle_start_deg = 0;  // at the simulated start, just before contact (negative: on the approach side)
  double pendulum_angle_end_deg = 0;
  int bonds_broken = 0;
  long steps = 0;
  double time_step_s = 0;
  double physical_stable_step_s = 0;   // of the model at physical densities
  std::string step_limited_by;          // what limits the stable step (core's estimate)
  int rings_per_body = 1;               // coarse stalk setting used
  double grain_stalk_density_scale = 1;  // acceleration used (1 = none)
  // Share of the pendulum's mechanical energy (kinetic + potential, point
  // mass) given to the plant over the run: with threshing_rate_pct the check
  // of an acceleration (compare runs at two settings).
  double pendulum_energy_transfer_pct = 0;
  int bodies = 0, spheres_in_scene = 0, bond_count = 0;
  std::vector<std::string> warnings;
  nlohmann::json responses() const;
};

// Grains (bodies of Part::grain) not connected to any body in `roots`
// through intact bonds. Pure graph function (tested alone).
int detached_grains(int bodies, const std::vector<int>& grain_bodies, const std::vector<int>& roots,
                    const std::vector<std::pair<int, int>>& intact_body_links);

ThreshingResult run_threshing(const ThreshingOptions& options, const PlantOptions& plant, const BondTable& bonds, const MaterialSet& materials,
                              const RunOptions& run, int held_rings = 5);

}  // namespace ricecal::sims
