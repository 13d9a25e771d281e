#include "calibration/audit/slips.hpp"

#include <cmath>
#include <cstdio>

#include "doe/report.hpp"

namespace ricecal::calibration {

std::string significant_digits(double v, int significant) {
  char buf[64];
  std::snprintf(buf, sizeof buf, "%.*e", std::max(0, significant - 1), std::abs(v));
  std::string d;
  for (const char* p = buf; *p && *p != 'e'; ++p)
    if (*p >= '0' && *p <= '9') d += *p;
  return d;
}

namespace {
std::string printed_digits(const std::string& text) {
  std::string d;
  bool started = false;
  for (char c : text) {
    if (c == 'e' || c == 'E') break;
    if (c < '0' || c > '9') continue;
    if (c != '0') started = true;
    if (started) d += c;
  }
  return d;
}
int decimal_exponent(double v) { return v == 0 ? 0 : static_cast<int>(std::floor(std::log10(std::abs(v)))); }
}  // namespace

std::string single_digit_edit(const std::string& a, const std::string& b) {
  if (a == b) return "";
  if (a.size() == b.size()) {
    std::size_t diff = 0, first = a.size();
    for (std::size_t i = 0; i < a.size(); ++i)
      if (a[i] != b[i]) {
        ++diff;
        if (first == a.size()) first = i;
      }
    if (diff == 1)
      return std::string("digit ") + std::to_string(first + 1) + " changed from '" + a[first] + "' to '" + b[first] +
             "'";
    if (diff == 2 && first + 1 < a.size() && a[first] == b[first + 1] && a[first + 1] == b[first])
      return std::string("digits ") + std::to_string(first + 1) + "-" + std::to_string(first + 2) + " swapped ('" +
             a.substr(first, 2) + "' -> '" + b.substr(first, 2) + "')";
    return "";
  }
  const std::string& longer = a.size() > b.size() ? a : b;
  const std::string& shorter = a.size() > b.size() ? b : a;
  if (longer.size() != shorter.size() + 1) return "";
  for (std::size_t i = 0; i < longer.size(); ++i)
    if (longer.substr(0, i) + longer.substr(i + 1) == shorter)
      return std::string(a.size() > b.size() ? "digit '" : "extra digit '") + longer[i] + "' " +
             (a.size() > b.size() ? "dropped" : "inserted") + " at position " + std::to_string(i + 1);
  return "";
}

// The printed value times 10^m (m = -30..30, m != 0) agrees with the computed
// one under `agrees` (full or one digit fewer): a power-of-ten slip.
static std::optional<Slip> power_of_ten_slip(const PrintedValue& p, double c,
                                             bool (PrintedValue::*agrees)(double) const, const char* what) {
  for (int m = -30; m <= 30; ++m) {
    if (m == 0) continue;
    const double scale = std::pow(10.0, m);
    PrintedValue shifted = p;
    shifted.value = p.value * scale;
    shifted.half_unit = p.half_unit * std::abs(scale);
    if ((shifted.*agrees)(c))
      return Slip{"power_of_ten", "printed " + p.text + " is the computed " + doe::format_number(c, p.significant + 1) +
                                      " times 1e" + std::to_string(-m) + what};
  }
  return std::nullopt;
}

std::optional<Slip> find_slip(const PrintedValue& p, double c) {
  if (p.kind != PrintedValue::Kind::exact || !std::isfinite(c)) return std::nullopt;
  if (c != 0.0 && p.value != 0.0) {
    PrintedValue neg = p;
    neg.value = -p.value;
    if (neg.agrees(c))
      return Slip{"sign", "printed " + p.text + " is the computed " + doe::format_number(c, p.significant + 1) +
                              " with its sign flipped"};
    if (auto slip = power_of_ten_slip(p, c, &PrintedValue::agrees, " (a power-of-ten slip)")) return slip;
  }
  if (c != 0.0 && p.value != 0.0)
    if (auto slip = power_of_ten_slip(p, c, &PrintedValue::agrees_to_fewer_digits,
                                      " (a power-of-ten slip; the last digit also differs)"))
      return slip;
  const std::string pd = printed_digits(p.text);
  if (pd.size() >= 3 && c != 0.0 && decimal_exponent(c) == decimal_exponent(p.value) && (c > 0) == (p.value > 0)) {
    // Every single-digit edit that turns the computed digits into the printed ones is listed
    // (e.g. 1.6417 -> 1.647 is a dropped '1', and also 1.642 -> 1.647 a changed digit).
    std::string edits;
    for (int s : {p.significant + 1, p.significant, p.significant - 1}) {
      if (s < 2) continue;
      const std::string edit = single_digit_edit(significant_digits(c, s), pd);
      if (edit.empty()) continue;
      // One digit fewer is only evidence when the extra printed digit is not the last one
      // (a wrong trailing digit is no more than a rounding difference).
      if (s == p.significant - 1 && edit.find("at position " + std::to_string(pd.size())) != std::string::npos)
        continue;
      edits += (edits.empty() ? "" : " or ") + doe::format_number(c, s) + " with " + edit;
    }
    if (!edits.empty())
      return Slip{"digit", "printed " + p.text + " is the computed value with one digit slip: " + edits};
  }
  if (p.agrees_to_fewer_digits(c))
    return Slip{"last_digit", "printed " + p.text + " agrees with the computed " +
                                  doe::format_number(c, p.significant + 1) + " except in its last printed digit"};
  return std::nullopt;
}

}  // namespace ricecal::calibration
