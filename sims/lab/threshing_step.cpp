#include "sims/lab/threshing_step.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>

namespace ricecal::sims {

std::string BodyStepLimit::describe() const {
  // A limit the body does not have (no bonds, not a clump) is infinite: "none", never "inf".
  const auto seconds = [](double v) {
    char b[32] = "none";
    if (std::isfinite(v)) std::snprintf(b, sizeof b, "%.3g s", v);
    return std::string(b);
  };
  return std::string(name(part)) + " body " + std::to_string(body) + ": " + governing + " " + seconds(limit_s) +
         " (bond translation " + seconds(translation_s) + ", bond rotation " + seconds(rotation_s) +
         ", clump rotation " + seconds(clump_rotation_s) + ")";
}

std::vector<BodyStepLimit> body_step_limits(const core::Scene& scene, const PlantGeometry& g,
                                            const PlacedGeometry& placed, const core::TimeStepSettings& settings) {
  // core's bodies (a free scene sphere or a scene clump) back to geometry bodies
  std::vector<int> body_of_sphere(scene.spheres().size(), -1), body_of_clump(scene.clumps().size(), -1);
  for (std::size_t s = 0; s < placed.sphere.size(); ++s)
    if (placed.sphere[s] >= 0) body_of_sphere[placed.sphere[s]] = g.spheres[s].body;
  for (std::size_t b = 0; b < placed.clump.size(); ++b)
    if (placed.clump[b] >= 0) body_of_clump[placed.clump[b]] = static_cast<int>(b);
  std::vector<BodyStepLimit> out;
  for (const core::BodyStepLimit& c : core::body_step_limits(scene, settings)) {
    const int body = c.is_clump ? body_of_clump[c.id] : body_of_sphere[c.id];
    if (body < 0) continue;  // not part of the plant
    BodyStepLimit l;
    l.body = body;
    l.part = g.bodies[body].part;
    l.limit_s = c.limit_s;
    l.translation_s = c.bond_translation_s;
    l.rotation_s = c.bond_rotation_s;
    l.clump_rotation_s = c.clump_rotation_s;
    l.governing = c.governing();
    out.push_back(l);
  }
  std::sort(out.begin(), out.end(), [](const BodyStepLimit& a, const BodyStepLimit& b) {
    return a.limit_s < b.limit_s || (a.limit_s == b.limit_s && a.body < b.body);
  });
  return out;
}

nlohmann::json step_limits_json(const core::Simulation& sim, const PlantGeometry& g, const PlacedGeometry& placed,
                                int count) {
  auto finite = [](double v) { return std::isfinite(v) ? nlohmann::json(v) : nlohmann::json(nullptr); };
  const core::RunSummary summary = sim.summary();
  const core::TimeStepEstimate& e = sim.time_step_estimate();
  nlohmann::json bodies = nlohmann::json::array();
  const std::vector<BodyStepLimit> limits =
      body_step_limits(sim.scene(), g, placed, sim.options().time_step_settings());
  for (std::size_t k = 0; k < std::min<std::size_t>(static_cast<std::size_t>(count), limits.size()); ++k)
    bodies.push_back(limits[k].describe());
  return {{"governing", summary.time_step_limit},
          {"margin", finite(summary.time_step_margin)},
          {"stable_s", finite(e.stable_s)},
          {"rayleigh_limit_s", finite(e.rayleigh_limit_s)},
          {"clump_rotation_limit_s", finite(e.clump_limit_s)},
          {"bond_limit_s", finite(e.bond_limit_s)},
          {"contact_duration_limit_s", finite(e.contact_duration_limit_s)},
          {"bodies", bodies}};
}

void scale_body_rotation(CoarsePlant& plant, double stalk, double spike) {
  plant.body_rotation_scale.clear();
  if (stalk == 1 && spike == 1) return;
  const PlantGeometry& g = plant.geometry;
  plant.body_rotation_scale.assign(g.bodies.size(), 1.0);
  for (std::size_t b = 0; b < g.bodies.size(); ++b) {
    const GeometryBody& body = g.bodies[b];
    if (body.shape < 0 || plant.shape_parts[body.shape].empty()) continue;  // not composite
    const Part p = body.part;
    if (p == Part::tertiary_stalk || p == Part::secondary_stalk || p == Part::primary_stalk)
      plant.body_rotation_scale[b] = stalk;
    else if (p == Part::rachis || p == Part::primary_branch)
      plant.body_rotation_scale[b] = spike;
  }
}

}  // namespace ricecal::sims
