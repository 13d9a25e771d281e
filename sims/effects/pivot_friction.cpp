// pivot_friction: dry friction at the pendulum's pivot.
//
// The seed article's pendulum (Section 2.6.1) swings on a bearing it treats
// as frictionless. A real pivot (a ball bearing or a pin) carries a friction
// torque nearly independent of speed (Coulomb; rolling bearings: T = mu_b
// F_r d / 2, SKF General Catalogue "Friction"): T_f opposes the swing,
//   I theta'' = -m g L sin(theta) - T_f sgn(theta'),
// from the release to the end of the run. Honoured by threshing (the free
// swing to the plants is integrated with it, and the DEM pendulum carries
// it). Absent: T_f = 0.
#include "sims/effects/effect.hpp"

#include <array>

namespace ricecal::sims {
namespace {
const std::array<EffectParameter, 1> kParameters{{
    {"friction_torque_N_m", "N m", closed(0, 0.5), 0.0, "T_f: friction torque at the pivot, opposing the swing"},
}};
const std::array<const char*, 0> kCovariates{};
const std::array<const char*, 1> kTests{{"threshing"}};

double torque(const EffectValues& v, const PendulumState&) { return v["friction_torque_N_m"]; }
}  // namespace

const Effect& pivot_friction_effect() {
  static const Effect e{
      "pivot_friction",
      "Dry (Coulomb) friction at the pendulum's pivot: a torque friction_torque_N_m opposing the swing from its "
      "release, I theta'' = -m g L sin(theta) - T_f sgn(theta'); the pendulum reaches the plants slower.",
      EffectKind::dem,
      kParameters,
      kCovariates,
      kTests,
      nullptr,
      nullptr,
      nullptr,
      torque};
  return e;
}

}  // namespace ricecal::sims
