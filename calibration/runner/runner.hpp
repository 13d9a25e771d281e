#pragma once
// Runs batches of simulations for a study: K concurrent single-threaded runs
// (or MPI ranks), every finished run kept in a store keyed by the content
// that determines it (simulator identity, resolved settings, seed), so an
// interrupted study resumes without rerunning anything and a repeated one is free.
#include "calibration/runner/simulator.hpp"
// Errors (calibration::Error): runner.settings.311 a NaN or infinite number in
// a request's settings; runner.store.3xx from the run store (run_store.hpp);
// and whatever the factory throws for a malformed simulator spec.

#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <span>
#include <stdexcept>
#include <string>
#include <vector>

namespace ricecal::calibration {

struct RunRequest {
  nlohmann::json simulator;  // the simulator's spec (see simulator.hpp)
  nlohmann::json settings;   // fully resolved settings of this run
  std::uint64_t seed = 0;
  std::string label;  // for progress and failure messages, e.g. "surface run 7 (bending)"
};

struct RunResult {
  RunOutput output;
  std::string key;            // the store key (content hash)
  bool from_store = false;    // finished in an earlier invocation
  int attempts = 0;           // runs executed now (0 when from the store, or when an identical
                              // request earlier in the batch ran; a failure is retried once)
  std::string retried_after;  // why the first attempt failed, when the run took two
};

struct RunnerOptions {
  int jobs = 0;                    // concurrent runs; 0 = the number of cores
  std::filesystem::path store;     // run store file (SQLite); empty = keep results in memory only
  bool progress = true;            // progress lines (a bar with an ETA on a terminal)
  bool retry_failed = false;       // run again the runs the store holds as failed (else their
                                   // stored failure is the result, like any finished run)
  bool mpi = true;                 // send runs to the worker ranks of an active MpiSession
  SimulatorFactory factory;        // builds simulators from specs; empty = make_simulator
  std::filesystem::path work_dir;  // per-run folders of external programs; empty = run-tmp/
                                   // beside the store (the system temp folder without a store)
};

class Runner {
 public:
  explicit Runner(RunnerOptions options);
  ~Runner();
  Runner(const Runner&) = delete;
  Runner& operator=(const Runner&) = delete;

  // Runs every request (results in request order, whatever order the runs
  // finish in). Requests already in the store are not run again; identical
  // requests in one batch run once. Each finished run is stored (one
  // transaction) before it is reported. After SIGINT, SIGTERM or SIGUSR1 no
  // new run starts, the runs in flight finish and are stored, then
  // `Interrupted` is thrown; a second signal ends the process at once.
  std::vector<RunResult> run(std::span<const RunRequest> requests, const std::string& stage);

  // Runs held by the store (finished in this or an earlier invocation).
  std::size_t stored_runs() const;

 private:
  struct Impl;
  Impl* impl_;
};

// Thrown by Runner::run after an interrupt, once finished runs are stored.
struct Interrupted : std::runtime_error {
  Interrupted() : std::runtime_error("interrupted: finished runs are stored; run the study again to resume") {}
};

}  // namespace ricecal::calibration
