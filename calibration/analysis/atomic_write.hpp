#pragma once
// Results are never half-written: text goes to a temporary file beside the target,
// which is then renamed over it (rename is atomic within a filesystem, POSIX).
#include <filesystem>
#include <string>

namespace ricecal::calibration {

// Throws calibration::Error analyze.io.100 when the file cannot be written.
void write_file_atomically(const std::filesystem::path& path, const std::string& text);

}  // namespace ricecal::calibration
