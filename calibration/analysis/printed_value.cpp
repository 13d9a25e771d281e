#include "calibration/analysis/printed_value.hpp"

#include <cmath>
#include <cstdlib>

namespace ricecal::calibration {

namespace {
// Significant digits and the power of ten of the last digit of a decimal text
// such as "-0.00450", "1.2e-12", "93.0".
bool digits_of(const std::string& s, int& significant, int& last_exponent) {
  std::size_t i = 0;
  if (i < s.size() && (s[i] == '-' || s[i] == '+')) ++i;
  int before = 0, after = 0, sig = 0;
  bool seen_nonzero = false, dot = false, any = false;
  for (; i < s.size(); ++i) {
    const char c = s[i];
    if (c == '.') {
      if (dot) return false;
      dot = true;
      continue;
    }
    if (c == 'e' || c == 'E') break;
    if (c < '0' || c > '9') return false;
    any = true;
    if (dot)
      ++after;
    else
      ++before;
    if (c != '0') seen_nonzero = true;
    if (seen_nonzero) ++sig;
  }
  if (!any) return false;
  int exponent = 0;
  if (i < s.size()) {
    const std::string e = s.substr(i + 1);
    if (e.empty()) return false;
    char* end = nullptr;
    exponent = static_cast<int>(std::strtol(e.c_str(), &end, 10));
    if (*end != '\0') return false;
  }
  significant = seen_nonzero ? sig : 1;
  last_exponent = exponent - after;
  return true;
}

std::string trim(const std::string& s) {
  const auto b = s.find_first_not_of(" \t");
  if (b == std::string::npos) return "";
  const auto e = s.find_last_not_of(" \t");
  return s.substr(b, e - b + 1);
}
}  // namespace

std::optional<PrintedValue> parse_printed(const std::string& raw) {
  std::string s = trim(raw);
  PrintedValue p;
  p.text = s;
  if (!s.empty() && (s[0] == '<' || s[0] == '>')) {
    p.kind = s[0] == '<' ? PrintedValue::Kind::less_than : PrintedValue::Kind::greater_than;
    s = trim(s.substr(1));
  }
  int sig = 0, last = 0;
  if (!digits_of(s, sig, last)) return std::nullopt;
  char* end = nullptr;
  p.value = std::strtod(s.c_str(), &end);
  if (end == s.c_str() || *end != '\0' || !std::isfinite(p.value)) return std::nullopt;
  p.significant = sig;
  p.half_unit = 0.5 * std::pow(10.0, last);
  return p;
}

PrintedValue printed_from_double(double v) {
  auto p = parse_printed(shortest_text(v));
  return p ? *p : PrintedValue{PrintedValue::Kind::exact, v, 0.0, 17, shortest_text(v)};
}

bool PrintedValue::agrees(double computed) const {
  if (!std::isfinite(computed)) return false;
  switch (kind) {
    case Kind::less_than: return computed < value;
    case Kind::greater_than: return computed > value;
    case Kind::exact: break;
  }
  const double slack = 1e-9 * std::max(std::abs(value), std::abs(computed));
  return std::abs(computed - value) <= half_unit * (1.0 + 1e-9) + slack;
}

bool PrintedValue::agrees_to_fewer_digits(double computed) const {
  // "Wrong only in the last digit": within 1.5 units of the last printed digit
  // (a rounding or one-off in that digit), but not within the half unit of agreement.
  if (kind != Kind::exact || significant < 3 || !std::isfinite(computed)) return false;
  return !agrees(computed) && std::abs(computed - value) <= 3.0 * half_unit * (1.0 + 1e-9);
}

}  // namespace ricecal::calibration
