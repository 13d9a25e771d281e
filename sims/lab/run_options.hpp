#pragma once
// Numerics shared by every virtual test (the settings block "run"). Any
// quasi-static acceleration is explicit here and reported with the run's
// quasi-static indicators; the defaults of each test's acceleration come from
// data/article_defaults.json ("acceleration").
#include "sims/error.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <string>
#include <vector>

namespace ricecal::sims {

struct RunOptions {
  double time_step_s = 0;             // explicit step; 0 = time_step_fraction x the stable step
  double time_step_fraction = 0.5;    // used when time_step_s = 0, in (0, 1]
  std::string damping = "none";       // "none" or "local" (PFC non-viscous; quasi-static tests only)
  std::string rolling_model = "cdt";  // rolling resistance: "cdt" (EDEM's standard, constant torque) or "epsd"
  double local_damping = 0.7;         // alpha of local damping, in [0, 1)
  double epsd_viscous_damping = 0.0;  // eta_r of the epsd rolling dashpot, in [0, 1]
  // Contact law and its limits (core::SimulationOptions; the defaults are core's, core/README.md).
  std::string contact_model = "hertz_mindlin";  // "hertz_mindlin" (EDEM/LIGGGHTS Hertz-Mindlin) or "hooke"
  double hooke_characteristic_speed_m_s = 0;    // hooke stiffness speed; 0 = the impact speed in use
  bool total_tangential_limit = true;           // Coulomb limit on spring + dashpot (false: spring alone, LIGGGHTS)
  bool clip_tensile_normal = true;              // the damped normal force is never tensile
  double max_rayleigh_fraction = 0.4;           // stable contact step = this x the Rayleigh time
  double steps_per_contact = 100;               // the automatic step resolves an impact in this many steps
  double impact_speed_m_s = 0;                  // largest expected impact speed; 0 = from the scene
  double density_scale = 1.0;    // mass scaling (quasi-static only): rho x this, gravity / this so weights stay true
  int threads = 1;               // OpenMP threads inside the run (results identical for any count)
  std::int64_t seed = 1;         // varies the run where it has random parts (placement jitter, fills)
  std::string csv_path;          // write the response curve here ("" = no file)
  std::string vtk_prefix;        // write VTK snapshots with this prefix ("" = none)
  int vtk_frames = 0;            // number of VTK snapshots over the run
  double max_bond_steps = 2e10;  // refuse runs costing more (bonds x steps; ~2 h at the engine's ~3e6 bond-steps/s)
  double max_elements = 1e7;     // refuse scenes of more spheres + bonds, counted from the settings before building
  std::vector<Problem> validate(const std::string& path = "/run") const;
};

RunOptions run_options_from_json(const nlohmann::json& j, const std::string& path, RunOptions base = {});
nlohmann::json to_json(const RunOptions& o);
std::vector<std::string> describe_run_options();  // for `ricecal sim --list`

}  // namespace ricecal::sims
