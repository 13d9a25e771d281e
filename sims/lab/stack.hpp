#pragma once
// Stack (repose) angle tests (Section 2.7).
//  - grain-grain: the 30 mm acrylic tube on a flat floor, filled, then lifted
//    at the lift speed; the grains run out and form a conical heap.
//  - stalk-stalk, grain-stalk: the 80 x 30 x 60 mm acrylic box (length x
//    width x height); its end wall at x = +length/2 is lifted and the pieces
//    run out along +x. Stalk pieces are the model's stalk (rings of spheres,
//    plant.<stalk>) cut to segment_length_m, each one rigid body; grains are
//    the plant's 5-sphere clumps (or single spheres with particle = "sphere").
// Fill: "packed" (a lattice, settled under gravity before the lift) or
// "factory" (seeded random non-overlapping insertion above factory_height_m,
// falling in; particle_factory.hpp). The angle is the slope of a
// least-squares line through the heap's surface profile (the highest sphere
// top per bin, over the distance from the tube axis or from the box's back
// wall), like the article's contour fit of the binarised side view (Figure 9).
#include "sims/lab/test_options.hpp"
#include "sims/plant/material_set.hpp"
#include "sims/plant/plant_options.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace ricecal::sims {

struct SurfacePoint {
  double r_m = 0;  // distance from the tube axis (tube) or the back wall (box)
  double z_m = 0;  // highest particle surface in the bin
};

// Least-squares line z = a + b r through the profile points on the heap's
// flank: heights between layer + 10 % and layer + 90 % of (highest - layer),
// `layer` = one particle thickness (the bed the heap stands on). The angle is
// atan(-b) in degrees; 0 for a bed at most 1.5 layers high; NaN ("not
// measurable") when fewer than 2 points lie on the flank. Pure function.
double repose_angle_deg(const std::vector<SurfacePoint>& profile, double layer_m);

struct StackResult {
  double repose_angle_deg = 0;
  std::vector<SurfacePoint> profile;
  int particles = 0;  // grains + stalk pieces (or spheres)
  int spheres = 0;    // spheres of all particles
  long steps = 0;
  double fill_top_m = 0;   // top of the factory column (factory) or of the packed fill
  double wall_time_s = 0;  // of the time loop (measured; responses()["timing"])
  double time_step_s = 0;
  std::vector<std::string> warnings;
  nlohmann::json responses() const;
};

StackResult run_stack(const StackOptions& options, const PlantOptions& plant, const MaterialSet& materials,
                      const RunOptions& run);

}  // namespace ricecal::sims
