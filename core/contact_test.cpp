// Validation of the Hertz-Mindlin contact and the rolling-resistance laws
// against analytic solutions.
#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

#include "error.hpp"
#include "simulation.hpp"

using namespace ricecal::core;

namespace {

// Two equal spheres approaching head on, no gravity.
struct Impact {
  double v_in_rel = 0.0, v_out_rel = 0.0, duration = 0.0, peak_force = 0.0;
};

Impact head_on(double restitution, double speed, double fraction = 0.25) {
  Scene scene;
  const MaterialId m = scene.add_material({"glass", 1e8, 0.3, 2500});
  scene.set_pair(m, m, {.restitution = restitution, .friction = 0.0});
  const double r = 1e-3;
  scene.add_sphere({-r - 1e-5, 0, 0}, r, m, {speed, 0, 0});
  scene.add_sphere({r + 1e-5, 0, 0}, r, m, {-speed, 0, 0});
  Simulation sim(std::move(scene), {.gravity = Vec3::Zero(), .auto_step_fraction = fraction});
  Impact out;
  out.v_in_rel = 2.0 * speed;
  bool started = false;
  double t_start = 0.0, t_end = 0.0;
  double gap_prev = (sim.position(1) - sim.position(0)).norm() - 2 * r;
  for (int k = 0; k < 200000; ++k) {
    sim.step();
    const double gap = (sim.position(1) - sim.position(0)).norm() - 2 * r;
    // interpolate the instants the gap crosses zero
    if (!started && gap < 0.0) started = true, t_start = sim.time() - sim.time_step() * gap / (gap - gap_prev);
    if (started) out.peak_force = std::max(out.peak_force, sim.force(0).norm());
    if (started && gap >= 0.0) {
      t_end = sim.time() - sim.time_step() * gap / (gap - gap_prev);
      break;
    }
    gap_prev = gap;
  }
  out.duration = t_end - t_start;
  out.v_out_rel = sim.velocity(1).x() - sim.velocity(0).x();
  return out;
}

}  // namespace

TEST_CASE("Two-sphere Hertz impact lasts and peaks as the analytic solution within 2 %", "[core]") {
  const double speed = 0.5, r = 1e-3, e_mod = 1e8, nu = 0.3, rho = 2500;
  const Impact hit = head_on(1.0, speed);
  const double pi = std::numbers::pi;
  const double m_star = 0.5 * rho * 4.0 / 3.0 * pi * r * r * r, r_star = 0.5 * r;
  const double e_star = e_mod / (2.0 * (1.0 - nu * nu));
  const double v = 2.0 * speed;
  // Hertz (Johnson 1985, sec. 11.4): delta_max from energy, duration = 2 delta_max/v * int_0^1 (1-x^{5/2})^{-1/2} dx
  const double k = 4.0 / 3.0 * e_star * std::sqrt(r_star);
  const double delta_max = std::pow(15.0 * m_star * v * v / (16.0 * e_star * std::sqrt(r_star)), 0.4);
  const double integral = 0.4 * std::tgamma(0.4) * std::tgamma(0.5) / std::tgamma(0.9);
  const double duration = 2.0 * delta_max / v * integral;
  const double peak = k * std::pow(delta_max, 1.5);
  CHECK(hit.duration == Approx(duration).epsilon(0.02));
  CHECK(hit.peak_force == Approx(peak).epsilon(0.02));
  CHECK(hit.v_out_rel == Approx(hit.v_in_rel).epsilon(1e-3));  // e = 1: elastic
}

TEST_CASE("The restitution coefficient is reproduced within 1 % for e = 0.1 ... 0.9", "[core]") {
  // dt = 0.05 Rayleigh time (auto fraction 0.125 of the 0.4-Rayleigh limit). The damping
  // law itself gives e exactly (its ODE, integrated finely); what remains is time discretisation.
  for (double e : {0.1, 0.3, 0.5, 0.7, 0.9}) {
    const Impact hit = head_on(e, 0.5, 0.125);
    INFO("e = " << e << ", measured " << hit.v_out_rel / hit.v_in_rel);
    CHECK(hit.v_out_rel / hit.v_in_rel == Approx(e).epsilon(0.01));
  }
}

namespace {

// A flat 2 x 2 clump on a plane under gravity tilted by theta; returns the
// down-slope velocity after `time` seconds.
double slide_velocity(double theta, double mu, double time) {
  Scene scene;
  const MaterialId m = scene.add_material({"block", 1e7, 0.3, 1000});
  scene.set_pair(m, m, {.restitution = 0.2, .friction = mu});
  const double r = 1e-3;
  std::vector<ClumpSphere> square;
  for (double x : {-r, r})
    for (double y : {-r, r}) square.push_back({{x, y, 0}, r});
  Quat design_to_body;
  const ClumpTemplate shape = make_clump_template(square, 1000, {}, &design_to_body);
  const double g = 9.81;
  // equilibrium overlap of each sphere under a quarter of the weight, so it starts at rest
  const double e_star = 1e7 / (2 * (1 - 0.09));
  const double delta =
      std::pow(shape.mass_kg * g * std::cos(theta) / 4 / (4.0 / 3.0 * e_star * std::sqrt(r)), 2.0 / 3.0);
  scene.add_clump(shape, {0, 0, r - delta}, design_to_body.conjugate(), m);
  scene.add_wall({.name = "incline", .shape = Plane{}, .material = m});
  Simulation sim(std::move(scene), {.gravity = g * Vec3(std::sin(theta), 0, -std::cos(theta))});
  sim.run_for(time);
  return sim.clump_velocity(0).x();
}

}  // namespace

TEST_CASE("A block on an incline stays below tan(theta) = mu and slides above it", "[core]") {
  const double mu = 0.5, theta_c = std::atan(mu), g = 9.81, t = 0.05;
  const double below = slide_velocity(0.97 * theta_c, mu, t);
  CHECK(std::abs(below) < 1e-4);  // at rest (elastic creep only): << the 0.01 m/s it would reach sliding freely
  // above: slides with a = g (sin theta - mu cos theta), measured after the first 20 ms
  // (the start from a guessed equilibrium overlap rings the contacts briefly)
  const double theta = 1.03 * theta_c;
  const double acceleration = (slide_velocity(theta, mu, t) - slide_velocity(theta, mu, 0.02)) / (t - 0.02);
  CHECK(acceleration == Approx(g * (std::sin(theta) - mu * std::cos(theta))).epsilon(0.02));
}

TEST_CASE("Rolling friction (cdt) stops a rolling sphere at the analytic distance within 5 %", "[core]") {
  Scene scene;
  const MaterialId m = scene.add_material({"ball", 1e7, 0.3, 1000});
  const double mu_r = 0.1, r = 1e-3, v0 = 0.05, g = 9.81;
  scene.set_pair(m, m, {.restitution = 0.5, .friction = 0.8, .rolling_friction = mu_r});
  const double mass = 1000 * 4.0 / 3.0 * std::numbers::pi * r * r * r;
  const double e_star = 1e7 / (1 - 0.09);
  const double delta = std::pow(mass * g / (4.0 / 3.0 * e_star * std::sqrt(r)), 2.0 / 3.0);
  scene.add_sphere({0, 0, r - delta}, r, m, {v0, 0, 0}, {0, v0 / r, 0});
  scene.add_wall({.name = "floor", .shape = Plane{}, .material = m});
  Simulation sim(std::move(scene), {.rolling_model = "cdt"});
  // rolling without slip: (m + I/r^2) a = -mu_r m g  ->  a = -mu_r g / 1.4 (cdt torque mu_r F_n R*, R* = r)
  const double distance = 1.4 * v0 * v0 / (2.0 * mu_r * g);
  while (sim.velocity(0).x() > 0.0 && sim.time() < 1.0) sim.step();
  CHECK(sim.position(0).x() == Approx(distance).epsilon(0.05));
}

TEST_CASE("Rolling friction (epsd) also brings a rolling sphere to rest", "[core]") {
  Scene scene;
  const MaterialId m = scene.add_material({"ball", 1e7, 0.3, 1000});
  const double r = 1e-3, v0 = 0.05;
  scene.set_pair(m, m, {.restitution = 0.5, .friction = 0.8, .rolling_friction = 0.1});
  scene.add_sphere({0, 0, r * 0.999}, r, m, {v0, 0, 0}, {0, v0 / r, 0});
  scene.add_wall({.name = "floor", .shape = Plane{}, .material = m});
  Simulation sim(std::move(scene), {.rolling_model = "epsd", .epsd_viscous_damping = 0.3});
  sim.run_for(0.3);
  CHECK(std::abs(sim.velocity(0).x()) < 1e-3 * v0);
  const double distance = 1.4 * v0 * v0 / (2.0 * 0.1 * 9.81);
  CHECK(sim.position(0).x() == Approx(distance).epsilon(0.1));  // plastic rolling: same limit torque as cdt
}

TEST_CASE("A pair table entry the chosen rolling model ignores is refused, naming both", "[core]") {
  Scene scene;
  const MaterialId m = scene.add_material({"ball", 1e7, 0.3, 1000});
  scene.set_pair(m, m, {.rolling_friction = 0.1});
  scene.add_sphere({0, 0, 0}, 1e-3, m);
  try {
    Simulation sim(std::move(scene), {});
    FAIL("no error");
  } catch (const Error& e) {
    CHECK(e.id() == "core.model.204");
    CHECK_THAT(e.what(), Catch::Contains("('ball', 'ball')") && Catch::Contains("rolling model 'none'"));
  }
}

TEST_CASE("A missing pair of materials is refused at setup", "[core]") {
  Scene scene;
  const MaterialId a = scene.add_material({"grain", 1e7, 0.3, 1000});
  const MaterialId b = scene.add_material({"steel", 2e11, 0.3, 7800});
  scene.set_pair(a, a, {});
  scene.add_sphere({0, 0, 0}, 1e-3, a);
  scene.add_wall({.name = "floor", .shape = Plane{}, .material = b});
  CHECK_THROWS_WITH(Simulation(std::move(scene), {}), Catch::Contains("[core.scene.120] pair ('grain', 'steel')"));
}
