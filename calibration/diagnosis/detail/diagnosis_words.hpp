#pragma once
// The number formats of the diagnosis's verdict words and its markdown page (diagnosis.cpp,
// diagnosis_text.cpp): three significant digits, and a 95 % interval in brackets.
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

#include "calibration/error.hpp"

namespace ricecal::calibration::detail {

// Three significant digits for the words and tables. Every number shown is in the JSON
// document too, which is checked before any of it is written; a number that is not finite
// here has no words.
inline std::string g3(double v) {
  if (!std::isfinite(v))
    throw Error("calibration.output.300", "diagnosis",
                std::string("a number of the diagnosis would be ") + (std::isnan(v) ? "NaN" : "infinite"));
  char b[32];
  std::snprintf(b, sizeof b, "%.3g", v);
  return b;
}

// "[low, high]" of a 95 % interval, or "[interval undefined]" where it is null.
inline std::string interval(const nlohmann::ordered_json& ci) {
  return ci.is_array() ? "[" + g3(ci[0].get<double>()) + ", " + g3(ci[1].get<double>()) + "]"
                       : std::string("[interval undefined]");
}

}  // namespace ricecal::calibration::detail
