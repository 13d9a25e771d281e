#include "stack_test.hpp"

#include <catch2/catch.hpp>

using namespace ricecal::sims;

TEST_CASE("The repose angle is the slope of the least-squares line through the heap's flank", "[sims]") {
  // A cone of 30 deg on a one-layer bed (layer 1 mm): z = 1 mm + (20 mm - r) tan 30.
  std::vector<SurfacePoint> cone;
  for (int i = 0; i < 40; ++i) {
    const double r = i * 1e-3;
    cone.push_back({r, 1e-3 + std::max(0.0, 20e-3 - r) * std::tan(M_PI / 6)});
  }
  CHECK(repose_angle_deg(cone, 1e-3) == Approx(30.0).epsilon(1e-9));
  std::vector<SurfacePoint> flat{{0, 1e-3}, {1e-3, 1e-3}, {2e-3, 1.2e-3}};
  CHECK(repose_angle_deg(flat, 1e-3) == 0.0);
}

namespace {
// 200 spheres of 4 mm (grain material, E lowered to 28.7 MPa for a 3x larger
// step) in a 24 mm tube lifted at 0.1 m/s.
double angle(double mu, double mu_roll) {
  StackOptions o = StackOptions::article("grain-grain");
  o.particle = "sphere";
  o.sphere_diameter_m = 0.004;
  o.grains = 200;
  o.tube_diameter_m = 0.024;
  o.lift_start_s = 0.15;
  o.duration_s = 0.8;
  MaterialSet m = MaterialSet::article();
  m.materials["grain"].youngs_modulus_Pa = 2.87e7;
  for (const char* pair : {"grain-grain", "acrylic-grain"}) {
    m.contacts[pair].static_friction = mu;
    m.contacts[pair].rolling_friction = mu_roll;
  }
  RunOptions run;
  run.rolling_model = "epsd";
  return run_stack(o, PlantOptions::article(), m, run).repose_angle_deg;
}
}  // namespace

TEST_CASE("Frictionless spheres leave the tube flat; the repose angle rises with friction", "[sims]") {
  const double a0 = angle(0.0, 0.0), a1 = angle(0.5, 0.3), a2 = angle(0.9, 0.6);
  INFO("angles " << a0 << " " << a1 << " " << a2);
  CHECK(a0 < 2.0);
  CHECK(a1 > a0 + 3.0);
  CHECK(a2 > a1);
}
