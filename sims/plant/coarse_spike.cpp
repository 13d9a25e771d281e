#include "sims/plant/coarse_spike.hpp"

#include "sims/field_table.hpp"

#include <cmath>
#include <map>
#include <tuple>

namespace ricecal::sims {
namespace {
bool is_chain(Part p) { return p == Part::rachis || p == Part::primary_branch; }
bool is_spike_chain(Part p) { return is_chain(p) || p == Part::grain_stalk; }
}  // namespace

std::vector<Problem> CoarseSpikeOptions::validate(const std::string& path) const {
  std::vector<Problem> out;
  if (branch_spheres_per_body < 1)
    out.push_back({"sims.settings.270", path + "/branch_spheres_per_body",
                   std::to_string(branch_spheres_per_body) + " must be at least 1 (1 = resolved chain)"});
  if (rachis_spheres_per_body < 1)
    out.push_back({"sims.settings.271", path + "/rachis_spheres_per_body",
                   std::to_string(rachis_spheres_per_body) + " must be at least 1 (1 = resolved chain)"});
  if (!(twist_inertia_scale >= 1) || !std::isfinite(twist_inertia_scale))
    out.push_back({"sims.settings.272", path + "/twist_inertia_scale",
                   format_number(twist_inertia_scale) + " must be a finite number >= 1 (1 = physical inertia)"});
  return out;
}

CoarsePlant coarsen_spike(const CoarsePlant& in, const CoarseSpikeOptions& o) {
  throw_if_any(o.validate("/threshing"));
  if (!o.active()) return in;
  const PlantGeometry& g0 = in.geometry;
  const int nb = static_cast<int>(g0.bodies.size());
  auto single = [&](int b) { return g0.bodies[b].shape < 0 && g0.bodies[b].sphere_count == 1; };

  // The branch body each grain stalk is bonded to.
  std::vector<int> branch_of_grain_stalk(nb, -1);
  for (const GeometryBond& bond : g0.bonds) {
    if (bond.bond_class != BondClass::grain_stalk) continue;
    const int a = g0.spheres[bond.i].body, b = g0.spheres[bond.j].body;
    if (g0.bodies[a].part == Part::grain_stalk && g0.bodies[b].part == Part::primary_branch)
      branch_of_grain_stalk[a] = b;
    if (g0.bodies[b].part == Part::grain_stalk && g0.bodies[a].part == Part::primary_branch)
      branch_of_grain_stalk[b] = a;
  }

  // Groups of old bodies (first-encounter order): chain segments, grain stalks with their branch segment, the rest alone.
  std::vector<int> group(nb, -1);
  std::vector<std::vector<int>> members;
  // A chain is a branch (its number is unique over the plants) or a plant's rachis (counted by its first sphere).
  std::map<std::tuple<int, int, int>, int> segment;  // (part, chain, segment number) -> group
  int rachis = -1;
  for (int b = 0; b < nb; ++b) {
    const GeometryBody& body = g0.bodies[b];
    if (body.part == Part::rachis && body.index_in_part == 0) ++rachis;
    if (is_chain(body.part) && single(b)) {
      const int k = body.part == Part::rachis ? o.rachis_spheres_per_body : o.branch_spheres_per_body;
      const int chain = body.part == Part::rachis ? rachis : body.branch;
      const auto key = std::make_tuple(static_cast<int>(body.part), chain, body.index_in_part / k);
      auto it = segment.find(key);
      if (it == segment.end()) {
        it = segment.emplace(key, static_cast<int>(members.size())).first;
        members.emplace_back();
      }
      group[b] = it->second;
      members[it->second].push_back(b);
    }
  }
  for (int b = 0; b < nb; ++b) {
    if (group[b] >= 0) continue;
    if (o.grain_stalk_on_branch && g0.bodies[b].part == Part::grain_stalk && single(b) &&
        branch_of_grain_stalk[b] >= 0) {
      group[b] = group[branch_of_grain_stalk[b]];
      members[group[b]].push_back(b);
      continue;
    }
    group[b] = static_cast<int>(members.size());
    members.push_back({b});
  }
  // Groups in the order of their first (lowest) old body, so the layout follows the fine plant.
  std::vector<int> order(members.size());
  {
    std::map<int, int> by_first;
    for (std::size_t k = 0; k < members.size(); ++k) by_first[members[k].front()] = static_cast<int>(k);
    int n = 0;
    for (const auto& [first, k] : by_first) order[n++] = k;
  }

  CoarsePlant c;
  c.fine_shapes = in.fine_shapes;
  c.shape_parts = in.shape_parts;
  PlantGeometry& g = c.geometry;
  g.shapes = g0.shapes;
  std::map<double, int> sphere_shape;  // radius -> one-sphere fine shape
  auto one_sphere = [&](double r) {
    auto it = sphere_shape.find(r);
    if (it != sphere_shape.end()) return it->second;
    GeometryShape sh;
    sh.centres = {Eigen::Vector3d::Zero()};
    sh.radii_m = {r};
    c.fine_shapes.push_back(sh);
    return sphere_shape[r] = static_cast<int>(c.fine_shapes.size()) - 1;
  };
  std::vector<int> new_body(nb, -1), new_sphere(g0.spheres.size(), -1), chain_spheres;
  for (int k : order) {
    const std::vector<int>& m = members[k];
    const GeometryBody& lead = g0.bodies[m.front()];
    const int id = static_cast<int>(g.bodies.size());
    GeometryBody body = lead;
    body.first_sphere = static_cast<int>(g.spheres.size());
    body.sphere_count = 0;
    const bool spike = is_spike_chain(lead.part) && single(m.front());
    const bool clump = spike && m.size() > 1;
    if (clump) {
      // A new shape in a frame at the lead sphere's centre, axes of the world.
      const Eigen::Vector3d origin = g0.spheres[lead.first_sphere].centre;
      GeometryShape sh;
      std::vector<ShapePart> parts;
      for (int b : m) {
        const GeometrySphere& s = g0.spheres[g0.bodies[b].first_sphere];
        sh.centres.push_back(s.centre - origin);
        sh.radii_m.push_back(s.radius_m);
        parts.push_back({one_sphere(s.radius_m), Eigen::Matrix3d::Identity(), s.centre - origin});
      }
      body.shape = static_cast<int>(g.shapes.size());
      body.origin = origin;
      body.rotation = Eigen::Matrix3d::Identity();
      body.index_in_part =
          is_chain(lead.part)
              ? lead.index_in_part / (lead.part == Part::rachis ? o.rachis_spheres_per_body : o.branch_spheres_per_body)
              : lead.index_in_part;
      g.shapes.push_back(std::move(sh));
      c.shape_parts.push_back(std::move(parts));
    }
    int chain = 0;
    for (int b : m) {
      const GeometryBody& old = g0.bodies[b];
      new_body[b] = id;
      chain += is_chain(old.part) ? 1 : 0;
      for (int s = old.first_sphere; s < old.first_sphere + old.sphere_count; ++s) {
        new_sphere[s] = static_cast<int>(g.spheres.size());
        GeometrySphere gs = g0.spheres[s];
        gs.body = id;
        g.spheres.push_back(gs);
        c.sphere_touches.push_back(in.sphere_touches.empty() ? 1 : in.sphere_touches[s]);
        ++body.sphere_count;
      }
    }
    g.bodies.push_back(body);
    chain_spheres.push_back(chain);
    // Composite bodies (segments here, coarse stalk bodies from coarsen_stalks) get the twist scale.
    const bool composite = clump || (lead.shape >= 0 && m.size() == 1 && !in.shape_parts[lead.shape].empty());
    c.body_inertia_scale.push_back(composite                       ? o.twist_inertia_scale
                                   : in.body_inertia_scale.empty() ? 1.0
                                                                   : in.body_inertia_scale[m.front()]);
  }

  // Bonds: dropped inside a body; chain bonds between segments softened by the layers they replace;
  // the kept grain-stalk - grain bond of a grain stalk on its branch by the two it replaces.
  for (std::size_t k = 0; k < g0.bonds.size(); ++k) {
    const GeometryBond& fb = g0.bonds[k];
    const int i = new_sphere[fb.i], j = new_sphere[fb.j];
    const int bi = g.spheres[i].body, bj = g.spheres[j].body;
    if (bi == bj) continue;
    double divisor = in.bond_stiffness_divisor.empty() ? 1.0 : in.bond_stiffness_divisor[k];
    const Part pi = g0.part_of_sphere(fb.i), pj = g0.part_of_sphere(fb.j);
    if (pi == pj && is_chain(pi)) divisor *= 0.5 * (chain_spheres[bi] + chain_spheres[bj]);
    if (o.grain_stalk_on_branch && fb.bond_class == BondClass::grain_stalk &&
        (pi == Part::grain_stalk || pj == Part::grain_stalk) &&
        g.bodies[pi == Part::grain_stalk ? bi : bj].part == Part::primary_branch)
      divisor *= 2.0;
    g.bonds.push_back({std::min(i, j), std::max(i, j), fb.bond_class});
    c.bond_stiffness_divisor.push_back(divisor);
  }
  c.body_of_fine_body.resize(in.body_of_fine_body.size());
  for (std::size_t f = 0; f < in.body_of_fine_body.size(); ++f)
    c.body_of_fine_body[f] = new_body[in.body_of_fine_body[f]];
  c.sphere_of_fine_sphere.resize(in.sphere_of_fine_sphere.size());
  for (std::size_t f = 0; f < in.sphere_of_fine_sphere.size(); ++f)
    c.sphere_of_fine_sphere[f] = new_sphere[in.sphere_of_fine_sphere[f]];
  return c;
}

}  // namespace ricecal::sims
