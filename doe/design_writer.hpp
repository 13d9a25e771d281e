#pragma once
// A design as a table for people and programs, in run order (standard order when the
// design has none):
//   CSV   run,std,<factor names...>            one line per run
//   JSON  {"format": "ricecal-design/1", "kind", "factors": [{name, unit, low, high}],
//          "runs": {"units", "levels"}, "std_order", "seed" (when randomised),
//          "centre_points", "notes"} — "runs" can be pasted into an analyze-file.
// Levels in actual units at coded −1 and +1 are the factor's low and high exactly as
// the user gave them (no centre ± half-range round-off: 36.1, not 36.099999999999994);
// numbers are written in the shortest form that reads back to the same double.
#include <string>

#include "doe/design.hpp"
#include "doe/design_by_name.hpp"

namespace ricecal::doe {

enum class LevelUnits { coded, actual };

// `spec` is the spec the design was made from (make_design): its factor levels are
// echoed, and its seed is written with a randomised design.
std::string design_csv(const Design& design, const DesignSpec& spec, LevelUnits units);
std::string design_json(const Design& design, const DesignSpec& spec, LevelUnits units);

}  // namespace ricecal::doe
