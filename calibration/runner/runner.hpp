#pragma once
// Runs batches of simulations for a study: K concurrent single-threaded runs
// (or MPI ranks), every finished run kept in a store keyed by the content
// that determines it (simulator identity, resolved settings, seed), so an
// interrupted study resumes without rerunning anything and a repeated one is free.
#include "calibration/runner/simulator.hpp"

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
  std::string key;          // the store key (content hash)
  bool from_store = false;  // finished in an earlier invocation
  int attempts = 0;         // runs executed now (0 when from the store; a failure is retried once)
};

struct RunnerOptions {
  int jobs = 0;                 // concurrent runs; 0 = the number of cores
  std::filesystem::path store;  // run store file; empty = keep results in memory only
  bool progress = true;         // progress lines (a bar with an ETA on a terminal)
};

class Runner {
 public:
  explicit Runner(RunnerOptions options);
  ~Runner();
  Runner(const Runner&) = delete;
  Runner& operator=(const Runner&) = delete;

  // Runs every request (results in request order). Requests already in the
  // store are not run again. After SIGINT the runs in flight finish and are
  // stored, then `Interrupted` is thrown.
  std::vector<RunResult> run(std::span<const RunRequest> requests, const std::string& stage);

 private:
  struct Impl;
  Impl* impl_;
};

// Thrown by Runner::run after an interrupt, once finished runs are stored.
struct Interrupted : std::runtime_error {
  Interrupted() : std::runtime_error("interrupted: finished runs are stored; run the study again to resume") {}
};

}  // namespace ricecal::calibration
