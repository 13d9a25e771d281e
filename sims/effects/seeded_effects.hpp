#pragma once
// Which effects, at which values, make a run follow /run/seed: the effects that draw per bond
// from the seed (bond_strength_scatter: only with a scatter, inverse_weibull_modulus > 0; its
// scale_ratio alone scales every bond alike). An effect that draws from the seed adds its row
// to the table in seeded_effects.cpp. Read by the tests' seed declarations
// (lab/virtual_test_registry.cpp).
#include "sims/effects/effect.hpp"

namespace ricecal::sims {

// Some active effect draws from /run/seed at its values.
bool draws_from_seed(const ActiveEffects& effects);

}  // namespace ricecal::sims
