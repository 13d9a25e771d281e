#pragma once
// The names of atomic_file's temporary files, and how to tell whether the
// process that made one is still there.
#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>

namespace ricecal::detail {

// ".<name>.tmp.<pid>.<8 hex digits>"; the name is cut to 200 bytes so that the
// temporary's name stays below the 255-byte limit of common filesystems.
std::string temporary_name(const std::filesystem::path& target, long pid, std::uint32_t random);

// The pid in `file_name` when it is a temporary of `target`: the form above,
// or "<name>.tmp.<pid>" (the form of earlier versions); nothing otherwise.
std::optional<long> temporary_owner(const std::filesystem::path& target, const std::string& file_name);

// Whether a file last modified at `modified_s` (seconds since the epoch) may
// still be written by process `pid`: the process exists and did not start
// more than 2 s after that time (start times are known to about a second). Process start times come from /proc; where there is no /proc, a
// live pid counts as the writer.
bool may_be_writing(long pid, double modified_s);

}  // namespace ricecal::detail
