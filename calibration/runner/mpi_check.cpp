// `mpirun -n 2 runner_mpi_check`: the same batch through the thread pool and
// through the MPI worker ranks must give bit-identical numbers (and every
// MPI run must have run on a worker, and be stored by rank 0). Exit 0 when
// they agree, 1 when not, 2 on an error.
#include "calibration/runner/mpi_session.hpp"
#include "calibration/runner/run_store.hpp"
#include "calibration/runner/runner.hpp"
#include "calibration/runner/testing/test_simulators.hpp"

#include <chrono>
#include <csignal>
#include <cstdio>
#include <exception>
#include <thread>

#include <unistd.h>

using namespace ricecal::calibration;
using nlohmann::json;

namespace {

std::string numbers(const std::vector<RunResult>& rs) {
  std::string s;
  for (const auto& r : rs)
    s += json_text(r.output.responses) + json_text(r.output.detail) + (r.output.ok ? "ok" : r.output.error) + "\n";
  return s;
}

int check(MpiSession& mpi) {
  if (!mpi.active()) {
    std::fprintf(stderr, "runner_mpi_check: needs at least 2 MPI ranks (mpirun -n 2)\n");
    return 2;
  }
  std::vector<RunRequest> rq;
  for (int i = 0; i < 24; ++i)
    rq.push_back({{{"test_simulator", "analytic"}},
                  {{"x", 0.037 * i}},
                  static_cast<std::uint64_t>(77 + i),
                  "run " + std::to_string(i)});
  rq.push_back({{{"test_simulator", "analytic"}}, {{"x", 0.5}, {"fail", true}}, 1, "failing"});
  rq.push_back({{{"test_simulator", "analytic"}}, {{"x", 0.5}, {"flaky", true}}, 2, "flaky"});

  RunnerOptions pool_options;
  pool_options.jobs = 2;
  pool_options.progress = false;
  pool_options.mpi = false;
  pool_options.factory = testing::make_test_simulator;
  Runner pool(pool_options);
  const auto a = pool.run(rq, "pool");

  const auto dir = testing::fresh_test_dir("mpi_check");
  RunnerOptions mpi_options = pool_options;
  mpi_options.mpi = true;
  mpi_options.store = dir / "runs.sqlite";
  const auto local_runs = testing::test_simulator_runs();
  std::vector<RunResult> b;
  {
    Runner ranks(mpi_options);
    b = ranks.run(rq, "mpi");
  }
  const bool all_remote = testing::test_simulator_runs() == local_runs;
  Runner again(mpi_options);
  const auto c = again.run(rq, "mpi again");
  std::size_t from_store = 0;
  for (const auto& r : c) from_store += r.from_store;
  std::filesystem::remove_all(dir);

  // A stop request on rank 0 (mpirun forwards SIGUSR1 to it): the runs in
  // flight on the workers finish and are stored, then Interrupted.
  std::vector<RunRequest> slow(rq.begin(), rq.begin() + 8);
  for (auto& r : slow) r.settings["sleep_ms"] = 150;
  const auto stop_dir = testing::fresh_test_dir("mpi_check_stop");
  mpi_options.store = stop_dir / "runs.sqlite";
  bool interrupted = false;
  std::size_t stored = 0;
  {
    Runner stopping(mpi_options);
    std::thread usr1([store = mpi_options.store] {
      // Once a run is stored (the handlers are installed): the next is in flight.
      for (;;) {
        std::this_thread::sleep_for(std::chrono::milliseconds(5));
        try {
          if (std::filesystem::exists(store) && RunStore(store).size() > 0) break;
        } catch (const std::exception&) {  // being created
        }
      }
      ::kill(::getpid(), SIGUSR1);
    });
    try {
      stopping.run(slow, "mpi stop");
    } catch (const Interrupted&) {
      interrupted = true;
    }
    usr1.join();
    stored = stopping.stored_runs();
  }
  Runner resume(mpi_options);
  const auto d = resume.run(slow, "mpi resume");
  std::size_t resumed_from_store = 0;
  for (const auto& r : d) resumed_from_store += r.from_store;
  std::vector<RunResult> slow_pool;
  {
    Runner p(pool_options);
    slow_pool = p.run(slow, "pool");
  }
  std::filesystem::remove_all(stop_dir);

  bool ok = true;
  auto expect = [&](bool cond, const char* what) {
    if (!cond) std::fprintf(stderr, "runner_mpi_check: FAILED: %s\n", what);
    ok = ok && cond;
  };
  expect(numbers(a) == numbers(b), "2 MPI ranks give the thread pool's numbers bit for bit");
  expect(all_remote, "every MPI run ran on a worker rank");
  expect(b[25].attempts == 2 && b[25].output.ok, "a failure on a worker is retried there");
  expect(!b[24].output.ok && b[24].output.error == a[24].output.error, "a failure comes back with its reason");
  expect(from_store == rq.size() && numbers(c) == numbers(b), "rank 0 stored every run");
  expect(interrupted && stored >= 1 && stored < slow.size(), "SIGUSR1 stops the batch after the runs in flight");
  expect(resumed_from_store == stored && numbers(d) == numbers(slow_pool),
         "the stopped batch resumes from the store and ends as the pool's");
  if (ok)
    std::printf("runner_mpi_check: %zu runs on %d ranks agree with the thread pool bit for bit\n", rq.size(),
                mpi.size());
  return ok ? 0 : 1;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    MpiSession mpi(argc, argv);
    if (mpi.is_worker()) {
      mpi.serve(testing::make_test_simulator);
      return 0;
    }
    return check(mpi);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "runner_mpi_check: %s\n", e.what());
    return 2;
  }
}
