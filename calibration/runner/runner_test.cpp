#include <catch2/catch.hpp>

#include "calibration/error.hpp"
#include "calibration/runner/run_store.hpp"
#include "calibration/runner/runner.hpp"
#include "calibration/runner/testing/test_simulators.hpp"

#include <sys/wait.h>
#include <unistd.h>

#include <chrono>
#include <csignal>
#include <limits>
#include <thread>

using namespace ricecal::calibration;
namespace fs = std::filesystem;
using nlohmann::json;

namespace {

const json kAnalytic = {{"test_simulator", "analytic"}};

// n runs of the analytic simulator; later ones sleep less, so with several
// jobs they finish before earlier ones.
std::vector<RunRequest> batch(int n, double sleep_ms = 0, json extra = json::object()) {
  std::vector<RunRequest> rq;
  for (int i = 0; i < n; ++i) {
    json s = {{"x", 0.05 * i}};
    if (sleep_ms > 0) s["sleep_ms"] = sleep_ms * (n - i) / n;
    s.update(extra);
    rq.push_back({kAnalytic, s, static_cast<std::uint64_t>(1000 + i), "run " + std::to_string(i)});
  }
  return rq;
}

RunnerOptions options(int jobs, const fs::path& store = {}) {
  RunnerOptions o;
  o.jobs = jobs;
  o.store = store;
  o.progress = false;
  o.factory = testing::make_test_simulator;
  return o;
}

// The numbers of a batch as text: equal text means equal doubles, bit for bit.
std::string numbers(const std::vector<RunResult>& rs) {
  std::string s;
  for (const auto& r : rs) s += json_text(r.output.responses) + json_text(r.output.detail) + r.output.error + "\n";
  return s;
}

int count_from_store(const std::vector<RunResult>& rs) {
  int n = 0;
  for (const auto& r : rs) n += r.from_store;
  return n;
}

}  // namespace

TEST_CASE("results come back in request order and do not depend on the number of jobs", "[calibration][runner]") {
  const auto rq = batch(12, 20);
  Runner one(options(1)), four(options(4));
  const auto a = one.run(rq, "screening");
  const auto b = four.run(rq, "screening");
  REQUIRE(a.size() == 12);
  for (std::size_t i = 0; i < a.size(); ++i) {
    CHECK(a[i].output.ok);
    CHECK(a[i].attempts == 1);
    const double x = 0.05 * static_cast<double>(i);
    CHECK(a[i].output.responses["y"].get<double>() == Approx((x - 0.3) * (x - 0.3)).margin(0.011));
    CHECK(a[i].key == b[i].key);
  }
  CHECK(numbers(a) == numbers(b));
}

TEST_CASE("a finished batch costs nothing the second time, in this process or another", "[calibration][runner]") {
  const auto dir = testing::fresh_test_dir("runner_again");
  const auto rq = batch(6);
  std::string first;
  {
    Runner r(options(2, dir / "runs.sqlite"));
    const auto a = r.run(rq, "screening");
    CHECK(count_from_store(a) == 0);
    first = numbers(a);
    const auto before = testing::test_simulator_runs();
    const auto b = r.run(rq, "screening");
    CHECK(testing::test_simulator_runs() == before);
    CHECK(count_from_store(b) == 6);
    CHECK(numbers(b) == first);
  }
  Runner again(options(2, dir / "runs.sqlite"));
  const auto before = testing::test_simulator_runs();
  const auto c = again.run(rq, "screening");
  CHECK(testing::test_simulator_runs() == before);
  CHECK(count_from_store(c) == 6);
  for (const auto& r : c) CHECK(r.attempts == 0);
  CHECK(numbers(c) == first);
  CHECK(again.stored_runs() == 6);
  fs::remove_all(dir);
}

TEST_CASE("identical requests in one batch run once and share the result", "[calibration][runner]") {
  auto rq = batch(3);
  rq.push_back(rq[1]);
  rq.back().label = "the same as run 1";
  Runner r(options(2));
  const auto before = testing::test_simulator_runs();
  const auto res = r.run(rq, "verification");
  CHECK(testing::test_simulator_runs() - before == 3);
  CHECK(res[3].key == res[1].key);
  CHECK(res[3].output.responses == res[1].output.responses);
  CHECK(res[3].attempts == 0);
}

TEST_CASE("a failed run is retried once, stored as failed with its reason, and not run again",
          "[calibration][runner]") {
  const auto dir = testing::fresh_test_dir("runner_failed");
  std::vector<RunRequest> rq = {{kAnalytic, {{"x", 0.1}, {"fail", true}}, 1, "failing"},
                                {kAnalytic, {{"x", 0.2}, {"flaky", true}}, 2, "flaky"},
                                {kAnalytic, {{"x", 0.3}, {"nan", true}}, 3, "nan"},
                                {kAnalytic, {{"x", 0.4}, {"throw", true}}, 4, "throwing"}};
  {
    Runner r(options(2, dir / "runs.sqlite"));
    const auto before = testing::test_simulator_runs();
    const auto res = r.run(rq, "screening");
    CHECK(testing::test_simulator_runs() - before == 8);
    CHECK_FALSE(res[0].output.ok);
    CHECK(res[0].attempts == 2);
    CHECK(res[0].output.error == "analytic simulator asked to fail (twice)");
    CHECK(res[0].output.responses.empty());
    CHECK(res[1].output.ok);  // the second attempt worked
    CHECK(res[1].attempts == 2);
    CHECK(res[1].retried_after == "flaky first attempt");
    CHECK_FALSE(res[2].output.ok);  // a NaN response is a failure, never a number
    CHECK(res[2].output.error == "response \"y\" is NaN, not a number (twice)");
    CHECK_FALSE(res[3].output.ok);
    CHECK(res[3].output.error.find("the simulator threw: analytic simulator asked to throw") == 0);
  }
  Runner again(options(2, dir / "runs.sqlite"));
  auto before = testing::test_simulator_runs();
  const auto res = again.run(rq, "screening");
  CHECK(testing::test_simulator_runs() == before);
  CHECK(res[0].from_store);
  CHECK_FALSE(res[0].output.ok);
  CHECK(res[0].output.error == "analytic simulator asked to fail (twice)");
  CHECK(res[1].retried_after == "flaky first attempt");

  auto o = options(2, dir / "runs.sqlite");
  o.retry_failed = true;
  Runner retry(o);
  before = testing::test_simulator_runs();
  const auto res2 = retry.run(rq, "screening");
  CHECK(testing::test_simulator_runs() - before == 6);  // three failed runs, twice each
  CHECK_FALSE(res2[0].from_store);
  CHECK(res2[1].from_store);
  fs::remove_all(dir);
}

TEST_CASE("a NaN in a request's settings is an error naming the run and the setting", "[calibration][runner]") {
  std::vector<RunRequest> rq = {{kAnalytic, {{"x", std::numeric_limits<double>::quiet_NaN()}}, 1, "surface run 4"}};
  Runner r(options(1));
  try {
    r.run(rq, "surface");
    FAIL("no error");
  } catch (const Error& e) {
    CHECK(e.id() == "runner.settings.311");
    CHECK(e.location() == "surface run 4 /settings/x");
  }
}

TEST_CASE("after SIGINT the runs in flight finish and are stored, then Interrupted, and a rerun resumes",
          "[calibration][runner]") {
  const auto dir = testing::fresh_test_dir("runner_sigint");
  const auto rq = batch(10, 0, {{"sleep_ms", 150}});
  const auto started = testing::test_simulator_runs();
  std::uint64_t ran = 0;
  {
    Runner r(options(2, dir / "runs.sqlite"));
    std::thread ctrl_c([started] {
      // Once the first runs are under way (the handlers are installed), and
      // typically while the second pair is in flight.
      while (testing::test_simulator_runs() == started) std::this_thread::sleep_for(std::chrono::milliseconds(1));
      std::this_thread::sleep_for(std::chrono::milliseconds(220));
      ::kill(::getpid(), SIGINT);
    });
    CHECK_THROWS_AS(r.run(rq, "screening"), Interrupted);
    ctrl_c.join();
    // Every run that started finished and was stored; nothing else started
    // (typically 4: the first pair, and the pair in flight at the signal).
    ran = testing::test_simulator_runs() - started;
    CHECK(ran >= 2);
    CHECK(ran < 10);
    CHECK(r.stored_runs() == ran);
  }
  Runner resume(options(2, dir / "runs.sqlite"));
  const auto before = testing::test_simulator_runs();
  const auto res = resume.run(rq, "screening");
  CHECK(count_from_store(res) == static_cast<int>(ran));
  CHECK(testing::test_simulator_runs() - before == 10 - ran);
  Runner fresh(options(2));
  CHECK(numbers(res) == numbers(fresh.run(rq, "screening")));
  fs::remove_all(dir);
}

TEST_CASE("a batch killed with SIGKILL resumes without rerunning a finished run and ends as an uninterrupted one",
          "[calibration][runner]") {
  const auto dir = testing::fresh_test_dir("runner_sigkill");
  const auto store = dir / "runs.sqlite";
  const auto rq = batch(30, 0, {{"sleep_ms", 40}});
  const pid_t child = ::fork();
  REQUIRE(child >= 0);
  if (child == 0) {
    try {
      Runner r(options(2, store));
      r.run(rq, "screening");
    } catch (...) {
    }
    ::_exit(0);
  }
  // Kill it once a third of the runs are stored.
  std::size_t seen = 0;
  for (int i = 0; i < 400 && seen < 10; ++i) {
    std::this_thread::sleep_for(std::chrono::milliseconds(10));
    if (fs::exists(store)) {
      try {
        seen = RunStore(store, 1000).size();
      } catch (const Error&) {  // the child may be creating the file
      }
    }
  }
  ::kill(child, SIGKILL);
  int status = 0;
  ::waitpid(child, &status, 0);
  REQUIRE(WIFSIGNALED(status));
  const std::size_t finished = RunStore(store).size();
  INFO("runs stored when killed: " << finished);
  REQUIRE(finished >= 10);
  REQUIRE(finished < 30);

  Runner resume(options(2, store));
  const auto before = testing::test_simulator_runs();
  const auto res = resume.run(rq, "screening");
  CHECK(count_from_store(res) == static_cast<int>(finished));
  CHECK(testing::test_simulator_runs() - before == 30 - finished);
  Runner uninterrupted(options(2, dir / "other.sqlite"));
  CHECK(numbers(res) == numbers(uninterrupted.run(rq, "screening")));
  fs::remove_all(dir);
}
