#include "calibration/error.hpp"

namespace ricecal::calibration {

namespace {
std::string compose(const std::string& id, const std::string& location, const std::string& message) {
  std::string s = "[" + id + "] ";
  if (!location.empty()) s += location + ": ";
  return s + message;
}
}  // namespace

Error::Error(std::string id, std::string location, std::string message)
    : std::runtime_error(compose(id, location, message)),
      id_(std::move(id)),
      location_(std::move(location)),
      message_(std::move(message)) {}

}  // namespace ricecal::calibration
