#include "base/json_number.hpp"

#include <cmath>
#include <cstdio>
#include <cstdlib>

#include "base/detail/source_text.hpp"
#include "base/error.hpp"

namespace ricecal {

namespace {

template <class BasicJson>
std::string found(const BasicJson& v) {
  if (v.is_string()) return "found string \"" + detail::printable(v.template get_ref<const std::string&>(), 40) + "\"";
  if (v.is_boolean()) return std::string("found ") + (v.template get<bool>() ? "true" : "false");
  if (v.is_null()) return "found null";
  if (v.is_object()) return "found an object";
  if (v.is_array()) return "found an array";
  return std::string("found ") + v.type_name();
}

std::string not_finite_text(double v) { return std::isnan(v) ? "NaN" : v > 0 ? "Infinity" : "-Infinity"; }

}  // namespace

bool RealRange::contains(double v) const {
  if (!std::isfinite(v)) return false;
  const bool above = min_inclusive ? v >= min : v > min;
  const bool below = max_inclusive ? v <= max : v < max;
  return above && below;
}

std::string RealRange::text() const {
  std::string low, high;
  if (std::isfinite(min)) low = (min_inclusive ? "at least " : "greater than ") + shortest_text(min);
  if (std::isfinite(max)) high = (max_inclusive ? "at most " : "less than ") + shortest_text(max);
  if (low.empty() && high.empty()) return "any finite value";
  if (low.empty()) return high;
  if (high.empty()) return low;
  return low + " and " + high;
}

std::string IntegerRange::text() const { return std::to_string(min) + ".." + std::to_string(max); }

std::string shortest_text(double v) {
  if (!std::isfinite(v)) return not_finite_text(v);
  char buf[40];
  // Whole numbers below 1e15 keep all their digits (90, not 9e+01).
  const double magnitude = std::fabs(v);
  int precision = magnitude >= 1 && magnitude < 1e15 ? static_cast<int>(std::floor(std::log10(magnitude))) + 1 : 1;
  for (; precision <= 17; ++precision) {
    std::snprintf(buf, sizeof buf, "%.*g", precision, v);
    if (std::strtod(buf, nullptr) == v) break;
  }
  return buf;
}

template <class BasicJson>
Checked<double> check_real(const BasicJson& value, const std::string& pointer, const RealRange& range) {
  Checked<double> c;
  c.pointer = pointer;
  if (!value.is_number()) {
    c.problem = "expected a number (" + range.text() + "), " + found(value);
    return c;
  }
  const double v = value.template get<double>();
  if (!std::isfinite(v)) {
    c.problem = not_finite_text(v) + " is not a finite number; give a value " + range.text();
  } else if (!range.contains(v)) {
    // An integer beyond 2^53 prints as written, not as its nearest double.
    const std::string shown = value.is_number_float() ? shortest_text(v) : value.dump();
    c.problem = shown + " is out of range: give a value " + range.text();
  } else {
    c.value = v;
  }
  return c;
}

template <class BasicJson>
Checked<std::int64_t> check_integer(const BasicJson& value, const std::string& pointer, const IntegerRange& range) {
  Checked<std::int64_t> c;
  c.pointer = pointer;
  const std::string want = "give an integer in " + range.text();
  if (!value.is_number()) {
    c.problem = "expected an integer in " + range.text() + ", " + found(value);
    return c;
  }
  std::int64_t v = 0;
  if (value.is_number_unsigned()) {
    const auto u = value.template get<std::uint64_t>();
    if (u > static_cast<std::uint64_t>(std::numeric_limits<std::int64_t>::max())) {
      c.problem = std::to_string(u) + " is out of range: " + want;
      return c;
    }
    v = static_cast<std::int64_t>(u);
  } else if (value.is_number_integer()) {
    v = value.template get<std::int64_t>();
  } else {
    const double d = value.template get<double>();
    if (!std::isfinite(d)) {
      c.problem = not_finite_text(d) + " is not a finite number; " + want;
      return c;
    }
    if (std::floor(d) != d) {
      c.problem = shortest_text(d) + " is not a whole number; " + want;
      return c;
    }
    // Doubles in [-2^63, 2^63) convert exactly; anything beyond is outside every int64 range.
    if (!(d >= -9223372036854775808.0 && d < 9223372036854775808.0)) {
      c.problem = shortest_text(d) + " is out of range: " + want;
      return c;
    }
    v = static_cast<std::int64_t>(d);
    if (!range.contains(v)) {
      c.problem = shortest_text(d) + " is out of range: " + want;
      return c;
    }
  }
  if (!range.contains(v)) {
    c.problem = std::to_string(v) + " is out of range: " + want;
    return c;
  }
  c.value = v;
  return c;
}

template <class BasicJson>
double read_real(const BasicJson& value, const std::string& pointer, const RealRange& range,
                 const std::string& error_id) {
  Checked<double> c = check_real(value, pointer, range);
  if (!c.ok()) throw Error(error_id, pointer, c.problem);
  return c.value;
}

template <class BasicJson>
std::int64_t read_integer(const BasicJson& value, const std::string& pointer, const IntegerRange& range,
                          const std::string& error_id) {
  Checked<std::int64_t> c = check_integer(value, pointer, range);
  if (!c.ok()) throw Error(error_id, pointer, c.problem);
  return c.value;
}

template Checked<double> check_real(const nlohmann::json&, const std::string&, const RealRange&);
template Checked<double> check_real(const nlohmann::ordered_json&, const std::string&, const RealRange&);
template Checked<std::int64_t> check_integer(const nlohmann::json&, const std::string&, const IntegerRange&);
template Checked<std::int64_t> check_integer(const nlohmann::ordered_json&, const std::string&, const IntegerRange&);
template double read_real(const nlohmann::json&, const std::string&, const RealRange&, const std::string&);
template double read_real(const nlohmann::ordered_json&, const std::string&, const RealRange&, const std::string&);
template std::int64_t read_integer(const nlohmann::json&, const std::string&, const IntegerRange&, const std::string&);
template std::int64_t read_integer(const nlohmann::ordered_json&, const std::string&, const IntegerRange&,
                                   const std::string&);

}  // namespace ricecal
