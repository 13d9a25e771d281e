#pragma once
// The one interface between a calibration and the programs it calibrates
// (DESIGN.md §2): given fully resolved settings and a seed, return named
// responses. Everything above this line is simulator-agnostic.
//
// A simulator is described by a spec (JSON), so that any process (a pool
// thread, an MPI rank, a cluster array job) can build the same simulator:
//   {"test": "bending"}                                built-in virtual test of sims/
//   {"command": ["prog", "{input}", "{output}"], "timeout_s": 600}   external program
//   {"command": [...], "seed_dependent": true}       an external program whose responses
//                                                     follow the seed (default false)
#include <nlohmann/json.hpp>

#include <cstdint>
#include <functional>
#include <memory>
#include <string>

namespace ricecal::calibration {

// What one run produced. A failed run carries the reason and never a number.
struct RunOutput {
  bool ok = false;
  nlohmann::json responses = nlohmann::json::object();  // {"peak_force_N": 1.5, ...} when ok
  nlohmann::json detail = nlohmann::json::object();     // everything else the simulator returned (warnings, curves)
  std::string error;                                    // why it failed (when !ok)
  double seconds = 0;                                   // wall time of the run
};

class Simulator {
 public:
  virtual ~Simulator() = default;
  // Identity and version: part of the run store's key, so a new simulator
  // version never reuses an old result.
  virtual std::string identity() const = 0;
  // The settings a run starts from (every setting a factor may point at).
  virtual nlohmann::json default_settings() const = 0;
  // Runs once. Must be safe to call from several threads at once.
  virtual RunOutput run(const nlohmann::json& settings, std::uint64_t seed) const = 0;
  // The physical effects this simulator can switch on (`/effects/NAME/PARAMETER` in its
  // settings), each {"name", "description", "kind", "parameters": [{"name", "unit", "low",
  // "high", "absent", "help"}], "covariates", "tests"}: the candidates `ricecal diagnose`
  // tries. Default: none.
  virtual nlohmann::json effect_catalog() const { return nlohmann::json::array(); }
  // Whether a run at these (fully resolved) settings gives other responses for another seed
  // (a seeded fill, a placement jitter, scattered bond strengths): a measured condition then
  // runs with several seeds by default (condition_runs.hpp), and their scatter enters σ and
  // the comparison. Default false: a program that does not say so is treated as
  // deterministic and runs one seed per condition (an external program says so with its
  // spec's "seed_dependent").
  virtual bool seed_dependent(const nlohmann::json& settings) const {
    (void)settings;
    return false;
  }
};

// Builds the simulator a spec describes; throws calibration::Error naming
// `path` when the spec is malformed or names no simulator.
std::unique_ptr<Simulator> make_simulator(const nlohmann::json& spec, const std::string& path = "/simulator");

// What builds simulators from specs: make_simulator, or (tests, benchmarks) a
// function that knows extra in-process simulators and hands the rest on to
// make_simulator. The runner and the MPI workers of one study use the same one.
using SimulatorFactory = std::function<std::unique_ptr<Simulator>(const nlohmann::json& spec, const std::string& path)>;

}  // namespace ricecal::calibration
