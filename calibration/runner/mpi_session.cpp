// MPI mode, built when RICECAL_MPI is on (mpi_session_off.cpp otherwise).
// Messages are JSON text (MPI_CHAR), tagged:
//   rank 0 -> worker  kRun   {"id", "simulator", "settings", "seed"}
//   worker -> rank 0  kDone  {"id", "ok", "responses", "detail", "error", "seconds", "attempts", "retried_after"}
//   rank 0 -> worker  kStop  (empty): leave serve()
// Numbers travel as the same round-trip text the run store holds, so a run
// on a worker gives the same doubles as the same run in the thread pool.
#include "calibration/runner/mpi_session.hpp"

#include "calibration/error.hpp"
#include "calibration/runner/detail/dispatch.hpp"
#include "calibration/runner/run_store.hpp"

#include <mpi.h>

#include <algorithm>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <map>
#include <thread>
#include <vector>

namespace ricecal::calibration {
namespace {

constexpr int kRun = 1, kDone = 2, kStop = 3;
MpiSession* g_current = nullptr;

void check(int rc, const char* what) {
  if (rc == MPI_SUCCESS) return;
  char text[MPI_MAX_ERROR_STRING];
  int len = 0;
  MPI_Error_string(rc, text, &len);
  throw Error("runner.mpi.322", what, std::string(text, static_cast<std::size_t>(len)));
}

bool launched_by_mpi() {
  for (const char* v : {"OMPI_COMM_WORLD_SIZE", "PMI_SIZE", "PMIX_RANK", "PMI_RANK"})
    if (std::getenv(v)) return true;
  return false;
}

// Polls for a message: no sleep for the first ~100 probes, then sleeps of
// 1/16 of the time waited so far (20 µs to 5 ms). A reply is seen within
// ~6 % of a run's duration, and an idle rank costs next to no CPU.
class Backoff {
 public:
  void reset() { n_ = 0; }
  void pause() {
    if (n_++ == 0) start_ = std::chrono::steady_clock::now();
    if (n_ < 100) return;
    const auto waited = std::chrono::steady_clock::now() - start_;
    const auto sleep = std::clamp<std::chrono::steady_clock::duration>(waited / 16, std::chrono::microseconds(20),
                                                                       std::chrono::milliseconds(5));
    std::this_thread::sleep_for(sleep);
  }

 private:
  int n_ = 0;
  std::chrono::steady_clock::time_point start_;
};

std::string receive(int source, int tag, MPI_Status& st) {
  int count = 0;
  check(MPI_Get_count(&st, MPI_CHAR, &count), "MPI_Get_count");
  std::string text(static_cast<std::size_t>(count), '\0');
  check(MPI_Recv(text.data(), count, MPI_CHAR, source, tag, MPI_COMM_WORLD, MPI_STATUS_IGNORE), "MPI_Recv");
  return text;
}

void send(const std::string& text, int dest, int tag) {
  check(MPI_Send(text.data(), static_cast<int>(text.size()), MPI_CHAR, dest, tag, MPI_COMM_WORLD), "MPI_Send");
}

class MpiDispatch final : public detail::Dispatch {
 public:
  explicit MpiDispatch(int workers) : busy_(static_cast<std::size_t>(workers) + 1, false) { busy_[0] = true; }
  int capacity() const override { return static_cast<int>(busy_.size()) - 1; }

  void start(const detail::Job& job) override {
    std::size_t w = 1;
    while (w < busy_.size() && busy_[w]) ++w;
    if (w == busy_.size()) throw Error("runner.mpi.322", "dispatch", "no idle worker rank");
    nlohmann::json msg = {{"id", job.id}, {"simulator", *job.spec}, {"settings", *job.settings}, {"seed", job.seed}};
    send(json_text(msg), static_cast<int>(w), kRun);
    busy_[w] = true;
  }

  std::optional<detail::Finished> collect(std::chrono::milliseconds wait) override {
    const auto until = std::chrono::steady_clock::now() + wait;
    Backoff backoff;
    for (;;) {
      int flag = 0;
      MPI_Status st;
      check(MPI_Iprobe(MPI_ANY_SOURCE, kDone, MPI_COMM_WORLD, &flag, &st), "MPI_Iprobe");
      if (flag) {
        const nlohmann::json m = nlohmann::json::parse(receive(st.MPI_SOURCE, kDone, st));
        busy_[static_cast<std::size_t>(st.MPI_SOURCE)] = false;
        detail::Finished f;
        f.id = m.at("id").get<std::size_t>();
        f.execution.output.ok = m.at("ok").get<bool>();
        f.execution.output.responses = m.at("responses");
        f.execution.output.detail = m.at("detail");
        f.execution.output.error = m.at("error").get<std::string>();
        f.execution.output.seconds = m.at("seconds").get<double>();
        f.execution.attempts = m.at("attempts").get<int>();
        f.execution.retried_after = m.at("retried_after").get<std::string>();
        return f;
      }
      if (std::chrono::steady_clock::now() >= until) return std::nullopt;
      backoff.pause();
    }
  }

 private:
  std::vector<bool> busy_;  // per rank; rank 0 never runs
};

}  // namespace

MpiSession::MpiSession(int& argc, char**& argv) {
  if (!launched_by_mpi()) return;
  int provided = 0;
  check(MPI_Init_thread(&argc, &argv, MPI_THREAD_SERIALIZED, &provided), "MPI_Init_thread");
  started_ = true;
  MPI_Comm_rank(MPI_COMM_WORLD, &rank_);
  MPI_Comm_size(MPI_COMM_WORLD, &size_);
  g_current = this;
}

MpiSession::~MpiSession() {
  if (!started_) return;
  if (g_current == this) g_current = nullptr;
  if (rank_ == 0)
    for (int w = 1; w < size_; ++w) MPI_Send(nullptr, 0, MPI_CHAR, w, kStop, MPI_COMM_WORLD);
  MPI_Finalize();
}

MpiSession* MpiSession::current() { return g_current; }
bool MpiSession::built_with_mpi() { return true; }

void MpiSession::serve(const SimulatorFactory& factory) {
  if (!is_worker()) return;
  // mpirun forwards SIGUSR1 to every rank: rank 0 takes it as "stop after the
  // runs in flight"; a worker finishes its run and lets rank 0 decide.
  std::signal(SIGUSR1, SIG_IGN);
  std::map<std::string, std::unique_ptr<Simulator>> simulators;
  Backoff backoff;
  for (;;) {
    int flag = 0;
    MPI_Status st;
    check(MPI_Iprobe(0, MPI_ANY_TAG, MPI_COMM_WORLD, &flag, &st), "MPI_Iprobe");
    if (!flag) {
      backoff.pause();
      continue;
    }
    backoff.reset();
    const std::string text = receive(0, st.MPI_TAG, st);
    if (st.MPI_TAG == kStop) return;
    const nlohmann::json m = nlohmann::json::parse(text);
    detail::Execution ex;
    try {
      auto& sim = simulators[json_text(m.at("simulator"))];
      if (!sim) sim = factory(m.at("simulator"), "/simulator");
      ex = detail::execute_run(*sim, m.at("settings"), m.at("seed").get<std::uint64_t>());
    } catch (const std::exception& e) {
      ex.attempts = 1;
      ex.output.error = "rank " + std::to_string(rank_) + " could not build the simulator: " + e.what();
    }
    const nlohmann::json reply = {{"id", m.at("id")},
                                  {"ok", ex.output.ok},
                                  {"responses", ex.output.responses},
                                  {"detail", ex.output.detail},
                                  {"error", ex.output.error},
                                  {"seconds", ex.output.seconds},
                                  {"attempts", ex.attempts},
                                  {"retried_after", ex.retried_after}};
    send(json_text(reply), 0, kDone);
  }
}

std::unique_ptr<detail::Dispatch> detail::make_mpi_dispatch(const MpiSession& session) {
  return std::make_unique<MpiDispatch>(session.workers());
}

}  // namespace ricecal::calibration
