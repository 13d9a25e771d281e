#pragma once
// A design chosen by its name and options, as `ricecal design` and study files state it:
//   "pb"          plackett_burman (runs 12, 20 or 24)
//   "bbd"         box_behnken (5 centre points unless given)
//   "ccd"         central_composite (alpha face | rotatable | orthogonal | a number; 6 centre points)
//   "factorial"   full_factorial
//   "fractional"  fractional_factorial (generators "D=ABC")
// with an optional randomised run order from a seed (run_order.hpp).
#include <cstdint>
#include <optional>
#include <string>
#include <string_view>
#include <vector>

#include "doe/design.hpp"

namespace ricecal::doe {

// A factor as the user gives it: the actual values at coded −1 and +1. Writers echo
// these numbers as given (design_writer.hpp).
struct FactorRange {
  std::string name;
  std::string unit;   // free text, never interpreted
  double low = -1.0;  // actual value at coded −1
  double high = 1.0;  // actual value at coded +1, > low
};

struct DesignSpec {
  std::string type;                          // one of design_names()
  std::vector<FactorRange> factors;          // in column order
  std::size_t runs = 12;                     // Plackett–Burman run count: 12, 20 or 24
  std::optional<std::size_t> centre_points;  // default: bbd 5, ccd 6, the others 0
  std::vector<std::string> generators;       // fractional factorial (and ccd core) generators, "D=ABC"
  std::string alpha = "rotatable";           // ccd axial distance: face, rotatable, orthogonal or a number > 0
  std::optional<std::uint64_t> seed;         // randomised run order; none: standard order
};

// The names make_design() accepts, alphabetical.
const std::vector<std::string_view>& design_names();

// The design the spec names. Errors keep the generators' ids (doe.design.11x, doe.coding.10x);
// the location names the spec field ("type", "runs", "alpha", "generators", "factor x1/high"):
//   doe.design.118  unknown type (lists design_names())
//   doe.design.115  alpha is not face, rotatable, orthogonal or a positive number
Design make_design(const DesignSpec& spec);

}  // namespace ricecal::doe
