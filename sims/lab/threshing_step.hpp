#pragma once
// Which body of the plant limits the impact's explicit time step, in the
// plant's words. core's estimate (core/time_step.hpp) reports only "bonds" or
// "contacts"; this repeats its per-body bond limits, min(sqrt(m / k_sum),
// sqrt(I_min / kr_sum)), for every body of the scene and names the body's part
// and the term, so a coarsening can be aimed at what holds the step. The
// smallest value equals core's bond_limit_s (tested).
#include "sims/plant/plant_geometry.hpp"
#include "sims/plant/plant_scene.hpp"

#include "core/scene.hpp"

#include <string>
#include <vector>

namespace ricecal::sims {

struct BodyStepLimit {
  int body = -1;  // geometry body
  Part part = Part::rachis;
  double limit_s = 0;            // min of the two terms below
  double translation_s = 0;      // sqrt(m / k_sum)
  double rotation_s = 0;         // sqrt(I_min / kr_sum)
  std::string describe() const;  // e.g. "primary_branch body 812: rotation 1.1e-07 s (translation 4.4e-07 s)"
};

// Per-body bond limits of the geometry's bodies in `scene` (bodies without
// bonds and fixed bodies left out), smallest first.
std::vector<BodyStepLimit> body_step_limits(const core::Scene& scene, const PlantGeometry& geometry,
                                            const PlacedGeometry& placed);

}  // namespace ricecal::sims
