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
  double density_scale = 1.0;    // mass scaling (quasi-static only): rho x this, gravity / this so weights stay true
  int threads = 1;               // OpenMP threads inside the run (results identical for any count)
  std::int64_t seed = 1;         // varies the run where it has random parts (placement jitter, fills)
  std::string csv_path;          // write the response curve here ("" = no file)
  std::string vtk_prefix;        // write VTK snapshots with this prefix ("" = none)
  int vtk_frames = 0;            // number of VTK snapshots over the run
  double max_bond_steps = 2e10;  // refuse runs costing more (bonds x steps; ~2 h at the engine's ~3e6 bond-steps/s)
  std::vector<Problem> validate(const std::string& path = "/run") const;
};

RunOptions run_options_from_json(const nlohmann::json& j, const std::string& path, RunOptions base = {});
nlohmann::json to_json(const RunOptions& o);
std::vector<std::string> describe_run_options();  // for `ricecal sim --list`

}  // namespace ricecal::sims
