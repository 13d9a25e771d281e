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
// wall), like the article's contour fit of the binarised side view (Figure 9;
// heap_profile.hpp, which also says when a profile is not measurable).
//
// A run is three steps: build the rig (container, fill), drive (settle, lift),
// measure (profile and its fit).
#include "sims/lab/heap_profile.hpp"
#include "sims/lab/progress.hpp"
#include "sims/lab/run_options.hpp"
#include "sims/plant/material_set.hpp"
#include "sims/plant/plant_options.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace ricecal::sims {

// The settings block "stack". Defaults: the article's (data/article_defaults.json "tests").
struct StackOptions {
  std::string kind;                  // "grain-grain" (tube), "stalk-stalk" or "grain-stalk" (box)
  double tube_diameter_m = 0;        // grain-grain: acrylic tube inner diameter
  double tube_height_m = 0;          // grain-grain: tube height
  double box_length_m = 0;           // box tests: inner length (the lifted wall is an end wall)
  double box_width_m = 0;            // box tests: inner width
  double box_height_m = 0;           // box tests: inner height
  int grains = 0;                    // grains to fill in
  std::string particle = "grain";    // the grains: "grain" (5-sphere clumps) or "sphere" (single spheres, for checks)
  double sphere_diameter_m = 0.004;  // particle = "sphere": diameter
  int segments = 0;                  // stalk segments to fill in (box tests)
  double segment_length_m = 0;       // stalk segment length
  std::string stalk;                 // stalk of the segments
  double lift_speed_m_s = 0;         // tube or wall lifting speed
  std::string fill = "packed";       // "packed" (lattice start, settled) | "factory" (random insertion, all at t = 0)
  double factory_height_m = 0;       // factory fill: release height
  double factory_rate_per_s = 0;   // the article's factory rate: recorded, not reproduced (no particles added mid-run)
  double lift_start_s = 0;         // the tube or wall starts to lift at this time (fill settles before)
  double duration_s = 0;           // total simulated time
  double article_time_step_s = 0;  // the article's step, checked and reported
  static StackOptions article(const std::string& kind);
  std::vector<Problem> validate(const PlantOptions& plant, const std::string& path = "/stack") const;
};

StackOptions stack_options_from_json(const nlohmann::json& j, const std::string& path, StackOptions base);
nlohmann::json to_json(const StackOptions& o);

struct StackResult {
  double repose_angle_deg = 0;  // NaN when not measurable (heap.reason says why)
  HeapFit heap;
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
                      const RunOptions& run, const ProgressObserver& progress = {});

// `ricecal sim stack-KIND` (kind grain-grain, grain-stalk, stalk-stalk): the
// block's field lines, the complete default settings, and a run from a
// settings file's JSON.
std::vector<std::string> stack_fields();
nlohmann::json stack_defaults(const std::string& kind);
nlohmann::json run_stack_settings(const std::string& kind, const nlohmann::json& settings,
                                  const ProgressObserver& progress);

}  // namespace ricecal::sims
