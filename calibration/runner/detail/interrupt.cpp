#include "calibration/runner/detail/interrupt.hpp"

#include <csignal>
#include <mutex>

#include <atomic>

namespace ricecal::calibration::detail {
namespace {

// Only lock-free atomics may be touched by a signal handler.
static_assert(std::atomic<int>::is_always_lock_free);
static_assert(std::atomic<pid_t>::is_always_lock_free);

constexpr int kGroups = 256;
std::atomic<pid_t> g_groups[kGroups];
std::atomic<int> g_signals{0};

std::mutex g_install_mutex;
int g_depth = 0;
struct sigaction g_old_int, g_old_term, g_old_usr1;

extern "C" void on_signal(int sig) {
  if (g_signals.fetch_add(1) == 0) return;  // first: stop after the runs in flight
  for (auto& g : g_groups) {
    const pid_t p = g.load();
    if (p > 0) ::kill(-p, SIGKILL);
  }
  struct sigaction dfl {};
  dfl.sa_handler = SIG_DFL;
  sigemptyset(&dfl.sa_mask);
  ::sigaction(sig, &dfl, nullptr);
  ::raise(sig);  // delivered when the handler returns: the default action ends the process
}

}  // namespace

InterruptGuard::InterruptGuard() {
  std::lock_guard lock(g_install_mutex);
  if (g_depth++ > 0) return;
  g_signals = 0;
  struct sigaction sa {};
  sa.sa_handler = on_signal;
  sigemptyset(&sa.sa_mask);
  sa.sa_flags = SA_RESTART;
  ::sigaction(SIGINT, &sa, &g_old_int);
  ::sigaction(SIGTERM, &sa, &g_old_term);
  ::sigaction(SIGUSR1, &sa, &g_old_usr1);
}

InterruptGuard::~InterruptGuard() {
  std::lock_guard lock(g_install_mutex);
  if (--g_depth > 0) return;
  ::sigaction(SIGINT, &g_old_int, nullptr);
  ::sigaction(SIGTERM, &g_old_term, nullptr);
  ::sigaction(SIGUSR1, &g_old_usr1, nullptr);
}

bool stop_requested() { return g_signals.load() > 0; }

void add_process_group(pid_t pgid) {
  for (auto& g : g_groups) {
    pid_t expected = 0;
    if (g.compare_exchange_strong(expected, pgid)) return;
  }
  // More than kGroups programs at once: this one is not killed by a second
  // signal, but still by its timeout.
}

void remove_process_group(pid_t pgid) {
  for (auto& g : g_groups) {
    pid_t expected = pgid;
    if (g.compare_exchange_strong(expected, 0)) return;
  }
}

}  // namespace ricecal::calibration::detail
