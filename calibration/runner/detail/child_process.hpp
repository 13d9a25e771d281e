#pragma once
// Runs an external program the way the command simulator needs: no shell,
// stdin from /dev/null, stdout and stderr into files, in a process group of
// its own (so a terminal's Ctrl-C does not reach it and a timeout can kill
// the whole tree), with a timeout, and with every process left in its group
// killed when it ends. The program also dies if ricecal dies (PDEATHSIG).
#include <filesystem>
#include <string>
#include <vector>

namespace ricecal::calibration::detail {

struct ChildOutcome {
  enum class End { exited, signalled, timed_out, not_started };
  End end = End::not_started;
  int code = 0;             // exit code (exited) or signal number (signalled)
  std::string start_error;  // why it could not start (not_started)
  double seconds = 0;       // wall time
};

// The executable a program name means: itself when it contains a '/', else
// the first executable file of that name on PATH; empty when there is none.
std::string resolve_program(const std::string& name);

// Runs `program` (a path, see resolve_program) with argv (argv[0] included).
ChildOutcome run_child(const std::string& program, const std::vector<std::string>& argv,
                       const std::filesystem::path& stdout_file, const std::filesystem::path& stderr_file,
                       double timeout_s);

}  // namespace ricecal::calibration::detail
