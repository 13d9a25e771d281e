#include "calibration/study/units.hpp"

#include <array>
#include <utility>

namespace ricecal::calibration {

namespace {
// Alphabetical; SI units and dimensionless ones are 1.
constexpr std::array<std::pair<const char*, double>, 30> kUnits{{
    {"", 1.0},      {"%", 1.0},     {"1", 1.0},     {"GPa", 1e9},  {"MPa", 1e6},
    {"N", 1.0},     {"N/m", 1.0},   {"N/m2", 1.0},  {"N/m3", 1.0}, {"N/m^3", 1.0},
    {"N/mm", 1e3},  {"N/mm2", 1e6}, {"N/mm3", 1e9}, {"Pa", 1.0},   {"cm", 1e-2},
    {"deg", 1.0},   {"g", 1e-3},    {"g/cm3", 1e3}, {"kPa", 1e3},  {"kg", 1.0},
    {"kg/m3", 1.0}, {"m", 1.0},     {"m/s", 1.0},   {"mm", 1e-3},  {"mm/min", 1.0 / 60000.0},
    {"mm/s", 1e-3}, {"ms", 1e-3},   {"rad", 1.0},   {"s", 1.0},    {"um", 1e-6},
}};
}  // namespace

std::optional<double> si_multiplier(const std::string& unit) {
  for (const auto& [name, factor] : kUnits)
    if (unit == name) return factor;
  return std::nullopt;
}

std::vector<std::string> known_units() {
  std::vector<std::string> v;
  for (const auto& u : kUnits)
    if (u.first[0]) v.emplace_back(u.first);
  return v;
}

}  // namespace ricecal::calibration
