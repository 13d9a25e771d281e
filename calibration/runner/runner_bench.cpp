// The runner's own cost per run, measured with a simulator that does
// nothing ({"test_simulator": "noop"}) on the settings of a real test (the
// bending test's defaults), so hashing and storing handle realistic text.
//   runner_bench [--runs N] [--jobs K] [--store FILE]
//   mpirun -n 2 runner_bench [--runs N]        (adds the MPI mode)
// Prints microseconds per run for each part and for whole batches.
#include "calibration/runner/mpi_session.hpp"
#include "calibration/runner/run_key.hpp"
#include "calibration/runner/run_store.hpp"
#include "calibration/runner/runner.hpp"
#include "calibration/runner/testing/test_simulators.hpp"

#include <chrono>
#include <cstdio>
#include <cstdlib>
#include <cstring>
#include <exception>
#include <string>

using namespace ricecal::calibration;
namespace fs = std::filesystem;
using Clock = std::chrono::steady_clock;

namespace {

double us_per(Clock::time_point t0, std::size_t n) {
  return std::chrono::duration<double, std::micro>(Clock::now() - t0).count() / static_cast<double>(n);
}

int bench(MpiSession& mpi, std::size_t runs, int jobs, fs::path store) {
  const nlohmann::json settings = make_simulator({{"test", "bending"}})->default_settings();
  const std::string canon = canonical_json(settings);
  std::vector<RunRequest> rq;
  for (std::size_t i = 0; i < runs; ++i) rq.push_back({{{"test_simulator", "noop"}}, settings, i, "run"});
  const fs::path dir = store.empty() ? testing::fresh_test_dir("bench") : fs::path();
  if (store.empty()) store = dir / "runs.sqlite";
  fs::remove(store);
  std::printf("runner_bench: %zu runs, settings %zu bytes of canonical JSON, store %s\n", runs, canon.size(),
              store.c_str());
  std::printf("%-58s %12s\n", "part", "us per run");

  auto t0 = Clock::now();
  std::size_t sink = 0;
  for (std::size_t i = 0; i < runs; ++i) sink += run_key("test/noop", canonical_json(settings), i).size();
  std::printf("%-58s %12.1f\n", "canonical settings + xxh3 key", us_per(t0, runs));
  {
    RunStore s(store.string() + ".parts");
    StoredRun r;
    r.simulator = "test/noop";
    r.settings = canon;
    r.output.ok = true;
    r.output.responses = {{"y", 0.0}};
    t0 = Clock::now();
    for (std::size_t i = 0; i < runs; ++i) {
      r.key = std::to_string(i);
      s.put(r);
    }
    std::printf("%-58s %12.1f\n", "store put (one durable transaction, synchronous=FULL)", us_per(t0, runs));
    t0 = Clock::now();
    for (std::size_t i = 0; i < runs; ++i) sink += s.find(std::to_string(i))->settings.size();
    std::printf("%-58s %12.1f\n", "store find", us_per(t0, runs));
  }
  fs::remove(store.string() + ".parts");

  RunnerOptions o;
  o.jobs = jobs;
  o.progress = false;
  o.mpi = false;
  o.factory = testing::make_test_simulator;
  {
    Runner r(o);
    t0 = Clock::now();
    r.run(rq, "bench");
    std::printf("%-58s %12.1f\n", ("batch, thread pool of " + std::to_string(jobs) + ", in-memory store").c_str(),
                us_per(t0, runs));
  }
  o.store = store;
  {
    Runner r(o);
    t0 = Clock::now();
    r.run(rq, "bench");
    std::printf("%-58s %12.1f\n", ("batch, thread pool of " + std::to_string(jobs) + ", store file").c_str(),
                us_per(t0, runs));
    t0 = Clock::now();
    r.run(rq, "bench");
    std::printf("%-58s %12.1f\n", "batch again, every run from the store", us_per(t0, runs));
  }
  if (mpi.active()) {
    fs::remove(store);
    o.mpi = true;
    Runner r(o);
    t0 = Clock::now();
    r.run(rq, "bench");
    std::printf("%-58s %12.1f\n",
                ("batch, MPI with " + std::to_string(mpi.workers()) + " worker rank(s), store file").c_str(),
                us_per(t0, runs));
    o.store.clear();
    Runner m(o);
    t0 = Clock::now();
    m.run(rq, "bench");
    std::printf("%-58s %12.1f\n",
                ("batch, MPI with " + std::to_string(mpi.workers()) + " worker rank(s), in-memory store").c_str(),
                us_per(t0, runs));
  }
  if (!dir.empty()) fs::remove_all(dir);
  return sink == 0 ? 1 : 0;
}

}  // namespace

int main(int argc, char** argv) {
  try {
    MpiSession mpi(argc, argv);
    if (mpi.is_worker()) {
      mpi.serve(testing::make_test_simulator);
      return 0;
    }
    std::size_t runs = 2000;
    int jobs = 2;
    fs::path store;
    for (int i = 1; i + 1 < argc; i += 2) {
      if (!std::strcmp(argv[i], "--runs"))
        runs = std::strtoull(argv[i + 1], nullptr, 10);
      else if (!std::strcmp(argv[i], "--jobs"))
        jobs = std::atoi(argv[i + 1]);
      else if (!std::strcmp(argv[i], "--store"))
        store = argv[i + 1];
      else {
        std::fprintf(stderr, "usage: runner_bench [--runs N] [--jobs K] [--store FILE]\n");
        return 2;
      }
    }
    return bench(mpi, runs, jobs, store);
  } catch (const std::exception& e) {
    std::fprintf(stderr, "runner_bench: %s\n", e.what());
    return 2;
  }
}
