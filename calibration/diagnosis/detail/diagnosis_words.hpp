#pragma once
// The number formats of the comparison's and the diagnosis's words and markdown pages
// (model_comparison.cpp, diagnosis.cpp, diagnosis_text.cpp): three significant digits, and a
// 95 % interval in brackets.
#include <cmath>
#include <cstdio>
#include <nlohmann/json.hpp>
#include <string>

#include "calibration/error.hpp"

namespace ricecal::calibration::detail {

// Three significant digits for the words and tables. Every number shown is in the JSON
// document too, which is checked before any of it is written; a number that is not finite
// here has no words; `document` names the output in the error.
inline std::string g3(double v, const std::string& document = "diagnosis") {
  if (!std::isfinite(v))
    throw Error("calibration.output.300", document,
                "a number of the " + document + " would be " + (std::isnan(v) ? "NaN" : "infinite"));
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
