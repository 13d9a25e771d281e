#include "calibration/analysis/atomic_write.hpp"

#include "base/atomic_file.hpp"

namespace ricecal::calibration {

// One path for every output of every verb: base/atomic_file.hpp (fsync, rename,
// stale temporaries of killed runs removed, a directory or unwritable folder in words).
void write_file_atomically(const std::filesystem::path& path, const std::string& text) {
  ricecal::write_file_atomically(path, text, "analyze.io.100");
}

}  // namespace ricecal::calibration
