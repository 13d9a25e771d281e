// The run block's contact choices (contact_model, its limits and the
// contact-duration step) reach core: a linear (hooke) impact on the lab's
// materials against its analytic solution, and a virtual test run with it.
#include "sims/lab/run_options.hpp"

#include "sims/lab/detail/run_setup.hpp"
#include "sims/lab/virtual_test.hpp"
#include "sims/plant/plant_scene.hpp"

#include "core/simulation.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <numbers>

using namespace ricecal::sims;
namespace core = ricecal::core;
using nlohmann::json;

TEST_CASE("The run block's contact choices are read, defaulted to core's and refused out of range", "[sims]") {
  const RunOptions d;
  const core::SimulationOptions c = detail::core_options(d);
  const core::SimulationOptions core_default;
  CHECK(c.contact_model == core_default.contact_model);
  CHECK(c.total_tangential_limit == core_default.total_tangential_limit);
  CHECK(c.clip_tensile_normal == core_default.clip_tensile_normal);
  CHECK(c.steps_per_contact == core_default.steps_per_contact);
  CHECK(c.max_rayleigh_fraction == core_default.max_rayleigh_fraction);
  CHECK(c.impact_speed_m_s == core_default.impact_speed_m_s);
  CHECK(c.hooke_characteristic_speed_m_s == core_default.hooke_characteristic_speed_m_s);
  CHECK(c.epsd_viscous_damping == core_default.epsd_viscous_damping);
  const RunOptions r = run_options_from_json(
      json::parse(R"({"contact_model": "hooke", "hooke_characteristic_speed_m_s": 2, "total_tangential_limit": false,
                      "clip_tensile_normal": false, "steps_per_contact": 40, "impact_speed_m_s": 3,
                      "max_rayleigh_fraction": 0.2, "epsd_viscous_damping": 0.3})"),
      "/run");
  const core::SimulationOptions h = detail::core_options(r);
  CHECK(h.contact_model == "hooke");
  CHECK(h.hooke_characteristic_speed_m_s == 2);
  CHECK(!h.total_tangential_limit);
  CHECK(!h.clip_tensile_normal);
  CHECK(h.steps_per_contact == 40);
  CHECK(h.impact_speed_m_s == 3);
  CHECK(h.max_rayleigh_fraction == 0.2);
  CHECK(h.epsd_viscous_damping == 0.3);
  CHECK(to_json(r).at("contact_model") == "hooke");
  CHECK(run_options_from_json(json::parse(R"({"contact_model": "linear"})"), "/run").validate().front().path ==
        "/run/contact_model");
  CHECK(run_options_from_json(json::parse(R"({"steps_per_contact": 2})"), "/run").validate().front().path ==
        "/run/steps_per_contact");
  CHECK_THROWS_WITH(run_options_from_json(json::parse(R"({"clip_tensile_normal": 1})"), "/run"),
                    Catch::Contains("/run/clip_tensile_normal") && Catch::Contains("true or false"));
}

namespace {
// A grain sphere (article grain material) falling at v onto an acrylic floor, no gravity, with the run block's
// contact choices; the contact's duration and the restitution measured.
struct Impact {
  double duration_s = 0, restitution = 0, time_step_s = 0;
  std::string limit;
  core::Scene scene;
  SceneMaterials m;
};
Impact floor_impact(const RunOptions& run, double radius, double v) {
  Impact out;
  out.m = add_materials(out.scene, MaterialSet::article());
  core::Scene scene = out.scene;
  scene.add_sphere({0, 0, radius + 1e-6}, radius, out.m.grain, {0, 0, -v});
  scene.add_wall({.name = "floor", .shape = core::Plane{}, .material = out.m.acrylic});
  core::SimulationOptions o = detail::core_options(run);
  o.gravity = core::Vec3::Zero();
  core::Simulation sim(std::move(scene), o);
  double t0 = -1, t1 = -1;
  for (long k = 0; k < 1000000 && t1 < 0; ++k) {
    sim.step();
    if (t0 < 0 && sim.contact_count() > 0) t0 = sim.time() - 0.5 * sim.time_step();
    if (t0 >= 0 && sim.contact_count() == 0) t1 = sim.time() - 0.5 * sim.time_step();
  }
  out.duration_s = t1 - t0;
  out.restitution = sim.velocity(0).z() / v;
  out.time_step_s = sim.time_step();
  out.limit = sim.summary().time_step_limit;
  return out;
}
}  // namespace

TEST_CASE("contact_model hooke from the run block: the lab's grain on acrylic lasts pi / omega_d and gives e",
          "[sims]") {
  const double radius = 1.5e-3, v = 1.0, spc = 400;
  for (bool clip : {false, true}) {
    const RunOptions run = run_options_from_json(json{{"contact_model", "hooke"},
                                                      {"clip_tensile_normal", clip},
                                                      {"steps_per_contact", spc},
                                                      {"impact_speed_m_s", v}},
                                                 "/run");
    const Impact r = floor_impact(run, radius, v);
    // The linear law of LIGGGHTS normal_model_hooke.h with the characteristic speed = the impact speed in use:
    // k = 16/15 sqrt(R*) E* (15 m* V^2 / (16 sqrt(R*) E*))^(1/5), gamma = 2 sqrt(m* k / (1 + (pi / ln e)^2)).
    const core::Material& g = r.scene.materials()[r.m.grain];
    const core::Material& a = r.scene.materials()[r.m.acrylic];
    const double e_star = 1.0 / ((1 - g.poisson_ratio * g.poisson_ratio) / g.youngs_modulus_pa +
                                 (1 - a.poisson_ratio * a.poisson_ratio) / a.youngs_modulus_pa);
    const double m_star = g.density_kg_m3 * 4.0 / 3.0 * std::numbers::pi * std::pow(radius, 3), r_star = radius;
    const double k = 16.0 / 15.0 * std::sqrt(r_star) * e_star *
                     std::pow(15.0 * m_star * v * v / (16.0 * std::sqrt(r_star) * e_star), 0.2);
    const double e = r.scene.pair(r.m.grain, r.m.acrylic)->restitution;
    const double gamma = 2.0 * std::sqrt(m_star * k / (1.0 + std::pow(std::numbers::pi / std::log(e), 2)));
    const double t_c = std::numbers::pi / std::sqrt(k / m_star - std::pow(gamma / (2.0 * m_star), 2));
    INFO("clip " << clip << ": duration " << r.duration_s << " s vs pi / omega_d " << t_c << " s; e " << r.restitution
                 << " vs " << e << "; step " << r.time_step_s << " s (" << r.limit << ")");
    CHECK(r.limit == "contact duration");
    if (!clip) {
      CHECK(r.time_step_s == Approx(t_c / spc).epsilon(1e-9));
      CHECK(r.duration_s == Approx(t_c).epsilon(2.0 / spc));  // measured to the step
      CHECK(r.restitution == Approx(e).epsilon(0.005));
    } else {  // the dashpot solved for the clipped law keeps e (core: within 1.7 % at 100 steps)
      CHECK(r.restitution == Approx(e).epsilon(0.01));
    }
  }
}

TEST_CASE("A virtual test runs with contact_model hooke, and its step follows the chosen law", "[sims]") {
  // 30 soft 4 mm spheres in a 16 mm tube, 40 ms; the step is the contact duration at 1 m/s over 200 steps.
  auto run = [](const char* model) {
    json s = json::parse(R"({"stack": {"particle": "sphere", "sphere_diameter_m": 0.004, "grains": 30,
                                       "tube_diameter_m": 0.016, "lift_start_s": 0.02, "duration_s": 0.04},
                             "materials": {"grain": {"youngs_modulus_Pa": 28700000.0}},
                             "run": {"impact_speed_m_s": 1.0, "steps_per_contact": 200}})");
    s["run"]["contact_model"] = model;
    return run_virtual_test("stack-grain-grain", s).at("responses");
  };
  const json hooke = run("hooke"), hertz = run("hertz_mindlin");
  const double dt_hooke = hooke.at("time_step_s"), dt_hertz = hertz.at("time_step_s");
  INFO("steps " << dt_hooke << " s (hooke) and " << dt_hertz << " s (hertz_mindlin)");
  CHECK(hooke.at("particles") == 30);
  // Elastic durations at the same speed and peak overlap: hooke pi delta / v, Hertz 2.94 delta / v (Johnson
  // 1985, 11.2), and the hooke duration is the damped pi / omega_d, longer still.
  CHECK(dt_hooke > std::numbers::pi / 2.94 * dt_hertz * (1 - 1e-3));
  CHECK(dt_hooke < 1.5 * dt_hertz);
  CHECK(hooke.at("fill_top_m") == hertz.at("fill_top_m"));
}
