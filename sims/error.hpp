#pragma once
// The one error type of the sims/ layer: a stable id, the JSON path (or the
// geometry item) it concerns, and a message that says what is wrong and how
// to fix it, e.g.
//   [sims.settings.103] /bending/span_m: 0.16 m exceeds sample length 0.15 m; shorten the span or lengthen the sample
#include <stdexcept>
#include <string>
#include <vector>

namespace ricecal::sims {

class SimsError : public std::runtime_error {
 public:
  SimsError(std::string id, std::string path, const std::string& message)
      : std::runtime_error("[" + id + "] " + path + ": " + message), id_(std::move(id)), path_(std::move(path)) {}
  const std::string& id() const { return id_; }      // stable, e.g. "sims.settings.103"
  const std::string& path() const { return path_; }  // JSON pointer of the offending field
 private:
  std::string id_;
  std::string path_;
};

// One finding of a validate(): the same three parts, collected rather than thrown.
struct Problem {
  std::string id;       // stable id, "sims.settings.1xx"
  std::string path;     // JSON pointer, e.g. "/bending/span_m"
  std::string message;  // what is wrong and the fix
  std::string text() const { return "[" + id + "] " + path + ": " + message; }
};

// Throws the first problem as a SimsError (listing how many more there are).
void throw_if_any(const std::vector<Problem>& problems);

}  // namespace ricecal::sims
