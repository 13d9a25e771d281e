// The table of physical effects: one row per effect, alphabetical. Each row
// points at the effect's file in effects/ (NAME.cpp defines NAME_effect()).
#include "sims/effects/effect.hpp"

#include <array>

namespace ricecal::sims {

const Effect& loading_rate_effect();
const Effect& moisture_effect();

std::span<const Effect* const> effects() {
  static const std::array<const Effect*, 2> kEffects{{
      &loading_rate_effect(),
      &moisture_effect(),
  }};
  return kEffects;
}

const Effect* find_effect(const std::string& name) {
  for (const Effect* e : effects())
    if (name == e->name) return e;
  return nullptr;
}

}  // namespace ricecal::sims
