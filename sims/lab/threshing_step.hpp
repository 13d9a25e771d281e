#pragma once
// Which body of the plant limits the impact's explicit time step, in the
// plant's words. core's estimate (core/time_step.hpp) names the kind of limit
// ("bonds", "clump rotation", "contact duration"); core::body_step_limits
// gives each free sphere's and clump's bond and clump-rotation limits, and
// this keys them by geometry body and names the body's part and the term, so
// a coarsening can be aimed at what holds the step. The smallest value equals
// core's min(bond_limit_s, clump_limit_s) (tested). step_limits_json puts the
// same in every lab result (threshing, bending, tensile, shear).
#include "sims/plant/coarse_stalk.hpp"
#include "sims/plant/plant_geometry.hpp"
#include "sims/plant/plant_scene.hpp"

#include "core/scene.hpp"
#include "core/simulation.hpp"
#include "core/time_step.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace ricecal::sims {

struct BodyStepLimit {
  int body = -1;  // geometry body
  Part part = Part::rachis;
  double limit_s = 0;            // min of the three below
  double translation_s = 0;      // bond translation sqrt(m / k_sum) (infinite without bonds)
  double rotation_s = 0;         // bond rotation sqrt(I_min / kr_sum)
  double clump_rotation_s = 0;   // clump-scaled Rayleigh limit of its spheres (infinite for a free sphere)
  std::string governing;         // core's name of the smallest: "bond translation", "bond rotation", "clump rotation"
  std::string describe() const;  // e.g. "primary_branch body 812: bond rotation 1.1e-07 s (...)"
};

// Per-body limits of the geometry's bodies in `scene` (core::body_step_limits
// with the run's settings: bodies with neither a bond nor a clump limit and
// fixed bodies left out), smallest first.
std::vector<BodyStepLimit> body_step_limits(const core::Scene& scene, const PlantGeometry& geometry,
                                            const PlacedGeometry& placed, const core::TimeStepSettings& settings);

// What sets a lab test's step, for its result ("step_limits"): core's
// governing limit and the margin to the next one (RunSummary), the estimate's
// limits (Rayleigh over free spheres, clump rotation, bonds, contact duration
// / steps_per_contact), and the `count` smallest per-body limits described.
nlohmann::json step_limits_json(const core::Simulation& sim, const PlantGeometry& geometry,
                                const PlacedGeometry& placed, int count = 3);

// The rotational step lever of an impact: every principal moment of the
// composite bodies x a scale (after the twist cap; plant_scene.cpp), mass
// unchanged, so their bond-rotation limits sqrt(I_min / kr_sum) rise by the
// square root and the translation limits stay. `stalk` scales the coarse
// stalk's bodies (tertiary, secondary, primary), `spike` the rachis and branch
// segments; single spheres and grains keep their inertia. Sets
// plant.body_rotation_scale (left empty when both are 1).
void scale_body_rotation(CoarsePlant& plant, double stalk, double spike);

}  // namespace ricecal::sims
