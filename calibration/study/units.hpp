#pragma once
// Factor units at the JSON boundary (DESIGN.md §3: SI inside). A factor is
// written in the unit people read ("MPa", "mm"); the simulator's settings are
// SI ("sigma_c_Pa", "radius_m"). The multiplier from a unit to SI comes from
// this one table; a unit it does not know needs an explicit "to_setting".
#include <optional>
#include <string>
#include <vector>

namespace ricecal::calibration {

// SI multiplier of `unit` ("MPa" -> 1e6, "mm" -> 1e-3, "N/m3" -> 1), or nullopt when unknown.
std::optional<double> si_multiplier(const std::string& unit);

// The units the table knows, for error messages.
std::vector<std::string> known_units();

}  // namespace ricecal::calibration
