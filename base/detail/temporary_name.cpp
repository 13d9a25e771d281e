#include "base/detail/temporary_name.hpp"

#include <signal.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstdio>
#include <fstream>
#include <limits>
#include <sstream>

namespace ricecal::detail {

namespace {

constexpr std::size_t kNameBytes = 200;

std::string name_part(const std::filesystem::path& target) {
  std::string name = target.filename().string();
  if (name.size() <= kNameBytes) return name;
  std::size_t cut = kNameBytes;
  while (cut > 0 && (static_cast<unsigned char>(name[cut]) & 0xC0) == 0x80) --cut;  // whole UTF-8 characters
  return name.substr(0, cut);
}

bool all_digits(const std::string& s, std::size_t from, std::size_t to) {
  if (from >= to || to - from > 18) return false;
  for (std::size_t i = from; i < to; ++i)
    if (s[i] < '0' || s[i] > '9') return false;
  return true;
}

bool all_hex(const std::string& s, std::size_t from) {
  if (s.size() - from != 8) return false;
  for (std::size_t i = from; i < s.size(); ++i)
    if (!std::isxdigit(static_cast<unsigned char>(s[i]))) return false;
  return true;
}

// Seconds since the epoch when process `pid` started (rounded down), from
// /proc/<pid>/stat (field 22, clock ticks since boot) and /proc/stat (btime).
std::optional<double> process_start_s(long pid) {
  std::ifstream stat("/proc/" + std::to_string(pid) + "/stat");
  std::string line;
  if (!std::getline(stat, line)) return std::nullopt;
  const auto paren = line.rfind(')');  // the command name may hold spaces and parentheses
  if (paren == std::string::npos) return std::nullopt;
  std::istringstream fields(line.substr(paren + 1));
  std::string field;
  for (int k = 3; k <= 22 && fields >> field; ++k)
    if (k == 22) {
      std::ifstream boot("/proc/stat");
      std::string key;
      long long btime = -1;
      while (boot >> key)
        if (key == "btime") {
          boot >> btime;
          break;
        }
      const long ticks = ::sysconf(_SC_CLK_TCK);
      if (btime < 0 || ticks <= 0) return std::nullopt;
      return static_cast<double>(btime) + std::stod(field) / static_cast<double>(ticks);
    }
  return std::nullopt;
}

}  // namespace

std::string temporary_name(const std::filesystem::path& target, long pid, std::uint32_t random) {
  char hex[16];
  std::snprintf(hex, sizeof hex, "%08x", static_cast<unsigned>(random));
  // Appended piece by piece: GCC 12 misreads `"." + string` under -O3 (-Wrestrict).
  std::string name(1, '.');
  name += name_part(target);
  name += ".tmp.";
  name += std::to_string(pid);
  name += '.';
  name += hex;
  return name;
}

std::optional<long> temporary_owner(const std::filesystem::path& target, const std::string& file_name) {
  const std::string name = target.filename().string();
  std::string hidden(1, '.');
  hidden += name_part(target);
  hidden += ".tmp.";
  if (file_name.compare(0, hidden.size(), hidden) == 0) {
    const auto dot = file_name.find('.', hidden.size());
    if (dot != std::string::npos && all_digits(file_name, hidden.size(), dot) && all_hex(file_name, dot + 1))
      return std::stol(file_name.substr(hidden.size(), dot - hidden.size()));
    return std::nullopt;
  }
  const std::string legacy = name + ".tmp.";
  if (file_name.compare(0, legacy.size(), legacy) == 0 && all_digits(file_name, legacy.size(), file_name.size()))
    return std::stol(file_name.substr(legacy.size()));
  return std::nullopt;
}

bool may_be_writing(long pid, double modified_s) {
  if (pid <= 0 || pid > std::numeric_limits<pid_t>::max()) return false;  // no such process (and kill(0) means the group)
  if (::kill(static_cast<pid_t>(pid), 0) != 0 && errno == ESRCH) return false;
  // Start times are known to a second at best (btime) and file times lag by a
  // clock tick: only a file older than the process by more than 2 s is surely not its own.
  const auto started = process_start_s(pid);
  return !started || modified_s > *started - 2.0;
}

}  // namespace ricecal::detail
