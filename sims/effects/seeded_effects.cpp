#include "sims/effects/seeded_effects.hpp"

#include <array>

namespace ricecal::sims {
namespace {

struct SeededEffect {
  const char* name;
  bool (*draws)(const EffectValues&);  // at these values the effect draws from /run/seed
};

// Alphabetical; one row per effect whose hooks read their `seed` argument.
const std::array<SeededEffect, 1> kSeeded{{
    {"bond_strength_scatter", [](const EffectValues& v) { return v["inverse_weibull_modulus"] > 0; }},
}};

}  // namespace

bool draws_from_seed(const ActiveEffects& effects) {
  for (const SeededEffect& s : kSeeded)
    if (const EffectValues* v = effects.find(s.name); v && s.draws(*v)) return true;
  return false;
}

}  // namespace ricecal::sims
