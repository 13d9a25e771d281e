#pragma once
// Helpers for the doe tests (not part of the library).
#include <catch2/catch.hpp>
#include <cmath>
#include <functional>
#include <string>

#include "doe/error.hpp"

namespace ricecal::doe::testing {

// True when `value` rounds to `printed` at `decimals` decimal places (printed precision):
// |value − printed| <= 0.5·10^−decimals (+ a hair for binary rounding of the printed number).
inline bool matches_printed(double value, double printed, int decimals) {
  return std::abs(value - printed) <= 0.5 * std::pow(10.0, -decimals) * (1.0 + 1e-9) + 1e-15;
}

// Same at `sig` significant digits.
inline bool matches_significant(double value, double printed, int sig) {
  if (printed == 0.0) return value == 0.0;
  const int e = static_cast<int>(std::floor(std::log10(std::abs(printed))));
  return matches_printed(value, printed, sig - 1 - e);
}

// Runs f and returns the id of the doe::Error it throws ("" when none); `what` receives the message.
inline std::string error_id(const std::function<void()>& f, std::string* what = nullptr) {
  try {
    f();
  } catch (const Error& e) {
    if (what) *what = e.what();
    return e.id();
  }
  return "";
}

}  // namespace ricecal::doe::testing
