#include "sims/lab/plant_report.hpp"

#include "sims/lab/detail/run_setup.hpp"
#include "sims/lab/lab_settings.hpp"
#include "sims/plant/geometry_vtk.hpp"
#include "sims/plant/plant_geometry.hpp"

#include <algorithm>

namespace ricecal::sims {

nlohmann::json plant_report_defaults() { return lab_defaults("plant"); }

nlohmann::json run_plant_report(const nlohmann::json& s, const ProgressObserver&) {
  const LabSettings c = read_lab_settings(s, "plant", "");
  throw_if_any(c.run.validate());
  throw_if_any(c.plant.validate());  // the counts below read valid settings
  const PlantSize size = plant_size(c.plant);
  detail::check_scene_size(size.spheres, size.bonds, c.run, "the plant", "reduce " + size.largest);
  const PlantGeometry g = build_plant(c.plant);
  nlohmann::json parts = nlohmann::json::object(), bonds = nlohmann::json::object();
  for (Part p : {Part::tertiary_stalk, Part::secondary_stalk, Part::primary_stalk, Part::rachis, Part::primary_branch,
                 Part::grain_stalk, Part::grain})
    parts[name(p)] = {{"bodies", g.body_count(p)}, {"spheres", g.sphere_count(p)}};
  for (BondClass b : all_bond_classes()) bonds[name(b)] = g.bond_count(b);
  nlohmann::json r{{"spheres", g.spheres.size()},
                   {"bodies", g.bodies.size()},
                   {"bonds", g.bonds.size()},
                   {"grains", g.body_count(Part::grain)},
                   {"parts", parts},
                   {"bonds_per_class", bonds}};
  double top = 0;
  for (const auto& sp : g.spheres) top = std::max(top, sp.centre.z() + sp.radius_m);
  r["height_m"] = top;
  if (!c.run.vtk_prefix.empty()) {
    write_geometry_vtk(g, c.run.vtk_prefix + "_plant.vtk");
    r["vtk"] = c.run.vtk_prefix + "_plant.vtk";
  }
  return lab_result("plant", r, {});
}

}  // namespace ricecal::sims
