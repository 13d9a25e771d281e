#include "calibration/runner/detail/child_process.hpp"

#include "calibration/runner/detail/interrupt.hpp"

#include <fcntl.h>
#include <linux/close_range.h>
#include <poll.h>
#include <sys/prctl.h>
#include <sys/syscall.h>
#include <sys/wait.h>
#include <unistd.h>

#include <cerrno>
#include <chrono>
#include <csignal>
#include <cstdlib>
#include <cstring>
#include <thread>

namespace ricecal::calibration::detail {
namespace {

using Clock = std::chrono::steady_clock;

bool is_executable_file(const std::string& path) {
  std::error_code ec;
  return std::filesystem::is_regular_file(path, ec) && ::access(path.c_str(), X_OK) == 0;
}

// Waits until the child has ended, leaving it a zombie (so its pid, which is
// also its group's id, cannot be reused before the group is killed).
// Returns false when the deadline passed first.
bool wait_for_end(pid_t pid, Clock::time_point deadline) {
  const int pidfd = static_cast<int>(::syscall(SYS_pidfd_open, pid, 0));
  for (;;) {
    siginfo_t info{};
    if (::waitid(P_PID, static_cast<id_t>(pid), &info, WEXITED | WNOHANG | WNOWAIT) == 0 && info.si_pid == pid) {
      if (pidfd >= 0) ::close(pidfd);
      return true;
    }
    const auto left = std::chrono::duration_cast<std::chrono::milliseconds>(deadline - Clock::now()).count();
    if (left <= 0) {
      if (pidfd >= 0) ::close(pidfd);
      return false;
    }
    if (pidfd >= 0) {
      pollfd p{pidfd, POLLIN, 0};
      ::poll(&p, 1, static_cast<int>(std::min<long long>(left, 1000)));  // EINTR: loop and look again
    } else {
      std::this_thread::sleep_for(std::chrono::milliseconds(std::min<long long>(left, 5)));
    }
  }
}

}  // namespace

std::string resolve_program(const std::string& name) {
  if (name.empty()) return "";
  if (name.find('/') != std::string::npos) return is_executable_file(name) ? name : "";
  const char* path = std::getenv("PATH");
  std::string dirs = path ? path : "/usr/local/bin:/usr/bin:/bin";
  std::size_t start = 0;
  while (start <= dirs.size()) {
    std::size_t end = dirs.find(':', start);
    if (end == std::string::npos) end = dirs.size();
    std::string dir = dirs.substr(start, end - start);
    if (dir.empty()) dir = ".";
    const std::string candidate = dir + "/" + name;
    if (is_executable_file(candidate)) return candidate;
    start = end + 1;
  }
  return "";
}

ChildOutcome run_child(const std::string& program, const std::vector<std::string>& argv,
                       const std::filesystem::path& stdout_file, const std::filesystem::path& stderr_file,
                       double timeout_s) {
  ChildOutcome out;
  const auto t0 = Clock::now();
  // Everything the child needs is made before fork: after it, only
  // async-signal-safe calls are allowed in the child of a threaded process.
  std::vector<char*> args;
  for (const auto& a : argv) args.push_back(const_cast<char*>(a.c_str()));
  args.push_back(nullptr);
  const int in = ::open("/dev/null", O_RDONLY | O_CLOEXEC);
  const int o = ::open(stdout_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  const int e = ::open(stderr_file.c_str(), O_WRONLY | O_CREAT | O_TRUNC | O_CLOEXEC, 0644);
  int report[2] = {-1, -1};  // the child writes errno here when exec fails
  if (in < 0 || o < 0 || e < 0 || ::pipe2(report, O_CLOEXEC) != 0) {
    out.start_error = std::string("cannot set up its files: ") + std::strerror(errno);
    for (int fd : {in, o, e, report[0], report[1]})
      if (fd >= 0) ::close(fd);
    return out;
  }
  const pid_t parent = ::getpid();
  const pid_t pid = ::fork();
  if (pid == 0) {
    ::setpgid(0, 0);
    ::prctl(PR_SET_PDEATHSIG, SIGKILL);
    if (::getppid() != parent) ::_exit(127);
    sigset_t none;
    sigemptyset(&none);
    ::sigprocmask(SIG_SETMASK, &none, nullptr);  // pool threads block SIGINT/SIGTERM
    struct sigaction dfl {};
    dfl.sa_handler = SIG_DFL;
    for (int s : {SIGINT, SIGTERM, SIGPIPE, SIGQUIT, SIGUSR1, SIGUSR2, SIGHUP}) ::sigaction(s, &dfl, nullptr);
    ::dup2(in, 0);
    ::dup2(o, 1);
    ::dup2(e, 2);
    // Descriptors ricecal opened without O_CLOEXEC (libraries') stay ours.
    ::syscall(SYS_close_range, 3u, ~0u, CLOSE_RANGE_CLOEXEC);
    ::execv(program.c_str(), args.data());
    const int err = errno;
    [[maybe_unused]] auto n = ::write(report[1], &err, sizeof err);
    ::_exit(127);
  }
  const int fork_errno = errno;
  for (int fd : {in, o, e, report[1]}) ::close(fd);
  if (pid < 0) {
    ::close(report[0]);
    out.start_error = std::string("fork failed: ") + std::strerror(fork_errno);
    return out;
  }
  ::setpgid(pid, pid);  // also here, so the group exists before we might kill it
  add_process_group(pid);
  int exec_errno = 0;
  ssize_t n;
  do n = ::read(report[0], &exec_errno, sizeof exec_errno);
  while (n < 0 && errno == EINTR);
  ::close(report[0]);

  const auto deadline = t0 + std::chrono::duration_cast<Clock::duration>(std::chrono::duration<double>(timeout_s));
  const bool ended = n == sizeof exec_errno || wait_for_end(pid, deadline);
  ::kill(-pid, SIGKILL);  // a timeout, or background processes the program left behind
  int status = 0;
  while (::waitpid(pid, &status, 0) < 0 && errno == EINTR) {
  }
  remove_process_group(pid);
  out.seconds = std::chrono::duration<double>(Clock::now() - t0).count();
  if (n == sizeof exec_errno) {
    out.start_error = "cannot execute " + program + ": " + std::strerror(exec_errno);
  } else if (!ended) {
    out.end = ChildOutcome::End::timed_out;
  } else if (WIFEXITED(status)) {
    out.end = ChildOutcome::End::exited;
    out.code = WEXITSTATUS(status);
  } else {
    out.end = ChildOutcome::End::signalled;
    out.code = WTERMSIG(status);
  }
  return out;
}

}  // namespace ricecal::calibration::detail
