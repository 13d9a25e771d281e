#include "sims/field_table.hpp"

#include <cmath>
#include <cstdio>
#include <sstream>
#include <string>
#include <string_view>

namespace ricecal::sims {

std::string format_number(double x) {
  std::ostringstream s;
  const bool whole = x == std::floor(x) && std::abs(x) < 9007199254740992.0;  // 2^53: every integer exact
  if (whole && std::abs(x) < 1e7) {
    s << static_cast<long long>(x);  // counts and bounds as written: 1000000, not 1e+06
    return s.str();
  }
  s.precision(6);
  s << x;
  // A large count keeps its digits when six would change it (2147483647, not 2.14748e+09);
  // a round one stays short (1e+09).
  if (whole && std::stod(s.str()) != x) return std::to_string(static_cast<long long>(x));
  return s.str();
}

std::string Limits::text() const {
  if (choices) return choices;
  const double big = std::numeric_limits<double>::max();
  const std::string lo = min <= -big ? "-inf" : format_number(min), hi = max >= big ? "inf" : format_number(max);
  return std::string(min_open ? "(" : "[") + lo + ", " + hi + (max_open ? ")" : "]");
}

std::string limits_message(double value, const char* unit, const Limits& limits, const char* help) {
  const std::string u = unit && unit[0] ? std::string(" ") + unit : std::string();
  const bool low = limits.min_open ? !(value > limits.min) : !(value >= limits.min);
  const std::string bound =
      low ? std::string(limits.min_open ? "greater than " : "at least ") + format_number(limits.min)
          : std::string(limits.max_open ? "less than " : "at most ") + format_number(limits.max);
  return format_number(value) + u + " is outside the range " + limits.text() + u + " (" + help + "): it must be " +
         bound + u;
}

std::string not_finite_message(double value, const char* unit, const Limits& limits) {
  std::ostringstream m;  // (a stream: GCC 12 warns falsely on chained string + here)
  m << format_number(value) << " is not a finite number; give a value in " << limits.text();
  if (unit && unit[0]) m << ' ' << unit;
  return m.str();
}

bool is_choice(const Limits& limits, const std::string& value) {
  if (!limits.choices) return true;
  std::string_view rest(limits.choices);
  while (true) {
    const std::size_t bar = rest.find('|');
    if (rest.substr(0, bar) == value) return true;
    if (bar == std::string_view::npos) return false;
    rest.remove_prefix(bar + 1);
  }
}

std::string choice_message(const std::string& value, const Limits& limits, const char* help) {
  std::ostringstream m;
  m << '\'' << value << "' is not one of " << limits.text() << " (" << help << ")";
  return m.str();
}

void check_keys(const nlohmann::json& j, const std::string& path, const std::vector<std::string>& allowed) {
  if (!j.is_object())
    throw Error("sims.settings.101", path.empty() ? "/" : path,
                "expected a JSON object, got " + std::string(j.type_name()));
  for (auto it = j.begin(); it != j.end(); ++it) {
    bool ok = it.key() == "note";
    for (const auto& a : allowed) ok = ok || a == it.key();
    if (ok) continue;
    std::string known;
    for (const auto& k : allowed) known += (known.empty() ? "" : ", ") + k;
    throw Error("sims.settings.102", path + "/" + it.key(), "unknown key '" + it.key() + "'; known keys: " + known);
  }
}

std::string describe_field(const char* key, const char* unit, const Limits& limits, const char* help) {
  char head[160];
  std::snprintf(head, sizeof head, "%-28s %-7s %-16s ", key, unit, limits.text().c_str());
  return head + std::string(help);
}

}  // namespace ricecal::sims
