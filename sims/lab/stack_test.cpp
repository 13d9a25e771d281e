#include "sims/lab/stack.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

using namespace ricecal::sims;

TEST_CASE("The repose angle is the slope of the least-squares line through the heap's flank", "[sims]") {
  // A cone of 30 deg on a one-layer bed (layer 1 mm): z = 1 mm + (20 mm - r) tan 30.
  std::vector<SurfacePoint> cone;
  for (int i = 0; i < 40; ++i) {
    const double r = i * 1e-3;
    cone.push_back({r, 1e-3 + std::max(0.0, 20e-3 - r) * std::tan(std::numbers::pi / 6)});
  }
  CHECK(repose_angle_deg(cone, 1e-3) == Approx(30.0).epsilon(1e-9));
  std::vector<SurfacePoint> flat{{0, 1e-3}, {1e-3, 1e-3}, {2e-3, 1.2e-3}};
  CHECK(repose_angle_deg(flat, 1e-3) == 0.0);
  // A cliff: one point at the top and the rest on the bed is not a 0 deg heap.
  const std::vector<SurfacePoint> cliff{{0.0, 0.02}, {0.001, 0.001}, {0.002, 0.001}};
  CHECK(std::isnan(repose_angle_deg(cliff, 1e-3)));
  CHECK(fit_heap(cliff, 1e-3).reason.find("column or a cliff") != std::string::npos);
}

TEST_CASE("A plateau ending in a cliff is not measurable, with the reason, instead of the plateau's tilt", "[sims]") {
  // The profile of studies/sims/stack-stalk-stalk-check.json (3 mm pieces' layer): the pieces stay in the
  // 16 mm box as a 15-17 mm plateau and the surface drops to the bed within one bin. Three plateau points lie
  // in the flank band (4.4-15.8 mm), and their fit gave 4.8 deg.
  const std::vector<SurfacePoint> p{{1.5e-3, 15.6e-3},  {4.5e-3, 17.2e-3},  {7.5e-3, 17.1e-3}, {10.5e-3, 16.8e-3},
                                    {13.5e-3, 15.1e-3}, {16.5e-3, 14.0e-3}, {19.5e-3, 2.8e-3}, {22.5e-3, 2.7e-3},
                                    {34.5e-3, 3.0e-3},  {37.5e-3, 3.0e-3},  {40.5e-3, 2.6e-3}};
  const HeapFit f = fit_heap(p, 3e-3);
  CHECK(!f.measurable);
  CHECK(f.flank_points == 3);
  CHECK(f.reason.find("plateau ending in a cliff") != std::string::npos);
  CHECK(std::isnan(repose_angle_deg(p, 3e-3)));
  // The same heap with a flank that spans its heights is measured.
  std::vector<SurfacePoint> slope = p;
  slope[6].z_m = 11e-3, slope[7].z_m = 8e-3, slope[8].z_m = 5e-3;
  slope[8].r_m = 25.5e-3;
  CHECK(fit_heap(slope, 3e-3).measurable);
  // A surface that rises away from the container is not a heap's flank.
  std::vector<SurfacePoint> rising;
  for (int i = 0; i < 10; ++i) rising.push_back({i * 1e-3, 1e-3 + i * 1e-3});
  CHECK(fit_heap(rising, 1e-3).reason.find("does not fall away") != std::string::npos);
}

namespace {
// The spheres of the tube and box checks: grain material with E lowered to
// 28.7 MPa (a larger step), the given friction with itself and the acrylic.
MaterialSet soft_spheres(double mu, double mu_roll) {
  MaterialSet m = MaterialSet::article();
  m.materials["grain"].youngs_modulus_Pa = 2.87e7;
  for (const char* pair : {"grain-grain", "acrylic-grain"}) {
    m.contacts[pair].static_friction = mu;
    m.contacts[pair].rolling_friction = mu_roll;
  }
  return m;
}
// 10 steps per contact: a heap's angle is set by friction and rolling resistance in lasting contacts, not by the
// restitution of the fill's impacts, and core's default 100 (restitution within 1 % down to e = 0.1) puts these
// soft spheres' step 8x below the stable one (1.6e-6 vs 1.3e-5 s). With 10 the stable step governs again.
// Measured on studies/sims/stack-spheres-check.json: 17.0 / 20.3 deg (seeds 1 / 2) at 10, 14.5 / 16.5 deg at
// 100, a shift inside the seed scatter these tests allow for.
constexpr double kHeapStepsPerContact = 10;
RunOptions epsd_run() {
  RunOptions run;
  run.rolling_model = "epsd";
  run.steps_per_contact = kHeapStepsPerContact;
  return run;
}
}  // namespace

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
  return run_stack(o, PlantOptions::article(), soft_spheres(mu, mu_roll), epsd_run()).repose_angle_deg;
}
}  // namespace

// The 200-sphere heap of the tube scatters by +-7 deg with the seed at high
// friction (14-29 deg at mu = 0.9 over seeds 1-3), so this test checks only
// flat vs standing; the monotone rise with friction is checked in the box.
TEST_CASE("Frictionless spheres leave the tube flat and with friction a heap stands", "[sims]") {
  const double a0 = angle(0.0, 0.0), a1 = angle(0.5, 0.3), a2 = angle(0.9, 0.6);
  INFO("angles " << a0 << " " << a1 << " " << a2);
  CHECK(a0 < 2.0);
  CHECK(a1 > a0 + 3.0);
  CHECK(a2 > a0 + 3.0);
}

namespace {
// The box of the stalk tests, scaled down: 40 x 20 x 40 mm, 300 single 4 mm
// spheres (E lowered to 28.7 MPa for a larger step), end wall lifted at 0.1 m/s.
StackResult box_of_spheres(double mu, double mu_roll) {
  StackOptions o = StackOptions::article("grain-stalk");
  o.segments = 0;
  o.grains = 300;
  o.particle = "sphere";
  o.sphere_diameter_m = 0.004;
  o.box_length_m = 0.04;
  o.box_width_m = 0.02;
  o.box_height_m = 0.04;
  o.lift_start_s = 0.15;
  o.duration_s = 1.0;
  return run_stack(o, PlantOptions::article(), soft_spheres(mu, mu_roll), epsd_run());
}
}  // namespace

TEST_CASE("In the box with a lifted end wall, frictionless spheres spread flat and the angle rises with friction",
          "[sims]") {
  // Measured (seeds 1, 2): mu 0.15 -> 16-18 deg, 0.3 -> 25-28, 0.6 -> 29-31; seed scatter ~2.5 deg.
  const StackResult r0 = box_of_spheres(0.0, 0.0), r1 = box_of_spheres(0.15, 0.075), r2 = box_of_spheres(0.6, 0.3);
  const double a0 = r0.repose_angle_deg, a1 = r1.repose_angle_deg, a2 = r2.repose_angle_deg;
  INFO("angles " << a0 << " " << a1 << " " << a2);
  CHECK(r0.particles == 300);
  CHECK(a0 < 2.0);
  CHECK(a1 > a0 + 5.0);
  CHECK(a2 > a1 + 5.0);
  // The material ran out through the opened end (profile beyond x = box length).
  CHECK(r1.profile.back().r_m > 0.04);
}

TEST_CASE(
    "The grain-stalk box test runs with rigid stalk pieces and 5-sphere grains from the factory and gives a finite "
    "angle",
    "[sims]") {
  // A coarse secondary stalk (rings of 6 spheres of 1 mm on a 2 mm circle)
  // cut into 6 mm pieces, 12 pieces and 60 grains in a 24 x 16 x 30 mm box.
  PlantOptions plant = PlantOptions::article();
  StalkOptions& st = plant.secondary_stalk;
  st.spheres_per_ring = 6;
  st.sphere_diameter_m = 0.001;
  st.ring_circle_diameter_m = 0.002;
  st.rings = 251;
  st.length_m = 0.251;
  StackOptions o = StackOptions::article("grain-stalk");
  o.segments = 12;
  o.grains = 60;
  o.segment_length_m = 0.006;
  o.box_length_m = 0.024;
  o.box_width_m = 0.016;
  o.box_height_m = 0.03;
  o.lift_start_s = 0.15;
  o.duration_s = 0.5;
  o.fill = "factory";
  o.factory_height_m = 0.005;
  MaterialSet m = MaterialSet::article();
  m.materials["grain"].youngs_modulus_Pa = 2.87e7;
  const StackResult r = run_stack(o, plant, m, epsd_run());
  INFO("angle " << r.repose_angle_deg);
  CHECK(r.particles == 72);
  CHECK(std::isfinite(r.repose_angle_deg));
  CHECK(r.repose_angle_deg > 5.0);
  CHECK(r.repose_angle_deg < 60.0);
}

namespace {
std::string stack_error(const nlohmann::json& j, const std::string& kind = "stalk-stalk") {
  try {
    const StackOptions o = stack_options_from_json(j, "/stack", StackOptions::article(kind));
    run_stack(o, PlantOptions::article(), MaterialSet::article(), RunOptions{});
  } catch (const std::exception& e) {
    return e.what();
  }
  return "no error";
}
}  // namespace

TEST_CASE("Bad stack settings are errors naming the JSON path", "[sims]") {
  CHECK_THAT(stack_error({{"kind", "pile"}}),
             Catch::Contains("/stack/kind") && Catch::Contains("is not one of grain-grain"));
  CHECK_THAT(stack_error({{"lift_speed_m_s", -0.1}}), Catch::Contains("/stack/lift_speed_m_s"));
  CHECK_THAT(stack_error({{"box_width_m", 0.01}}),
             Catch::Contains("/stack/box_width_m") && Catch::Contains("smaller than a particle"));
  CHECK_THAT(stack_error({{"tube_diameter_m", 0.005}}, "grain-grain"),
             Catch::Contains("/stack/tube_diameter_m") && Catch::Contains("narrower than a particle"));
  CHECK_THAT(stack_error({{"fill", "poured"}}), Catch::Contains("/stack/fill"));
  CHECK_THAT(stack_error({{"grains", 0}, {"segments", 0}}, "grain-stalk"),
             Catch::Contains("/stack/grains") && Catch::Contains("no particles"));
}
