#include "calibration/analysis/atomic_write.hpp"

#include <cmath>

#include "base/atomic_file.hpp"
#include "base/finite.hpp"
#include "calibration/error.hpp"

namespace ricecal::calibration {

namespace {
constexpr const char* kNonFinite = "calibration.output.300";

// base's checks, their errors as the calibration layer's type.
template <class Check>
auto as_calibration_error(Check check) {
  try {
    return check();
  } catch (const ricecal::Error& e) {
    throw Error(e.id(), e.location(), e.message());
  }
}

template <class Doc>
std::string checked(const Doc& doc, const std::string& what, int indent) {
  return as_calibration_error([&] { return ricecal::finite_json_text(doc, indent, what, kNonFinite); });
}
}  // namespace

// One path for every output of every verb: base/atomic_file.hpp (fsync, rename,
// stale temporaries of killed runs removed, a directory or unwritable folder in words).
void write_file_atomically(const std::filesystem::path& path, const std::string& text) {
  ricecal::write_file_atomically(path, text, "analyze.io.100");
}

void write_json_atomically(const std::filesystem::path& path, const nlohmann::ordered_json& doc) {
  write_file_atomically(path, checked(doc, path.filename().string(), 1));
}
void write_json_atomically(const std::filesystem::path& path, const nlohmann::json& doc) {
  write_file_atomically(path, checked(doc, path.filename().string(), 1));
}

std::string json_text(const nlohmann::ordered_json& doc, const std::string& what, int indent) {
  return checked(doc, what, indent);
}
std::string json_text(const nlohmann::json& doc, const std::string& what, int indent) {
  return checked(doc, what, indent);
}

void put_statistic(nlohmann::ordered_json& record, const std::string& name, double v, const std::string& why) {
  if (std::isfinite(v)) {
    record[name] = v;
    return;
  }
  record[name] = nullptr;
  record["undefined"][name] = why;
}

void require_finite_output(const nlohmann::ordered_json& doc, const std::string& what) {
  as_calibration_error([&] { ricecal::require_finite(doc, what, kNonFinite); });
}

}  // namespace ricecal::calibration
