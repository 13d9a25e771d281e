#pragma once
// SIGINT, SIGTERM and SIGUSR1 while a batch runs. The first asks the runner
// to stop: no new run starts, the runs in flight finish and are stored. The
// second kills the external programs in flight (their process groups) and
// ends the process by the signal's default action: every run reported
// finished is already durable in the store, so nothing finished is lost.
// SIGUSR1 is there for MPI mode: mpirun answers SIGINT by killing every rank,
// but forwards SIGUSR1 to them, so `kill -USR1 MPIRUN_PID` stops gracefully.
#include <sys/types.h>

namespace ricecal::calibration::detail {

// Installs the handlers for its lifetime (nested guards share one install)
// and clears an earlier stop request.
class InterruptGuard {
 public:
  InterruptGuard();
  ~InterruptGuard();
  InterruptGuard(const InterruptGuard&) = delete;
  InterruptGuard& operator=(const InterruptGuard&) = delete;
};

// True once one of the signals arrived under the guard.
bool stop_requested();

// The process groups of the external programs running now, which the second
// signal kills. Safe from any thread; the table is lock-free so that the
// signal handler may read it.
void add_process_group(pid_t pgid);
void remove_process_group(pid_t pgid);

}  // namespace ricecal::calibration::detail
