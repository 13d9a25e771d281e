#pragma once
// The one error shape of every ricecal layer: a stable id, the place it
// concerns (a JSON pointer, a file:line:column, a factor, term or run) and a
// message that says what is wrong and how to fix it. what() reads
//   [study.schema.104] /factors/2/high: 0.3 must be greater than low 0.8
// Each layer derives its own type (core::Error, doe::Error, sims::Error,
// calibration::Error) so a caller can tell where an error came from; tests
// and callers match on id().
#include <stdexcept>
#include <string>
#include <utility>

namespace ricecal {

class Error : public std::runtime_error {
 public:
  Error(std::string id, std::string location, std::string message)
      : std::runtime_error(format(id, location, message)),
        id_(std::move(id)),
        location_(std::move(location)),
        message_(std::move(message)) {}

  const std::string& id() const noexcept { return id_; }              // e.g. "doe.fit.201"
  const std::string& location() const noexcept { return location_; }  // e.g. "/factors/2/high", "term AB"
  const std::string& message() const noexcept { return message_; }    // the text without id and location

 private:
  static std::string format(const std::string& id, const std::string& location, const std::string& message) {
    return "[" + id + "] " + (location.empty() ? "" : location + ": ") + message;
  }
  std::string id_;
  std::string location_;
  std::string message_;
};

}  // namespace ricecal
