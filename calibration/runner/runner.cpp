#include "calibration/runner/runner.hpp"

#include <chrono>
#include <cstdio>
#include <functional>
#include <map>
#include <memory>

namespace ricecal::calibration {

// Serial implementation with an in-memory store: the first version of the
// runner, to be replaced by the pool / MPI / persistent store.
struct Runner::Impl {
  RunnerOptions options;
  std::map<std::string, RunOutput> store;
  std::map<std::string, std::unique_ptr<Simulator>> simulators;
};

Runner::Runner(RunnerOptions options) : impl_(new Impl{std::move(options), {}, {}}) {}
Runner::~Runner() { delete impl_; }

std::vector<RunResult> Runner::run(std::span<const RunRequest> requests, const std::string& stage) {
  std::vector<RunResult> results;
  results.reserve(requests.size());
  for (std::size_t i = 0; i < requests.size(); ++i) {
    const RunRequest& rq = requests[i];
    const std::string spec = rq.simulator.dump();
    auto& sim = impl_->simulators[spec];
    if (!sim) sim = make_simulator(rq.simulator);
    RunResult r;
    r.key = std::to_string(
        std::hash<std::string>{}(sim->identity() + '\n' + rq.settings.dump() + '\n' + std::to_string(rq.seed)));
    if (auto it = impl_->store.find(r.key); it != impl_->store.end()) {
      r.output = it->second;
      r.from_store = true;
    } else {
      for (r.attempts = 1; r.attempts <= 2; ++r.attempts) {
        r.output = sim->run(rq.settings, rq.seed);
        if (r.output.ok) break;
      }
      if (r.attempts > 2) r.attempts = 2;
      impl_->store[r.key] = r.output;
    }
    if (impl_->options.progress)
      std::fprintf(stderr, "%s: run %zu/%zu %s\n", stage.c_str(), i + 1, requests.size(), rq.label.c_str());
    results.push_back(std::move(r));
  }
  return results;
}

}  // namespace ricecal::calibration
