#pragma once
// Where the runner's runs execute: a pool of threads in this process, or the
// worker ranks of an MPI job. The runner's loop (store, progress, interrupt)
// is the same for both; only starting a run and collecting one differ.
#include "calibration/runner/detail/execute.hpp"

#include <chrono>
#include <cstddef>
#include <cstdint>
#include <memory>
#include <optional>

namespace ricecal::calibration {
class MpiSession;
}

namespace ricecal::calibration::detail {

struct Job {
  std::size_t id = 0;                    // the runner's index of the run
  const nlohmann::json* spec = nullptr;  // the simulator's spec (an MPI worker builds from it)
  const Simulator* simulator = nullptr;  // built from spec in this process (the pool runs it)
  const nlohmann::json* settings = nullptr;
  std::uint64_t seed = 0;
};

struct Finished {
  std::size_t id = 0;
  Execution execution;
};

class Dispatch {
 public:
  virtual ~Dispatch() = default;
  // Runs that may be in flight at once.
  virtual int capacity() const = 0;
  // Starts a run; only called with fewer than capacity() in flight. The
  // pointers in the job stay valid until its run is collected.
  virtual void start(const Job& job) = 0;
  // A finished run, or nothing when none finished within `wait`.
  virtual std::optional<Finished> collect(std::chrono::milliseconds wait) = 0;
};

// `threads` threads, each running one run at a time (the stop signals are
// blocked in them, so the runner's thread receives them).
std::unique_ptr<Dispatch> make_thread_pool(int threads);

// One run at a time on each worker rank of an active session (rank 0 only).
std::unique_ptr<Dispatch> make_mpi_dispatch(const MpiSession& session);

}  // namespace ricecal::calibration::detail
