#pragma once
// A number as printed in a source (a table cell, an equation coefficient), with the
// precision it was printed to, so that "agrees" means "agrees to printed precision".
//
// From JSON: a number (precision = half a unit in its last significant digit, from the
// shortest decimal form that round-trips, e.g. 0.4217 → ±0.00005, 8.91703e-12 →
// ±5e-18), a string holding a number ("93.0" keeps its trailing zero), or a bound
// ("<0.0001", "> 0.97"). JSON numbers lose trailing zeros (93.0 reads as 93, ±0.5):
// write such cells as strings to keep their precision.
#include <optional>
#include <string>

#include "doe/report.hpp"

namespace ricecal::calibration {

struct PrintedValue {
  enum class Kind { exact, less_than, greater_than };
  Kind kind = Kind::exact;
  double value = 0.0;      // the printed number (or the bound)
  double half_unit = 0.0;  // half a unit in the last printed digit
  int significant = 0;     // printed significant digits
  std::string text;        // as printed, e.g. "0.4217", "<0.0001"

  // True when `computed` rounds to the printed value (|Δ| <= half_unit, with a
  // 1e-9 relative slack for binary rounding) or satisfies the bound.
  bool agrees(double computed) const;
  // Within 1.5 units of the last printed digit but not within half a unit: "agrees except
  // in the last digit" (at least 3 significant digits printed).
  bool agrees_to_fewer_digits(double computed) const;
};

// Parse "0.4217", "-1.2e-12", "<0.0001", "> 0.98". std::nullopt when not a number.
std::optional<PrintedValue> parse_printed(const std::string& text);
// From a double read from JSON (shortest round-trip decimal form).
PrintedValue printed_from_double(double v);
// Shortest decimal text that round-trips `v` ("0.4217", "8.91703e-12").
using doe::shortest_text;

}  // namespace ricecal::calibration
