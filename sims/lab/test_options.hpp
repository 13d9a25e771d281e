#pragma once
// Settings of the virtual lab tests. Every field has a one-line comment; the
// article's values come from data/article_defaults.json ("tests") through
// each struct's article(); numerical settings that the article does not
// prescribe (time-step fraction, damping) have neutral defaults here.
// validate() returns messages naming the JSON path and the fix.
#include "sims/error.hpp"
#include "sims/plant/plant_options.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace ricecal::sims {

// Numerics shared by all tests. Any quasi-static acceleration is explicit
// here and reported with the run's quasi-static indicator.
struct RunOptions {
  double time_step_s = 0;             // explicit step; 0 = time_step_fraction x the stable step
  double time_step_fraction = 0.5;    // used when time_step_s = 0, in (0, 1]
  std::string damping = "none";       // "none" or "local" (PFC non-viscous; quasi-static tests only)
  std::string rolling_model = "cdt";  // rolling resistance: "cdt" (EDEM's standard, constant torque) or "epsd"
  double local_damping = 0.7;         // alpha of local damping, in [0, 1)
  double density_scale = 1.0;    // mass scaling (quasi-static only): rho x this, gravity / this so weights stay true
  int threads = 1;               // OpenMP threads inside the run (results identical for any count)
  int seed = 1;                  // varies the run (placement perturbations)
  std::string csv_path;          // write the response curve here ("" = no file)
  std::string vtk_prefix;        // write VTK snapshots with this prefix ("" = none)
  int vtk_frames = 0;            // number of VTK snapshots over the run
  double max_bond_steps = 2e10;  // refuse runs costing more (bonds x steps; ~2 h at the engine's ~3e6 bond-steps/s)
  std::vector<Problem> validate(const std::string& path = "/run") const;
};

struct BendingOptions {
  std::string stalk;             // "primary_stalk" | "secondary_stalk" | "tertiary_stalk"
  double sample_length_m = 0;    // sample length; a whole number of ring pitches
  double span_m = 0;             // distance between the support axes; < sample length
  double support_radius_m = 0;   // radius of the two cylindrical supports
  double probe_radius_m = 0;     // radius of the cylindrical probe
  double probe_start_gap_m = 0;  // gap between probe and sample top at t = 0
  double loading_speed_m_s = 0;  // probe descent speed
  double descent_m = 0;          // probe travel after contact, then retraction
  double retract_speed_m_s = 0;  // probe retraction speed
  bool retract = true;           // simulate the retraction (the peak is reached before it)
  double hold_s = 0;             // hold the probe at full descent this long before retracting (relaxation)
  int rings_per_body = 1;  // coarse stalk: rings per rigid body (bond stiffness / this; see build_coarse_stalk_segment)
  double record_interval_m = 0;    // probe travel between curve points; 0 = descent / 200
  double article_time_step_s = 0;  // the article's step, checked against the stable step and reported
  // Quasi-static equilibrium mode (bending.hpp): "explicit" = one continuous
  // descent at loading_speed_m_s; "relaxed" = `increments` equal probe steps, each moved at
  // loading_speed_m_s and then held until the force residual and kinetic/elastic are < relax_tolerance.
  double neighbour_skin_m =
      0;  // Verlet skin of the neighbour lists (0 = core's default): the probe's travel / skin sets the rebuild count
  double ramp_m = 0;  // explicit: probe travel (gap included) over which the speed rises linearly to loading_speed_m_s
  std::string mode = "explicit";  // "explicit" | "relaxed"
  int increments = 10;            // relaxed: equilibrium points over the descent (>= 1)
  double relax_tolerance =
      2e-3;  // relaxed: |F_probe + W - F_supports| / F_probe and E_kin / E_el below this = equilibrium
  double relax_max_periods = 5;  // relaxed: hold budget per increment in first bending periods; beyond it the run warns
  static BendingOptions article();
  int rings(const PlantOptions& plant) const;  // sample_length / ring pitch
  std::vector<Problem> validate(const PlantOptions& plant, const std::string& path = "/bending") const;
};

struct ThreshingOptions {
  double pendulum_mass_kg = 0;    // pendulum mass (arm + head as a point mass at arm length)
  double arm_length_m = 0;        // hinge to the head's centre
  double release_angle_deg = 0;   // release angle from the vertical, (0, 90]
  double head_radius_m = 0.01;    // radius of the striking head (a cylinder across the spike)
  double strike_height_m = 0;     // height of the strike above the plant's base; 0 = middle of the spike
  int plants = 0;                 // plants per run (the article: 2)
  double plant_spacing_m = 0.01;  // distance between two plants, along the hinge axis
  double duration_s =
      0;  // time after release (the article: 0.3 s); the free swing to just before contact is exact, the rest is simulated
  double contact_phase_s =
      0;  // > 0: simulate exactly this long from just before contact instead (short checks); 0 = up to duration_s
  double placement_jitter_m = 1e-4;  // seed-driven random shift of each plant (varies the run)
  double article_time_step_s = 0;    // the article's step, checked and reported
  int rings_per_body = 1;            // coarse stalk: rings per rigid body (1 = ring-resolved; see coarse_stalk.hpp)
  bool stalk_contact_bonded_rings_only =
      false;  // coarse stalk: only bonded boundary rings touch (mass of all rings kept)
  double grain_stalk_density_scale =
      1;  // grain-stalk spheres' density x this (checked acceleration; report it beside a run at another scale)
  double neighbour_skin_m =
      0;  // Verlet skin of the neighbour lists (0 = core's default): the head's travel / skin sets the rebuild count
  double stress_sample_interval_s = 1e-5;  // grain-bond stresses sampled this often for their peaks (s)
  int branch_spheres_per_body =
      1;  // coarse spike: primary-branch spheres per rigid segment (1 = resolved; see coarse_spike.hpp)
  int rachis_spheres_per_body = 1;  // coarse spike: rachis spheres per rigid segment (1 = resolved)
  bool grain_stalk_on_branch =
      false;  // coarse spike: grain-stalk sphere rigid on its branch, the grain-stalk - grain bond (S / 2) kept
  double twist_inertia_scale =
      1;  // smallest principal moment of elongated bodies (spike segments, coarse stalk bodies) x this, capped at the middle one (checked acceleration)
  static ThreshingOptions article();
  std::vector<Problem> validate(const std::string& path = "/threshing") const;
};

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
  std::string fill =
      "packed";  // "packed" (lattice start, settled) or "factory" (random insertion above factory_height_m at t = 0)
  double factory_height_m = 0;  // factory fill: release height
  double factory_rate_per_s =
      0;                    // the article's factory rate: recorded, not reproduced (core adds no particles mid-run)
  double lift_start_s = 0;  // the tube or wall starts to lift at this time (fill settles before)
  double duration_s = 0;    // total simulated time
  double article_time_step_s = 0;  // the article's step, checked and reported
  static StackOptions article(const std::string& kind);
  std::vector<Problem> validate(const PlantOptions& plant, const std::string& path = "/stack") const;
};

// Tensile (kind "tensile") or shear ("shear") test of a sample of one
// structure: the loop back to the bond derivation (Eqs 1-10).
struct SampleTestOptions {
  std::string kind;              // "tensile" or "shear"
  std::string structure;         // Table A7 row of a member: primary_stalks, rachis, primary_branches, ...
  double sample_length_m = 0;    // sample length (Section 2.3: 40 mm)
  double speed_m_s = 0;          // clamp (tensile) or blade (shear) speed
  double blade_thickness_m = 0;  // shear: blade thickness
  double max_strain = 0.05;      // tensile: stop after this strain if nothing broke
  static SampleTestOptions article(const std::string& kind);
  std::vector<Problem> validate(const PlantOptions& plant, const std::string& path) const;
};

// JSON readers over a base (only keys present change) and writers.
RunOptions run_options_from_json(const nlohmann::json& j, const std::string& path, RunOptions base = {});
BendingOptions bending_options_from_json(const nlohmann::json& j, const std::string& path,
                                         BendingOptions base = BendingOptions::article());
ThreshingOptions threshing_options_from_json(const nlohmann::json& j, const std::string& path,
                                             ThreshingOptions base = ThreshingOptions::article());
StackOptions stack_options_from_json(const nlohmann::json& j, const std::string& path, StackOptions base);
SampleTestOptions sample_options_from_json(const nlohmann::json& j, const std::string& path, SampleTestOptions base);
nlohmann::json to_json(const RunOptions& o);
nlohmann::json to_json(const BendingOptions& o);
nlohmann::json to_json(const ThreshingOptions& o);
nlohmann::json to_json(const StackOptions& o);
nlohmann::json to_json(const SampleTestOptions& o);
// "key: help" lines for `ricecal sim --list`.
std::vector<std::string> describe_run_options();
std::vector<std::string> describe_bending_options();
std::vector<std::string> describe_threshing_options();
std::vector<std::string> describe_stack_options();
std::vector<std::string> describe_sample_options();

}  // namespace ricecal::sims
