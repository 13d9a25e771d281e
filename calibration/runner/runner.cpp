#include "calibration/runner/runner.hpp"

#include "calibration/error.hpp"
#include "calibration/runner/command_simulator.hpp"
#include "calibration/runner/detail/dispatch.hpp"
#include "calibration/runner/detail/interrupt.hpp"
#include "calibration/runner/mpi_session.hpp"
#include "calibration/runner/progress.hpp"
#include "calibration/runner/run_key.hpp"
#include "calibration/runner/run_store.hpp"

#include <chrono>
#include <map>
#include <memory>
#include <thread>

namespace ricecal::calibration {
namespace {

namespace fs = std::filesystem;
constexpr std::chrono::milliseconds kPoll{100};  // how often the loop looks at signals and redraws

// What a result looks like after the store's text, so that a run executed
// now, on another rank or in an earlier invocation compares equal.
RunOutput round_trip(const RunOutput& o) {
  RunOutput r = o;
  r.responses = nlohmann::json::parse(json_text(o.responses));
  r.detail = nlohmann::json::parse(json_text(o.detail));
  return r;
}

}  // namespace

struct Runner::Impl {
  RunnerOptions options;
  RunStore store;
  fs::path work_dir;
  std::map<std::string, std::unique_ptr<Simulator>> simulators;  // by spec text
  std::unique_ptr<detail::Dispatch> pool;

  explicit Impl(RunnerOptions o) : options(std::move(o)), store(options.store) {
    if (!options.factory) options.factory = make_simulator;
    if (!options.work_dir.empty())
      work_dir = fs::absolute(options.work_dir);
    else if (!options.store.empty())
      work_dir = fs::absolute(options.store).parent_path() / "run-tmp";
  }

  // The spec as runs use it: external programs get their per-run folders
  // beside the store unless the spec says where.
  nlohmann::json prepared(const nlohmann::json& spec) const {
    if (!is_command_spec(spec) || spec.contains("work_dir") || work_dir.empty()) return spec;
    nlohmann::json s = spec;
    s["work_dir"] = work_dir.string();
    return s;
  }

  const Simulator& simulator(const nlohmann::json& spec) {
    auto& sim = simulators[json_text(spec)];
    if (!sim) sim = options.factory(spec, "/simulator");
    return *sim;
  }

  detail::Dispatch& thread_pool() {
    if (!pool) {
      int jobs = options.jobs > 0 ? options.jobs : static_cast<int>(std::thread::hardware_concurrency());
      pool = detail::make_thread_pool(std::max(1, jobs));
    }
    return *pool;
  }
};

Runner::Runner(RunnerOptions options) : impl_(new Impl(std::move(options))) {}
Runner::~Runner() { delete impl_; }

std::size_t Runner::stored_runs() const { return impl_->store.size(); }

std::vector<RunResult> Runner::run(std::span<const RunRequest> requests, const std::string& stage) {
  Impl& m = *impl_;
  const std::size_t n = requests.size();
  std::vector<RunResult> results(n);
  std::vector<nlohmann::json> specs(n);
  std::vector<const Simulator*> sims(n);
  std::vector<StoredRun> records(n);
  std::vector<std::size_t> first(n);  // the first request with the same key
  std::map<std::string, std::size_t> by_key;
  std::vector<std::size_t> to_run;
  std::size_t cached = 0, cached_failed = 0;

  for (std::size_t i = 0; i < n; ++i) {
    const RunRequest& rq = requests[i];
    specs[i] = m.prepared(rq.simulator);
    sims[i] = &m.simulator(specs[i]);
    StoredRun& r = records[i];
    r.simulator = sims[i]->identity();
    r.settings = canonical_json(rq.settings, (rq.label.empty() ? "run " + std::to_string(i) : rq.label) + " /settings");
    r.seed = rq.seed;
    r.key = run_key(r.simulator, r.settings, r.seed);
    r.stage = stage;
    r.label = rq.label;
    results[i].key = r.key;
    const auto [it, is_new] = by_key.emplace(r.key, i);
    first[i] = it->second;
    if (!is_new) continue;
    const std::optional<StoredRun> s = m.store.find(r.key);
    if (s && (s->simulator != r.simulator || s->settings != r.settings || s->seed != r.seed))
      throw Error("runner.store.305", m.store.file().string(),
                  "the stored run " + r.key + " has other inputs than " + rq.label +
                      " with the same key; the store is damaged: move it aside");
    if (s && (s->output.ok || !m.options.retry_failed)) {
      results[i].output = s->output;
      results[i].from_store = true;
      results[i].retried_after = s->retried_after;
    } else {
      to_run.push_back(i);
    }
  }
  for (const auto& [key, i] : by_key)
    if (results[i].from_store) {
      ++cached;
      if (!results[i].output.ok) ++cached_failed;
    }

  // Progress counts distinct runs (identical requests run once).
  Progress progress(m.options.progress, stage, by_key.size());
  progress.begin(cached, cached_failed);
  bool stopping = false;
  if (!to_run.empty()) {
    detail::InterruptGuard guard;
    MpiSession* mpi = MpiSession::current();
    std::unique_ptr<detail::Dispatch> ranks;
    if (m.options.mpi && mpi && mpi->active() && !mpi->is_worker()) ranks = detail::make_mpi_dispatch(*mpi);
    detail::Dispatch& d = ranks ? *ranks : m.thread_pool();
    std::size_t next = 0, in_flight = 0;
    auto fill = [&] {
      while (!stopping && in_flight < static_cast<std::size_t>(d.capacity()) && next < to_run.size()) {
        const std::size_t i = to_run[next++];
        d.start({i, &specs[i], sims[i], &requests[i].settings, requests[i].seed});
        ++in_flight;
      }
    };
    try {
      fill();
      while (in_flight > 0) {
        std::optional<detail::Finished> f = d.collect(kPoll);
        if (detail::stop_requested()) stopping = true;
        if (!f) {
          progress.tick();
          continue;
        }
        --in_flight;
        fill();  // the next run starts while this one is stored
        const std::size_t i = f->id;
        const detail::Execution& ex = f->execution;
        // A run that fails after a stop request may have failed because of
        // it (a terminal's Ctrl-C, a scheduler's SIGTERM to the whole job):
        // it is not stored, so the next invocation runs it again.
        if (!ex.output.ok && stopping) continue;
        StoredRun& r = records[i];
        r.output = ex.output;
        r.attempts = ex.attempts;
        r.retried_after = ex.retried_after;
        m.store.put(r);
        results[i].output = round_trip(ex.output);
        results[i].attempts = ex.attempts;
        results[i].retried_after = ex.retried_after;
        progress.finished(!ex.output.ok, requests[i].label, ex.output.error);
      }
    } catch (...) {
      // Collect what is in flight, so no result of this batch reaches the
      // next one (the pool and the ranks outlive this call).
      try {
        while (in_flight > 0)
          if (d.collect(kPoll)) --in_flight;
      } catch (...) {
      }
      progress.end(true);
      throw;
    }
  }
  progress.end(stopping);
  if (stopping) throw Interrupted();
  for (std::size_t i = 0; i < n; ++i)
    if (first[i] != i) {
      results[i].output = results[first[i]].output;
      results[i].from_store = results[first[i]].from_store;
      results[i].retried_after = results[first[i]].retried_after;
    }
  return results;
}

}  // namespace ricecal::calibration
