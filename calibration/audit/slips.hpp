#pragma once
// Single-number slips: a printed value that is the computed one with its sign flipped,
// shifted by a power of ten, or with one digit changed, dropped, added or two adjacent
// digits swapped (a transcription slip), or wrong only in its last printed digit.
#include <optional>
#include <string>

#include "calibration/analysis/printed_value.hpp"

namespace ricecal::calibration {

struct Slip {
  std::string kind;  // "sign", "power_of_ten", "digit", "last_digit"
  std::string text;  // "printed -1.647 is -1.6417 with the digit '1' dropped"
};

std::optional<Slip> find_slip(const PrintedValue& printed, double computed);

// Damerau–Levenshtein distance 1 between two digit strings; describes the edit, or "".
std::string single_digit_edit(const std::string& from, const std::string& to);

// The significant digits of `v` rounded to `significant` digits ("1.6417" → "16417").
std::string significant_digits(double v, int significant);

}  // namespace ricecal::calibration
