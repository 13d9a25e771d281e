#pragma once
// One run as the pool threads and the MPI workers execute it: the
// simulator's run, its responses checked (a failed run never carries a
// number), and a failure retried once.
#include "calibration/runner/simulator.hpp"

#include <cstdint>
#include <string>

namespace ricecal::calibration::detail {

struct Execution {
  RunOutput output;
  int attempts = 0;
  std::string retried_after;  // why the first attempt failed, when there were two
};

// Runs once, and again when that fails (not when `retry` is false, as after
// a stop request: then the failure may have been caused by the interrupt).
// An exception from the simulator is a failed run with its message.
Execution execute_run(const Simulator& sim, const nlohmann::json& settings, std::uint64_t seed, bool retry = true);

// Empty when `responses` is an object of at least one finite number; else why
// not, naming the response ("response \"y\" is a string, not a number").
std::string response_problem(const nlohmann::json& responses);

}  // namespace ricecal::calibration::detail
