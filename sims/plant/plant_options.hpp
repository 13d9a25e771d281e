#pragma once
// Settings of the whole-plant geometry (Section 2.4, Appendix A): every count,
// size and angle is a field. Defaults are the article's, read from
// data/article_defaults.json by PlantOptions::article(); the zero initialisers
// below only mark "not set".
#include "sims/error.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace ricecal::sims {

// A hollow stalk made of rigid rings stacked along its axis (Eq A1: ring
// pitch = sphere diameter 2R).
struct StalkOptions {
  int rings = 0;                      // number of rigid rings (607 / 502 / 384 in the article)
  int spheres_per_ring = 0;           // spheres evenly spaced on each ring's circle
  double sphere_diameter_m = 0;       // ring sphere diameter = ring pitch along the axis (Eq A1)
  double ring_circle_diameter_m = 0;  // diameter of the circle through the sphere centres
  double length_m = 0;                // stalk length; must equal rings x sphere_diameter_m
  double pitch_m() const { return sphere_diameter_m; }
  double outer_diameter_m() const { return ring_circle_diameter_m + sphere_diameter_m; }
  double inner_diameter_m() const { return ring_circle_diameter_m - sphere_diameter_m; }
  std::vector<Problem> validate(const std::string& path) const;
};

struct RachisOptions {
  int spheres = 0;               // rachis spheres in a straight chain on the stalk axis
  double sphere_diameter_m = 0;  // rachis sphere diameter = chain pitch
  std::vector<Problem> validate(const std::string& path) const;
};

struct BranchOptions {
  int side_branches = 0;              // side primary branches, in pairs on opposite sides of the rachis
  int top_branches = 0;               // top primary branches (0 or 2), parallel to the rachis at its top
  int spheres = 0;                    // spheres per primary branch (chain at pitch = diameter, Eq A7)
  double sphere_diameter_m = 0;       // primary-branch sphere diameter
  double alpha_deg = 0;               // angle alpha between a side branch and the rachis
  double stagger_deg = 0;             // rotation about the rachis between successive pairs (90 deg)
  int first_level_rachis_sphere = 0;  // rachis sphere (0-based) carrying the lowest pair of side branches
  int level_step_rachis_spheres = 0;  // rachis spheres between successive pairs (L1 of Eq A6)
  std::vector<Problem> validate(const std::string& path) const;
};

struct GrainStalkOptions {
  double sphere_diameter_m = 0;  // the grain stalk is one sphere between branch and grain
  std::vector<Problem> validate(const std::string& path) const;
};

struct GrainOptions {
  int per_side_branch = 0;                 // grains on each side branch (alternating sides, Eq A10)
  int per_top_branch = 0;                  // grains on each top branch (outer side, Eq A19)
  std::vector<double> sphere_diameters_m;  // the clump's spheres from the stalk end to the tip
  double length_m = 0;                     // grain length, tip to tip of the clump
  double beta_deg = 0;                     // angle beta between grain axis and its branch
  int side_first_branch_sphere = 0;        // branch sphere (0-based) of the lowest grain stalk pair, side branch
  int side_step_branch_spheres = 0;        // branch spheres between grain-stalk pairs (L2), side branch
  int top_first_branch_sphere = 0;         // branch sphere of the lowest grain stalk, top branch
  int top_step_branch_spheres = 0;         // branch spheres between grain stalks, top branch
  // Centre spacing of the clump's spheres so that the clump spans length_m.
  double sphere_spacing_m() const;
  std::vector<Problem> validate(const std::string& path) const;
};

struct PlantOptions {
  StalkOptions tertiary_stalk;   // bottom internode (origin at the centre of its bottom ring)
  StalkOptions secondary_stalk;  // middle internode
  StalkOptions primary_stalk;    // top internode, carries the spike
  RachisOptions rachis;
  BranchOptions primary_branch;
  GrainStalkOptions grain_stalk;
  GrainOptions grain;

  static PlantOptions article();  // the article's plant (data/article_defaults.json "plant")
  int grains() const {
    return primary_branch.side_branches * grain.per_side_branch + primary_branch.top_branches * grain.per_top_branch;
  }
  const StalkOptions& stalk(const std::string& name) const;  // "primary_stalk" | "secondary_stalk" | "tertiary_stalk"
  std::vector<Problem> validate(const std::string& path = "/plant") const;
};

// The spheres and bonds build_plant makes from `options`, counted from the settings alone
// (in doubles: no count overflows, whatever the settings), so that a plant too large to
// afford is refused before anything is built.
struct PlantSize {
  double spheres = 0;
  double bonds = 0;
  std::string largest;  // the settings of the part with the most spheres + bonds, e.g. "/plant/primary_stalk/rings"
};
PlantSize plant_size(const PlantOptions& options);

// Reads a "plant" object over `base`: only the keys present are changed.
PlantOptions plant_options_from_json(const nlohmann::json& j, const std::string& path,
                                     PlantOptions base = PlantOptions::article());
StalkOptions stalk_options_from_json(const nlohmann::json& j, const std::string& path, StalkOptions base);
nlohmann::json to_json(const PlantOptions& p);
nlohmann::json to_json(const StalkOptions& s);
// The plant's fields by part, for `ricecal sim --list`.
std::vector<std::string> describe_plant_options();

}  // namespace ricecal::sims
