#include "base/name_rules.hpp"

#include <cstdio>

namespace ricecal {
namespace {
bool letter(char c) { return (c >= 'A' && c <= 'Z') || (c >= 'a' && c <= 'z') || c == '_'; }
bool digit(char c) { return c >= '0' && c <= '9'; }

std::string character(char c) {
  if (c >= 0x20 && c < 0x7f) return std::string("'") + c + "'";
  char buf[8];
  std::snprintf(buf, sizeof buf, "\\x%02X", static_cast<unsigned char>(c));
  return std::string("byte ") + buf;
}
}  // namespace

bool is_identifier(std::string_view name) { return name_problem(name).empty(); }

std::string quoted_for_message(std::string_view text, std::size_t max) {
  std::string out = "\"";
  const std::size_t n = text.size() < max ? text.size() : max;
  for (std::size_t i = 0; i < n; ++i) {
    const char c = text[i];
    if (c >= 0x20 && c < 0x7f && c != '"' && c != '\\') {
      out += c;
    } else {
      char buf[8];
      std::snprintf(buf, sizeof buf, "\\x%02X", static_cast<unsigned char>(c));
      out += buf;
    }
  }
  out += '"';
  if (n < text.size()) out += "... (" + std::to_string(text.size()) + " characters)";
  return out;
}

std::string name_problem(std::string_view name) {
  const std::string fix = "; use letters, digits and _ (not starting with a digit), e.g. \"x1\"";
  if (name.empty()) return "an empty name" + fix;
  if (name.size() > kMaxNameLength)
    return quoted_for_message(name) + " is not a name: " + std::to_string(name.size()) +
           " characters, a name has at most " + std::to_string(kMaxNameLength);
  if (!letter(name[0])) return quoted_for_message(name) + " is not a name: it starts with " + character(name[0]) + fix;
  for (std::size_t i = 1; i < name.size(); ++i)
    if (!letter(name[i]) && !digit(name[i]))
      return quoted_for_message(name) + " is not a name: " + character(name[i]) + " at character " +
             std::to_string(i + 1) + fix;
  return {};
}

}  // namespace ricecal
