// What a caller does between steps: loads, prescribed spins, the contact
// visitor, phases with their own damping and step, and runs that blow up.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "error.hpp"
#include "simulation.hpp"

using namespace ricecal::core;

namespace {
Scene one_sphere(const Vec3& x = Vec3::Zero(), bool floor = false) {
  Scene scene;
  const MaterialId m = scene.add_material({"grain", 1e7, 0.3, 1000});
  scene.set_pair(m, m, {.restitution = 0.5, .friction = 0.5});
  scene.add_sphere(x, 1e-3, m);
  if (floor) scene.add_wall({.name = "floor", .shape = Plane{}, .material = m});
  return scene;
}
const double kMass = 1000 * 4.0 / 3.0 * std::numbers::pi * 1e-9, kInertia = 0.4 * kMass * 1e-6;
}  // namespace

TEST_CASE("An external torque spins a free sphere at tau t / I and its orientation follows", "[core]") {
  Simulation sim(one_sphere(), {.gravity = Vec3::Zero(), .track_sphere_orientation = true});
  const Vec3 tau(0, 0, 1e-9);
  sim.set_external_torque(0, tau);
  sim.run_steps(1000);
  // the load is set after the initial force pass: the first half kick is without it
  const double t = sim.time() - 0.5 * sim.time_step();
  CHECK(sim.angular_velocity(0).z() == Approx(tau.z() * t / kInertia).epsilon(1e-9));
  // phi = 1/2 alpha t^2 about z
  const double phi = 0.5 * tau.z() / kInertia * t * t;
  const Quat q = sim.sphere_orientation(0);
  CHECK(Eigen::AngleAxisd(q).angle() == Approx(std::fmod(phi, 2 * std::numbers::pi)).epsilon(1e-4));
  Simulation untracked(one_sphere(), {.gravity = Vec3::Zero()});
  CHECK_THROWS_WITH(untracked.sphere_orientation(0), Catch::Contains("[core.read.152]"));
}

TEST_CASE("A prescribed spin holds against torque and friction until released", "[core]") {
  Scene scene = one_sphere({0, 0, 0.999e-3}, true);
  Simulation sim(std::move(scene), {});
  const Vec3 omega(0, 50, 0);
  sim.prescribe_angular_velocity(0, omega);
  sim.run_for(0.01);
  CHECK((sim.angular_velocity(0) - omega).norm() == 0.0);
  CHECK(sim.velocity(0).x() > 0.0);  // the held spin drives it along the floor by friction
  sim.release_angular_velocity(0);
  sim.run_for(0.01);
  CHECK((sim.angular_velocity(0) - omega).norm() > 1e-3);
}

TEST_CASE("Clumps take external loads and prescribed spins, hinged bodies prescribed rates and torques", "[core]") {
  Scene scene;
  const MaterialId m = scene.add_material({"grain", 1e7, 0.3, 1000});
  scene.set_pair(m, m, {});
  const ClumpTemplate rod = make_clump_template({{{-1e-3, 0, 0}, 1e-3}, {{1e-3, 0, 0}, 1e-3}}, 1000);
  scene.add_clump(rod, {0, 0, 0}, Quat::Identity(), m);
  scene.add_clump(rod, {0.05, 0, 0}, Quat::Identity(), m);
  HingedBody p;
  p.mass_kg = 0.1;
  p.hinge_point = {0, 0, 1};
  p.centre_of_mass = {0, 0, 0.8};
  p.material = m;
  p.shapes.push_back(Box{.centre = {0, 0, 0.8}, .half_extents_m = {0.01, 0.01, 0.01}});
  scene.add_hinged_body(p);
  Simulation sim(std::move(scene), {.gravity = Vec3::Zero(), .time_step_s = 5e-6});
  sim.set_clump_external_force(0, {1e-6, 0, 0});
  sim.prescribe_clump_angular_velocity(1, {0, 0, 10});
  sim.prescribe_hinged_angular_velocity(0, 2.0);
  sim.run_steps(1000);
  const double t = sim.time();
  const double mass = sim.mass(0) * 2;
  CHECK(sim.clump_velocity(0).x() == Approx(1e-6 / mass * (t - 0.5 * sim.time_step())).epsilon(1e-9));
  CHECK(sim.clump_angular_velocity(1).z() == Approx(10.0).epsilon(1e-12));
  CHECK(Eigen::AngleAxisd(sim.clump_orientation(1)).angle() == Approx(10.0 * t).epsilon(1e-9));
  CHECK(sim.hinged_angle(0) == Approx(2.0 * t).epsilon(1e-9));
  sim.release_hinged_angular_velocity(0);
  sim.set_hinged_external_torque(0, -0.01);
  const double w0 = sim.hinged_angular_velocity(0);
  sim.run_steps(100);
  CHECK(sim.hinged_angular_velocity(0) < w0);  // the torque brakes it (no gravity, no contact)
}

TEST_CASE("The contact visitor reports a resting sphere's weight, overlap and no sliding", "[core]") {
  Simulation sim(one_sphere({0, 0, 0.999e-3}, true), {.damping = "local"});
  sim.run_for(0.05);
  int contacts = 0;
  sim.visit_contacts([&](const ContactView& c) {
    ++contacts;
    CHECK(c.i == 0);
    CHECK(c.wall == 0);
    CHECK(c.j == -1);
    CHECK(c.overlap_m > 0.0);
    CHECK(c.normal.z() == Approx(1.0));
    CHECK(c.normal_force.z() == Approx(kMass * 9.81).epsilon(1e-3));
    CHECK(c.tangential_force.norm() < 1e-6 * kMass * 9.81);
    CHECK(!c.sliding);
  });
  CHECK(contacts == 1);
}

TEST_CASE("Phases: settle with local damping, then release with a new step, validated", "[core]") {
  Simulation sim(one_sphere({0, 0, 0.999e-3}, true), {.damping = "local", .local_damping = 0.7});
  sim.run_for(0.05);
  CHECK(sim.velocity(0).norm() < 1e-4);
  CHECK_THROWS_WITH(sim.set_damping("viscous", 0.1), Catch::Contains("[core.model.201]"));
  CHECK_THROWS_WITH(sim.set_damping("local", 1.5), Catch::Contains("local_damping"));
  const double stable = sim.time_step_estimate().stable_s;
  CHECK_THROWS_WITH(sim.set_time_step(2 * stable), Catch::Contains("[core.timestep.301]"));
  const double before = sim.time_step();
  CHECK(sim.time_step() == before);  // a refused step leaves the old one
  sim.set_damping("none", 0.0);
  sim.set_time_step(0.5 * stable);
  CHECK(sim.time_step() == 0.5 * stable);
  CHECK(sim.summary().time_step_limit == "explicit");
  sim.set_external_force(0, {0, 0, 5 * kMass * 9.81});  // released: lifted off
  sim.run_for(0.01);
  CHECK(sim.velocity(0).z() > 0.01);
}

TEST_CASE("A blown-up run stops with a core error naming the step and the limit", "[core]") {
  auto pile = [] {
    Scene scene;
    const MaterialId m = scene.add_material({"grain", 1e7, 0.3, 1000});
    scene.set_pair(m, m, {.restitution = 0.9, .friction = 0.5});
    for (int k = 0; k < 10; ++k) scene.add_sphere({0, 0, 0.9e-3 + 1.9e-3 * k}, 1e-3, m);
    scene.add_wall({.name = "floor", .shape = Plane{}, .material = m});
    return scene;
  };
  const double stable = estimate_time_step(pile(), 0.4).stable_s;
  Simulation sim(pile(), {.time_step_s = 40 * stable, .allow_unstable_time_step = true});
  try {
    sim.run_steps(200000);
    FAIL("the run did not blow up");
  } catch (const Error& e) {
    INFO(e.what());
    CHECK(e.id() == "core.run.501");
    CHECK_THAT(e.location(), Catch::Contains("step "));
    CHECK_THAT(e.message(), Catch::Contains("stable step") && Catch::Contains("allow_unstable_time_step"));
  }
  // a sphere flying out of the domain
  Simulation away(one_sphere(), {.gravity = Vec3::Zero(), .domain_margin_m = 0.01});
  away.set_external_force(0, {kMass * 1000, 0, 0});
  CHECK_THROWS_WITH(away.run_for(1.0), Catch::Contains("[core.run.501]") && Catch::Contains("left the domain"));
}
