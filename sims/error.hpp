#pragma once
// The error type of the sims/ layer (the shape of base/error.hpp): a stable
// id, the JSON path (or the geometry item) it concerns, and a message that
// says what is wrong and how to fix it, e.g.
//   [sims.settings.211] /bending/span_m: 0.16 m exceeds sample length 0.15 m; shorten the span or lengthen the sample
#include "base/error.hpp"

#include <string>
#include <vector>

namespace ricecal::sims {

class Error : public ricecal::Error {
 public:
  Error(std::string id, std::string path, std::string message)
      : ricecal::Error(std::move(id), std::move(path), std::move(message)) {}
  const std::string& path() const noexcept { return location(); }  // JSON pointer of the offending field
};

// One finding of a validate(): the same three parts, collected rather than thrown.
struct Problem {
  std::string id;       // stable id, "sims.settings.1xx"
  std::string path;     // JSON pointer, e.g. "/bending/span_m"
  std::string message;  // what is wrong and the fix
  std::string text() const { return "[" + id + "] " + path + ": " + message; }
};

// Throws the first problem as an Error (listing how many more there are).
void throw_if_any(const std::vector<Problem>& problems);

}  // namespace ricecal::sims
