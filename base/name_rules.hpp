#pragma once
// Names a user gives (factors, responses, tests, design factors) are
// identifiers: a letter or '_', then letters, digits or '_', at most
// kMaxNameLength characters. Checked by plain character rules, in time linear
// in the length (std::regex recursion overflows the stack on a long name).
// Identifiers need no quoting in CSV headers, term labels ("x1*x2") or JSON
// pointers, so every writer can print them as they are.
#include <cstddef>
#include <string>
#include <string_view>

namespace ricecal {

inline constexpr std::size_t kMaxNameLength = 64;

// True when `name` is an identifier of at most kMaxNameLength characters.
bool is_identifier(std::string_view name);

// Empty when `name` is an identifier; else the reason, quoting the name cut to
// 40 characters with non-printable bytes escaped:
//   "x,1" is not a name: ',' at character 2; use letters, digits and _ (not starting with a digit), e.g. "x1"
std::string name_problem(std::string_view name);

// `text` for a message: at most `max` characters (then "..." and the length),
// bytes outside printable ASCII as \xNN.
std::string quoted_for_message(std::string_view text, std::size_t max = 40);

}  // namespace ricecal
