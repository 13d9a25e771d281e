#include "calibration/analysis/atomic_write.hpp"

#include <unistd.h>
#include <fstream>
#include <system_error>

#include "calibration/error.hpp"

namespace ricecal::calibration {

void write_file_atomically(const std::filesystem::path& path, const std::string& text) {
  std::filesystem::path tmp = path;
  tmp += ".tmp." + std::to_string(static_cast<long>(::getpid()));
  {
    std::ofstream out(tmp, std::ios::binary | std::ios::trunc);
    if (!out) throw Error("analyze.io.100", path.string(), "cannot write (is the folder there and writable?)");
    out << text;
    out.flush();
    if (!out) {
      std::error_code ec;
      std::filesystem::remove(tmp, ec);
      throw Error("analyze.io.100", path.string(), "writing failed (disk full?)");
    }
  }
  std::error_code ec;
  std::filesystem::rename(tmp, path, ec);
  if (ec) {
    std::filesystem::remove(tmp, ec);
    throw Error("analyze.io.100", path.string(), "cannot replace the file: " + ec.message());
  }
}

}  // namespace ricecal::calibration
