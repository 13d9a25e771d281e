#pragma once
// Checked numbers for the validators of settings, studies and data files: a
// value read from JSON is either a finite number inside its range, or a
// message naming the JSON path, the range and the reason. Integers are read as
// integers: a value that is not whole (1.5), not representable (1e30) or
// outside the range (4294967903 rings, 2^31 - 1 grains, -1 counts) is refused,
// never wrapped, truncated or rounded. JSON has one number type, so 1e3 and
// 1000.0 are the integer 1000.
//
//   const RealRange span{.min = 0, .max = 1, .min_inclusive = false};
//   const double span_m = read_real(j["span_m"], "/bending/span_m", span, "sims.schema.104");
//   -> [sims.schema.104] /bending/span_m: 1e+308 is out of range: give a value greater than 0 and at most 1
//
// The check_* forms return the problem instead of throwing, for validators that
// collect every problem of a file.
#include "base/error.hpp"

#include <nlohmann/json.hpp>

#include <cstdint>
#include <limits>
#include <string>

namespace ricecal {

// Real values between min and max; each end inclusive unless said otherwise,
// an infinite end for no bound. The value must be finite in any case.
struct RealRange {
  double min = -std::numeric_limits<double>::infinity();
  double max = std::numeric_limits<double>::infinity();
  bool min_inclusive = true;
  bool max_inclusive = true;

  bool contains(double v) const;
  std::string text() const;  // "greater than 0 and at most 1", "at least -90 and at most 90", "any finite value"
};

// Integers from min to max, both inclusive.
struct IntegerRange {
  std::int64_t min = std::numeric_limits<std::int64_t>::min();
  std::int64_t max = std::numeric_limits<std::int64_t>::max();

  bool contains(std::int64_t v) const { return v >= min && v <= max; }
  std::string text() const;  // "1..10000"
};

template <class T>
struct Checked {
  T value{};             // the value read, when ok()
  std::string pointer;   // the JSON path checked
  std::string problem;   // empty when ok(); else the reason, the range and the fix
  bool ok() const { return problem.empty(); }
  std::string message() const { return pointer + ": " + problem; }  // "/a/b: 1.5 is not a whole number; ..."
};

// The value as a finite double within `range`.
template <class BasicJson>
Checked<double> check_real(const BasicJson& value, const std::string& pointer, const RealRange& range);

// The value as an integer within `range`; it must be a whole number.
template <class BasicJson>
Checked<std::int64_t> check_integer(const BasicJson& value, const std::string& pointer, const IntegerRange& range);

// check_real / check_integer that throw Error(error_id, pointer, problem).
template <class BasicJson>
double read_real(const BasicJson& value, const std::string& pointer, const RealRange& range,
                 const std::string& error_id);
template <class BasicJson>
std::int64_t read_integer(const BasicJson& value, const std::string& pointer, const IntegerRange& range,
                          const std::string& error_id);

// The shortest text that reads back as the same double ("0.1", "1e+308", "2.5e-07").
std::string shortest_text(double v);

extern template Checked<double> check_real(const nlohmann::json&, const std::string&, const RealRange&);
extern template Checked<double> check_real(const nlohmann::ordered_json&, const std::string&, const RealRange&);
extern template Checked<std::int64_t> check_integer(const nlohmann::json&, const std::string&, const IntegerRange&);
extern template Checked<std::int64_t> check_integer(const nlohmann::ordered_json&, const std::string&,
                                                    const IntegerRange&);
extern template double read_real(const nlohmann::json&, const std::string&, const RealRange&, const std::string&);
extern template double read_real(const nlohmann::ordered_json&, const std::string&, const RealRange&,
                                 const std::string&);
extern template std::int64_t read_integer(const nlohmann::json&, const std::string&, const IntegerRange&,
                                          const std::string&);
extern template std::int64_t read_integer(const nlohmann::ordered_json&, const std::string&, const IntegerRange&,
                                          const std::string&);

}  // namespace ricecal
