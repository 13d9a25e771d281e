// air_drag: quadratic air drag on the pendulum's arm and head.
//
// The pendulum's head moves at up to ~1.2 m/s (45 deg release, 0.25 m arm);
// air resists it with the quadratic drag F = rho C_d A v^2 / 2 (Reynolds
// number ~4e3 for a 20 mm cylinder: C_d ~ 1, Hoerner, Fluid-Dynamic Drag,
// ch. 3). The head at radius L (v = L theta') and the arm (a strip of drag
// area per length c_a, v = r theta') give the torque
//   T_d = rho / 2 (C_d A L^3 + c_a L^4 / 4) theta'^2,
// opposing the swing. Honoured by threshing (the free swing to the plants is
// integrated with it, and the DEM pendulum carries it). Absent: C_d A = c_a = 0.
#include "sims/effects/effect.hpp"

#include <array>

namespace ricecal::sims {
namespace {
const std::array<EffectParameter, 3> kParameters{{
    {"head_drag_area_m2", "m^2", closed(0, 0.05), 0.0, "C_d A: drag coefficient x frontal area of the head"},
    {"arm_drag_area_per_length_m", "m", closed(0, 0.1), 0.0, "c_a: C_d x width of the arm (drag area per length)"},
    {"air_density_kg_m3", "kg/m^3", closed(0.5, 1.5), 1.204, "rho: air density (absent: 20 C at sea level)"},
}};
const std::array<const char*, 0> kCovariates{};
const std::array<const char*, 1> kTests{{"threshing"}};

double torque(const EffectValues& v, const PendulumState& s) {
  const double L = s.arm_length_m, w = s.angular_velocity_rad_s;
  return 0.5 * v["air_density_kg_m3"] *
         (v["head_drag_area_m2"] * L * L * L + v["arm_drag_area_per_length_m"] * L * L * L * L / 4) * w * w;
}
}  // namespace

const Effect& air_drag_effect() {
  static const Effect e{
      "air_drag",
      "Quadratic air drag on the pendulum's head and arm: the torque rho / 2 (C_d A L^3 + c_a L^4 / 4) theta'^2 "
      "opposes the swing (C_d ~ 1 for the head's cylinder at Re ~ 4e3, Hoerner ch. 3); the pendulum reaches the "
      "plants slower.",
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
