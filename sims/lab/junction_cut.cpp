#include "sims/lab/junction_cut.hpp"

#include "sims/error.hpp"

#include <algorithm>
#include <stdexcept>
#include <string>

namespace ricecal::sims {
namespace {
Eigen::Vector3d centroid(const PlantGeometry& g, const GeometryBody& b) {
  Eigen::Vector3d c = Eigen::Vector3d::Zero();
  for (int s = b.first_sphere; s < b.first_sphere + b.sphere_count; ++s) c += g.spheres[s].centre;
  return c / b.sphere_count;
}

// The unit vector of `v` without its part along the unit `axis`.
Eigen::Vector3d across_of(const Eigen::Vector3d& v, const Eigen::Vector3d& axis) {
  return (v - v.dot(axis) * axis).normalized();
}
}  // namespace

bool is_junction_class(BondClass c) {
  return c == BondClass::grain_stalk || c == BondClass::primary_branches_rachis ||
         c == BondClass::rachis_primary_stalk || c == BondClass::primary_stalks_secondary_stalks ||
         c == BondClass::secondary_stalks_tertiary_stalks;
}

JunctionGeometry cut_junction(const PlantGeometry& plant) {
  const std::vector<int> grains = plant.bodies_of(Part::grain);
  if (grains.empty())
    throw Error("sims.settings.282", "/plant/grain",
                "the plant has no grain to test: give per_side_branch or per_top_branch > 0");
  const GeometryBody& grain = plant.bodies[grains.front()];
  const int g0 = grain.first_sphere;
  // The grain's bond (to its grain stalk) and the grain stalk's bond to its branch sphere.
  int stalk_sphere = -1, branch_sphere = -1, grain_bond = -1;
  for (std::size_t k = 0; k < plant.bonds.size(); ++k) {
    const GeometryBond& b = plant.bonds[k];
    if (b.bond_class == BondClass::grain_stalk && (b.i == g0 || b.j == g0))
      stalk_sphere = b.i == g0 ? b.j : b.i, grain_bond = static_cast<int>(k);
  }
  for (const GeometryBond& b : plant.bonds)
    if (stalk_sphere >= 0 && (b.i == stalk_sphere || b.j == stalk_sphere)) {
      const int other = b.i == stalk_sphere ? b.j : b.i;
      if (plant.part_of_sphere(other) == Part::primary_branch) branch_sphere = other;
    }
  if (stalk_sphere < 0 || branch_sphere < 0)  // build_plant bonds every grain through its stalk to a branch
    throw std::logic_error("cut_junction: the first grain has no grain stalk on a branch");
  const Eigen::Vector3d origin = plant.spheres[stalk_sphere].centre;

  JunctionGeometry j;
  PlantGeometry& g = j.geometry;
  g.shapes.push_back(plant.shapes[grain.shape]);
  GeometryBody stalk = plant.bodies[plant.spheres[stalk_sphere].body];
  stalk.first_sphere = 0;
  g.bodies.push_back(stalk);
  g.spheres.push_back({Eigen::Vector3d::Zero(), plant.spheres[stalk_sphere].radius_m, 0});
  GeometryBody cut = grain;
  cut.shape = 0;
  cut.first_sphere = 1;
  cut.origin = grain.origin - origin;
  g.bodies.push_back(cut);
  for (int i = 0; i < grain.sphere_count; ++i) {
    const GeometrySphere& s = plant.spheres[g0 + i];
    g.spheres.push_back({s.centre - origin, s.radius_m, 1});
  }
  g.bonds.push_back({0, 1, BondClass::grain_stalk});
  const Eigen::Vector3d to_grain = g.spheres[1].centre;
  j.centre_distance_m = to_grain.norm();
  j.plant_grain_stalk_sphere = stalk_sphere;
  j.plant_grain_sphere = g0;
  j.plant_bonds = {grain_bond};
  j.axis = to_grain / j.centre_distance_m;
  // Across: the branch-to-stalk direction without its part along the axis (away from the branch).
  const Eigen::Vector3d out = origin - plant.spheres[branch_sphere].centre;
  j.across = (out - out.dot(j.axis) * j.axis).normalized();
  return j;
}

JunctionGeometry cut_junction(const PlantGeometry& plant, BondClass c) {
  if (c == BondClass::grain_stalk) return cut_junction(plant);
  if (!is_junction_class(c))
    throw std::invalid_argument(std::string("cut_junction: '") + name(c) + "' is not a junction class");
  // The first bond of the class names the two bodies; the junction is every bond of the class between them.
  int first = -1;
  for (std::size_t k = 0; k < plant.bonds.size() && first < 0; ++k)
    if (plant.bonds[k].bond_class == c) first = static_cast<int>(k);
  if (first < 0)
    throw Error("sims.settings.285", "/plant",
                std::string("the plant has no ") + name(c) +
                    " bond to test: give the plant both members of the junction (primary_branch.side_branches or "
                    "top_branches > 0 for primary_branches-rachis)");
  int held = plant.spheres[plant.bonds[first].i].body, moved = plant.spheres[plant.bonds[first].j].body;
  // The member nearer the base is held (Part is ordered base to tip).
  if (static_cast<int>(plant.bodies[moved].part) < static_cast<int>(plant.bodies[held].part)) std::swap(held, moved);

  JunctionGeometry j;
  j.bond_class = c;
  PlantGeometry& g = j.geometry;
  const Eigen::Vector3d origin = centroid(plant, plant.bodies[held]);
  std::vector<int> new_sphere(plant.spheres.size(), -1);
  for (const int b : {held, moved}) {
    GeometryBody body = plant.bodies[b];
    if (body.shape >= 0) {
      g.shapes.push_back(plant.shapes[body.shape]);
      body.shape = static_cast<int>(g.shapes.size()) - 1;
    }
    body.origin -= origin;
    body.first_sphere = static_cast<int>(g.spheres.size());
    const int id = static_cast<int>(g.bodies.size());
    for (int s = plant.bodies[b].first_sphere; s < plant.bodies[b].first_sphere + plant.bodies[b].sphere_count; ++s) {
      new_sphere[s] = static_cast<int>(g.spheres.size());
      g.spheres.push_back({plant.spheres[s].centre - origin, plant.spheres[s].radius_m, id});
    }
    g.bodies.push_back(body);
  }
  double length = 0;
  for (std::size_t k = 0; k < plant.bonds.size(); ++k) {
    const GeometryBond& b = plant.bonds[k];
    const int bi = plant.spheres[b.i].body, bj = plant.spheres[b.j].body;
    if (b.bond_class != c || !((bi == held && bj == moved) || (bi == moved && bj == held))) continue;
    const int i = new_sphere[b.i], jj = new_sphere[b.j];
    g.bonds.push_back({std::min(i, jj), std::max(i, jj), c});  // held spheres come first: i is held
    length += (g.spheres[jj].centre - g.spheres[i].centre).norm();
    j.plant_bonds.push_back(static_cast<int>(k));
  }
  j.centre_distance_m = length / static_cast<double>(g.bonds.size());
  j.axis = (centroid(g, g.bodies[1]) - centroid(g, g.bodies[0])).normalized();
  if (plant.bodies[moved].part == Part::primary_branch) {
    // The branch's direction: from its base sphere to the next one along it.
    const int base = plant.bodies[moved].first_sphere;
    Eigen::Vector3d dir = Eigen::Vector3d::Zero();
    for (const GeometryBond& b : plant.bonds)
      if (b.bond_class == BondClass::primary_branches && (b.i == base || b.j == base))
        dir = plant.spheres[b.i == base ? b.j : b.i].centre - plant.spheres[base].centre;
    if (dir.squaredNorm() == 0 || std::abs(dir.normalized().dot(j.axis)) > 1 - 1e-9)
      throw std::logic_error("cut_junction: the branch base has no second sphere off its junction axis");
    j.across = across_of(dir, j.axis);
  } else {
    const Eigen::Vector3d x = Eigen::Vector3d::UnitX();
    j.across = across_of(std::abs(x.dot(j.axis)) < 0.9 ? x : Eigen::Vector3d::UnitY(), j.axis);
  }
  return j;
}

}  // namespace ricecal::sims
