#include "sims/plant/coarse_stalk.hpp"

#include <algorithm>

namespace ricecal::sims {
namespace {
bool is_stalk(Part p) { return p == Part::tertiary_stalk || p == Part::secondary_stalk || p == Part::primary_stalk; }
}  // namespace

std::vector<Problem> CoarseStalkOptions::validate(const std::string& path) const {
  std::vector<Problem> out;
  if (rings_per_body < 1)
    out.push_back({"sims.settings.260", path + "/rings_per_body",
                   std::to_string(rings_per_body) + " must be at least 1 (1 = ring-resolved)"});
  if (base_rings < 0)
    out.push_back({"sims.settings.261", path + "/base_rings", std::to_string(base_rings) + " must be 0 or more"});
  return out;
}

CoarsePlant coarsen_stalks(const PlantGeometry& fine, const CoarseStalkOptions& o) {
  throw_if_any(o.validate("/coarse_stalk"));
  CoarsePlant c;
  c.fine_shapes = fine.shapes;
  PlantGeometry& g = c.geometry;
  g.shapes = fine.shapes;  // fine shapes keep their indices; coarse shapes follow
  c.shape_parts.assign(fine.shapes.size(), {});
  c.body_of_fine_body.assign(fine.bodies.size(), -1);
  c.sphere_of_fine_sphere.assign(fine.spheres.size(), -1);
  std::vector<int> rings_of_body;  // coarse body -> rings it holds (1 for non-stalk bodies)

  // Runs of consecutive ring bodies of one stalk (index_in_part rising by one).
  const int nb = static_cast<int>(fine.bodies.size());
  for (int b = 0; b < nb;) {
    const GeometryBody& first = fine.bodies[b];
    int end = b + 1;
    if (is_stalk(first.part) && first.shape >= 0 && o.rings_per_body > 1)
      while (end < nb && fine.bodies[end].part == first.part && fine.bodies[end].shape >= 0 &&
             fine.bodies[end].index_in_part == fine.bodies[end - 1].index_in_part + 1)
        ++end;
    // Split the run [b, end) into groups: the base first (tertiary stalk from ring 0), then rings_per_body each.
    for (int k = b; k < end;) {
      int size = std::min(o.rings_per_body, end - k);
      if (o.base_rings > 0 && k == b && first.part == Part::tertiary_stalk && first.index_in_part == 0 && end - b > 1)
        size = std::min(o.base_rings, end - k);
      if (end - b == 1) size = 1;
      const GeometryBody& lead = fine.bodies[k];
      GeometryBody body = lead;
      body.first_sphere = static_cast<int>(g.spheres.size());
      body.sphere_count = 0;
      const int id = static_cast<int>(g.bodies.size());
      if (size > 1) {
        // A new shape in the lead ring's design frame: x_design = R^T (x_world - origin).
        GeometryShape sh;
        std::vector<ShapePart> parts;
        const Eigen::Matrix3d Rt = lead.rotation.transpose();
        for (int r = k; r < k + size; ++r) {
          const GeometryBody& ring = fine.bodies[r];
          parts.push_back({ring.shape, Rt * ring.rotation, Rt * (ring.origin - lead.origin)});
          for (int s = ring.first_sphere; s < ring.first_sphere + ring.sphere_count; ++s) {
            sh.centres.push_back(Rt * (fine.spheres[s].centre - lead.origin));
            sh.radii_m.push_back(fine.spheres[s].radius_m);
          }
        }
        body.shape = static_cast<int>(g.shapes.size());
        g.shapes.push_back(std::move(sh));
        c.shape_parts.push_back(std::move(parts));
      }
      for (int r = k; r < k + size; ++r) {
        const GeometryBody& ring = fine.bodies[r];
        c.body_of_fine_body[r] = id;
        for (int s = ring.first_sphere; s < ring.first_sphere + ring.sphere_count; ++s) {
          c.sphere_of_fine_sphere[s] = static_cast<int>(g.spheres.size());
          GeometrySphere gs = fine.spheres[s];
          gs.body = id;
          g.spheres.push_back(gs);
          ++body.sphere_count;
        }
      }
      g.bodies.push_back(body);
      rings_of_body.push_back(size);
      k += size;
    }
    b = end;
  }

  // Bonds: dropped inside a body; across two bodies of one stalk, softened by the layers they replace.
  c.sphere_touches.assign(g.spheres.size(), o.bonded_rings_only ? 0 : 1);
  for (const GeometryBond& fb : fine.bonds) {
    const int i = c.sphere_of_fine_sphere[fb.i], j = c.sphere_of_fine_sphere[fb.j];
    const int bi = g.spheres[i].body, bj = g.spheres[j].body;
    if (bi == bj) continue;
    g.bonds.push_back({std::min(i, j), std::max(i, j), fb.bond_class});
    const bool within_stalk = g.bodies[bi].part == g.bodies[bj].part && is_stalk(g.bodies[bi].part);
    c.bond_stiffness_divisor.push_back(within_stalk ? 0.5 * (rings_of_body[bi] + rings_of_body[bj]) : 1.0);
    c.sphere_touches[i] = c.sphere_touches[j] = 1;
  }
  // Bodies that are not coarse stalk bodies keep all their spheres in contact.
  for (std::size_t s = 0; s < g.spheres.size(); ++s)
    if (rings_of_body[g.spheres[s].body] == 1) c.sphere_touches[s] = 1;
  return c;
}

}  // namespace ricecal::sims
