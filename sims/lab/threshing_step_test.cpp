#include "sims/lab/threshing_step.hpp"

#include "sims/lab/threshing.hpp"

#include "sims/plant/coarse_spike.hpp"

#include "core/time_step.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>
#include <map>

using namespace ricecal::sims;
namespace core = ricecal::core;

namespace {
CoarsePlant coarse_stalk_plant() {
  CoarseStalkOptions o;
  o.rings_per_body = 32;
  o.base_rings = 5;
  return coarsen_stalks(build_plant(), o);
}
CoarseSpikeOptions fast_spike() {
  CoarseSpikeOptions s;
  s.branch_spheres_per_body = 8;
  s.rachis_spheres_per_body = 7;
  s.grain_stalk_on_branch = true;
  s.twist_inertia_scale = 100;
  return s;
}
}  // namespace

TEST_CASE("The per-body step limits name the parts and their smallest equals core's bond and clump limit", "[sims]") {
  for (bool spike : {false, true}) {
    CoarsePlant plant = coarse_stalk_plant();
    if (spike) plant = coarsen_spike(plant, fast_spike());
    core::Scene scene;
    const PlacedGeometry placed =
        add_geometry(scene, plant, BondTable::article(), add_materials(scene, MaterialSet::article()));
    const core::TimeStepSettings settings;
    const std::vector<BodyStepLimit> limits = body_step_limits(scene, plant.geometry, placed, settings);
    REQUIRE(!limits.empty());
    const core::TimeStepEstimate e = core::estimate_time_step(scene, settings);
    CHECK(limits.front().limit_s == Approx(std::min(e.bond_limit_s, e.clump_limit_s)).epsilon(1e-12));
    for (std::size_t k = 1; k < limits.size(); ++k) CHECK(limits[k].limit_s >= limits[k - 1].limit_s);
    // Fine spike: the grain stalk's rotation holds the step; coarse spike: no grain-stalk body is left.
    if (!spike) CHECK(limits.front().part == Part::grain_stalk);
    if (spike) CHECK(limits.front().part != Part::grain_stalk);
    CHECK(limits.front().describe().find(name(limits.front().part)) == 0);
  }
}

TEST_CASE("A body's step limits say none for a limit it does not have, never inf", "[sims]") {
  BodyStepLimit l;  // a free sphere held by bond rotation: no clump-rotation limit
  l.body = 3;
  l.part = Part::grain_stalk;
  l.limit_s = l.rotation_s = 2.5e-7;
  l.translation_s = 4e-7;
  l.clump_rotation_s = std::numeric_limits<double>::infinity();
  l.governing = "bond rotation";
  const std::string d = l.describe();
  CHECK_THAT(d, Catch::Contains("clump rotation none") && Catch::Contains("bond rotation 2.5e-07 s"));
  CHECK_THAT(d, !Catch::Contains("inf"));
  l.translation_s = l.clump_rotation_s;  // and without bonds in translation
  CHECK_THAT(l.describe(), Catch::Contains("bond translation none") && !Catch::Contains("inf"));
}

TEST_CASE("Threshing's rotation scales raise the stalk bodies' and spike segments' rotational step limits by the square "
          "root and leave translation, single spheres and grains alone",
          "[sims]") {
  const CoarsePlant base = coarsen_spike(coarse_stalk_plant(), fast_spike());
  auto limits = [&](double stalk, double spike) {
    CoarsePlant plant = base;
    scale_body_rotation(plant, stalk, spike);
    core::Scene scene;
    const PlacedGeometry placed =
        add_geometry(scene, plant, BondTable::article(), add_materials(scene, MaterialSet::article()));
    std::map<int, BodyStepLimit> by_body;
    for (const BodyStepLimit& l : body_step_limits(scene, plant.geometry, placed, core::TimeStepSettings{}))
      by_body[l.body] = l;
    return by_body;
  };
  const auto one = limits(1, 1), scaled = limits(4, 9);
  REQUIRE(one.size() == scaled.size());
  int stalk = 0, spike = 0, other = 0;
  for (const auto& [body, l] : one) {
    const BodyStepLimit& s = scaled.at(body);
    const GeometryBody& g = base.geometry.bodies[body];
    const bool composite = g.shape >= 0 && !base.shape_parts[g.shape].empty();
    const bool is_stalk = l.part == Part::tertiary_stalk || l.part == Part::secondary_stalk ||
                          l.part == Part::primary_stalk;
    const bool is_spike = l.part == Part::rachis || l.part == Part::primary_branch;
    INFO(l.describe() << " -> " << s.describe());
    CHECK(s.translation_s == l.translation_s);  // the mass is not scaled
    if (!std::isfinite(l.rotation_s)) continue;
    if (composite && is_stalk) {
      CHECK(s.rotation_s / l.rotation_s == Approx(2.0).epsilon(1e-9));  // sqrt(4)
      ++stalk;
    } else if (composite && is_spike) {
      CHECK(s.rotation_s / l.rotation_s == Approx(3.0).epsilon(1e-9));  // sqrt(9)
      ++spike;
    } else {
      CHECK(s.rotation_s == l.rotation_s);
      ++other;
    }
  }
  CHECK(stalk > 0);
  CHECK(spike > 0);
  CHECK(other > 0);  // the grains
  CoarsePlant unscaled = base;
  scale_body_rotation(unscaled, 1, 1);
  CHECK(unscaled.body_rotation_scale.empty());
}

TEST_CASE("Threshing rotation scales without coarse bodies to scale are errors naming the field", "[sims]") {
  ThreshingOptions o = ThreshingOptions::article();
  o.stalk_rotation_inertia_scale = 3;
  std::vector<ricecal::sims::Problem> p = o.validate();
  REQUIRE(p.size() == 1);
  CHECK(p[0].id == "sims.settings.226");
  CHECK(p[0].path == "/threshing/stalk_rotation_inertia_scale");
  o.rings_per_body = 64;
  CHECK(o.validate().empty());
  o.spike_rotation_inertia_scale = 2;
  p = o.validate();
  REQUIRE(p.size() == 1);
  CHECK(p[0].id == "sims.settings.225");
  o.branch_spheres_per_body = 8;
  CHECK(o.validate().empty());
}
