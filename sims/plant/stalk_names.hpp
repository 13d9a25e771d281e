#pragma once
// Stalk name -> its Part and its Table A7 bond class.
#include "sims/plant/bond_classes.hpp"
#include "sims/plant/plant_geometry.hpp"

#include <string>

namespace ricecal::sims::detail {

inline bool is_stalk(const std::string& s) {
  return s == "primary_stalk" || s == "secondary_stalk" || s == "tertiary_stalk";
}
inline Part stalk_part(const std::string& s) {
  return s == "primary_stalk"     ? Part::primary_stalk
         : s == "secondary_stalk" ? Part::secondary_stalk
                                  : Part::tertiary_stalk;
}
inline BondClass stalk_bond_class(const std::string& s) {
  return s == "primary_stalk"     ? BondClass::primary_stalks
         : s == "secondary_stalk" ? BondClass::secondary_stalks
                                  : BondClass::tertiary_stalks;
}

}  // namespace ricecal::sims::detail
