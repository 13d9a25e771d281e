// The table of physical effects: one row per effect, alphabetical. Each row
// points at the effect's file in effects/ (NAME.cpp defines NAME_effect()).
#include "sims/effects/effect.hpp"

#include <array>

namespace ricecal::sims {

const Effect& air_drag_effect();
const Effect& bond_plasticity_effect();
const Effect& bond_strength_scatter_effect();
const Effect& loading_rate_effect();
const Effect& moisture_effect();
const Effect& node_stiffening_effect();
const Effect& pivot_friction_effect();
const Effect& stalk_taper_effect();

std::span<const Effect* const> effects() {
  static const std::array<const Effect*, 8> kEffects{{
      &air_drag_effect(),
      &bond_plasticity_effect(),
      &bond_strength_scatter_effect(),
      &loading_rate_effect(),
      &moisture_effect(),
      &node_stiffening_effect(),
      &pivot_friction_effect(),
      &stalk_taper_effect(),
  }};
  return kEffects;
}

const Effect* find_effect(const std::string& name) {
  for (const Effect* e : effects())
    if (name == e->name) return e;
  return nullptr;
}

}  // namespace ricecal::sims
