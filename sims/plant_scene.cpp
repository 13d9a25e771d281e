#include "plant_scene.hpp"

#include <core/clump.hpp>

#include <limits>
#include <map>

namespace ricecal::sims {

core::MaterialId SceneMaterials::of(Part p) const {
  const std::string m = material_of(p);
  return m == "grain" ? grain : m == "stalk" ? stalk : branch;
}

SceneMaterials add_materials(core::Scene& scene, const MaterialSet& set, double density_scale) {
  SceneMaterials ids;
  auto add = [&](const char* name, bool plant) {
    const MaterialProps& m = set.materials.at(name);
    return scene.add_material({name, m.youngs_modulus_Pa, m.poisson_ratio, m.density_kg_m3 * (plant ? density_scale : 1.0)});
  };
  ids.grain = add("grain", true);
  ids.branch = add("branch", true);
  ids.stalk = add("stalk", true);
  ids.steel = add("steel", false);
  ids.acrylic = add("acrylic", false);
  const std::pair<core::MaterialId, const char*> plant[] = {{ids.grain, "grain"}, {ids.branch, "branch"}, {ids.stalk, "stalk"}};
  const std::pair<core::MaterialId, const char*> rigs[] = {{ids.steel, "steel"}, {ids.acrylic, "acrylic"}};
  auto set_pair = [&](const std::pair<core::MaterialId, const char*>& a, const std::pair<core::MaterialId, const char*>& b) {
    const ContactProps& c = set.contact(a.second, b.second);
    scene.set_pair(a.first, b.first, {c.restitution, c.static_friction, c.rolling_friction});
  };
  for (std::size_t i = 0; i < 3; ++i) {
    for (std::size_t j = i; j < 3; ++j) set_pair(plant[i], plant[j]);
    for (const auto& r : rigs) set_pair(plant[i], r);
  }
  return ids;
}

core::BondParameters to_core(const BondParameters& p) {
  core::BondParameters c;
  c.normal_stiffness_pa_per_m = p.kn_N_m3;
  c.shear_stiffness_pa_per_m = p.ks_N_m3;
  const double tiny = std::numeric_limits<double>::min();
  c.critical_normal_stress_pa = p.sigma_c_Pa > 0 ? p.sigma_c_Pa : tiny;
  c.critical_shear_stress_pa = p.tau_c_Pa > 0 ? p.tau_c_Pa : tiny;
  c.radius_m = p.radius_m;
  return c;
}

PlacedGeometry add_geometry(core::Scene& scene, const PlantGeometry& g, const BondTable& bonds, const SceneMaterials& materials, const FixedBodies& fixed) {
  PlacedGeometry placed;
  placed.sphere.assign(g.spheres.size(), -1);
  placed.clump.assign(g.bodies.size(), -1);
  // One template per (shape, material); densities come from the material.
  std::map<std::pair<int, int>, std::pair<core::ClumpTemplate, Eigen::Quaterniond>> templates;
  for (int b = 0; b < static_cast<int>(g.bodies.size()); ++b) {
    const GeometryBody& body = g.bodies[b];
    const core::MaterialId mat = materials.of(body.part);
    const std::optional<Eigen::Vector3d> v = fixed ? fixed(b) : std::nullopt;
    if (body.shape < 0) {
      const GeometrySphere& s = g.spheres[body.first_sphere];
      placed.sphere[body.first_sphere] =
          v ? scene.add_fixed_sphere(s.centre, s.radius_m, mat, *v) : scene.add_sphere(s.centre, s.radius_m, mat);
      continue;
    }
    auto key = std::make_pair(body.shape, mat);
    auto it = templates.find(key);
    if (it == templates.end()) {
      const GeometryShape& sh = g.shapes[body.shape];
      std::vector<core::ClumpSphere> spheres;
      for (std::size_t i = 0; i < sh.centres.size(); ++i) spheres.push_back({sh.centres[i], sh.radii_m[i]});
      Eigen::Quaterniond design_to_body;
      core::ClumpTemplate t = core::make_clump_template(spheres, scene.materials()[mat].density_kg_m3, {}, &design_to_body);
      it = templates.emplace(key, std::make_pair(std::move(t), design_to_body)).first;
    }
    const core::ClumpTemplate& t = it->second.first;
    const Eigen::Quaterniond& d2b = it->second.second;
    // world = origin + R design, body = d2b (design - com)  =>  q = R d2b^-1, position = origin + R com.
    const Eigen::Quaterniond q = Eigen::Quaterniond(body.rotation) * d2b.conjugate();
    const Eigen::Vector3d com_design = g.shapes[body.shape].centres[0] - d2b.conjugate() * t.spheres[0].centre;
    const Eigen::Vector3d position = body.origin + body.rotation * com_design;
    const core::ClumpId c = v ? scene.add_fixed_clump(t, position, q, mat, *v) : scene.add_clump(t, position, q, mat);
    placed.clump[b] = c;
    const core::SphereId first = scene.clumps()[c].first_sphere;
    for (int i = 0; i < body.sphere_count; ++i) placed.sphere[body.first_sphere + i] = first + i;
  }
  for (const auto& bond : g.bonds) placed.bond.push_back(scene.add_bond(placed.sphere[bond.i], placed.sphere[bond.j], to_core(bonds[bond.bond_class])));
  return placed;
}

}  // namespace ricecal::sims
