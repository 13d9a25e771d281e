#include "scene.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

#include "detail/cell_grid.hpp"
#include "error.hpp"

namespace ricecal::core {

namespace {
std::string join(const std::vector<std::string>& msgs) {
  std::string out;
  for (const auto& m : msgs) out += (out.empty() ? "" : "; ") + m;
  return out;
}
bool finite(const Vec3& v) { return v.allFinite(); }
}  // namespace

void Scene::check_material(MaterialId m, const std::string& who) const {
  if (m < 0 || m >= static_cast<int>(materials_.size()))
    throw Error("core.scene.101", who + ": material id " + std::to_string(m) + " does not exist (" +
                                      std::to_string(materials_.size()) + " materials added)");
}

void Scene::check_sphere(SphereId s, const std::string& who) const {
  if (s < 0 || s >= sphere_count())
    throw Error("core.scene.102", who + ": sphere id " + std::to_string(s) + " does not exist (" +
                                      std::to_string(sphere_count()) + " spheres added)");
}

MaterialId Scene::add_material(const Material& material) {
  const auto msgs = material.validate();
  if (!msgs.empty()) throw Error("core.scene.103", join(msgs));
  const std::size_t n = materials_.size();
  std::vector<std::optional<PairProperties>> grown((n + 1) * (n + 1));
  for (std::size_t a = 0; a < n; ++a)
    for (std::size_t b = 0; b < n; ++b) grown[a * (n + 1) + b] = pairs_[a * n + b];
  pairs_ = std::move(grown);
  materials_.push_back(material);
  return static_cast<MaterialId>(n);
}

void Scene::set_pair(MaterialId a, MaterialId b, const PairProperties& properties) {
  check_material(a, "set_pair");
  check_material(b, "set_pair");
  const auto msgs = properties.validate();
  if (!msgs.empty())
    throw Error("core.scene.104", "pair ('" + materials_[a].name + "', '" + materials_[b].name + "'): " + join(msgs));
  const std::size_t n = materials_.size();
  pairs_[a * n + b] = properties;
  pairs_[b * n + a] = properties;
}

std::optional<PairProperties> Scene::pair(MaterialId a, MaterialId b) const {
  const std::size_t n = materials_.size();
  if (a < 0 || b < 0 || a >= static_cast<int>(n) || b >= static_cast<int>(n)) return std::nullopt;
  return pairs_[a * n + b];
}

SphereId Scene::add_sphere(const Vec3& position, double radius_m, MaterialId material, const Vec3& velocity,
                           const Vec3& angular_velocity) {
  const std::string who = "sphere " + std::to_string(sphere_count());
  check_material(material, who);
  if (!(radius_m > 0.0) || !std::isfinite(radius_m)) {
    std::ostringstream s;
    s << who << ": radius " << radius_m << " m must be positive";
    throw Error("core.scene.105", s.str());
  }
  if (!finite(position) || !finite(velocity) || !finite(angular_velocity))
    throw Error("core.scene.106", who + ": position and velocities must be finite");
  spheres_.push_back({position, radius_m, material, velocity, angular_velocity, -1, false});
  return sphere_count() - 1;
}

SphereId Scene::add_fixed_sphere(const Vec3& position, double radius_m, MaterialId material, const Vec3& velocity) {
  const SphereId s = add_sphere(position, radius_m, material, velocity);
  spheres_[s].fixed = true;
  return s;
}

ClumpId Scene::add_clump(const ClumpTemplate& shape, const Vec3& position, const Quat& orientation, MaterialId material,
                         const Vec3& velocity, const Vec3& angular_velocity) {
  const std::string who = "clump " + std::to_string(clump_count());
  check_material(material, who);
  if (shape.spheres.empty() || !(shape.mass_kg > 0.0) || !(shape.volume_m3 > 0.0))
    throw Error("core.scene.107", who + ": the template is empty; make it with make_clump_template");
  if (!finite(position) || !finite(velocity) || !finite(angular_velocity))
    throw Error("core.scene.106", who + ": position and velocities must be finite");
  ClumpSpec c;
  c.shape = shape;
  const double scale = materials_[material].density_kg_m3 * shape.volume_m3 / shape.mass_kg;
  c.shape.mass_kg *= scale;
  c.shape.principal_inertia *= scale;
  c.position = position;
  c.orientation = orientation.normalized();
  c.velocity = velocity;
  c.angular_velocity = angular_velocity;
  c.material = material;
  c.first_sphere = sphere_count();
  const ClumpId id = clump_count();
  const Mat3 rot = c.orientation.toRotationMatrix();
  for (const auto& s : shape.spheres) {
    const Vec3 x = position + rot * s.centre;
    const SphereId sid =
        add_sphere(x, s.radius_m, material, velocity + angular_velocity.cross(x - position), angular_velocity);
    spheres_[sid].clump = id;
  }
  clumps_.push_back(std::move(c));
  return id;
}

ClumpId Scene::add_fixed_clump(const ClumpTemplate& shape, const Vec3& position, const Quat& orientation,
                               MaterialId material, const Vec3& velocity) {
  const ClumpId c = add_clump(shape, position, orientation, material, velocity);
  clumps_[c].fixed = true;
  return c;
}

BondId Scene::add_bond(SphereId i, SphereId j, const BondParameters& parameters) {
  const std::string who = "bond " + std::to_string(bond_count());
  check_sphere(i, who);
  check_sphere(j, who);
  if (i == j)
    throw Error("core.scene.108", who + ": a sphere cannot be bonded to itself (sphere " + std::to_string(i) + ")");
  if (spheres_[i].clump >= 0 && spheres_[i].clump == spheres_[j].clump)
    throw Error("core.scene.109", who + ": spheres " + std::to_string(i) + " and " + std::to_string(j) +
                                      " are in the same clump " + std::to_string(spheres_[i].clump) +
                                      "; a bond inside a rigid clump does nothing");
  const auto msgs = parameters.validate();
  if (!msgs.empty()) throw Error("core.scene.110", who + ": " + join(msgs));
  bonds_.push_back({std::min(i, j), std::max(i, j), parameters});
  return bond_count() - 1;
}

int Scene::add_bonds_by_proximity(double max_gap_m, const BondParameters& parameters,
                                  const std::vector<SphereId>& spheres) {
  std::vector<SphereId> ids = spheres;
  if (ids.empty())
    for (SphereId s = 0; s < sphere_count(); ++s) ids.push_back(s);
  for (SphereId s : ids) check_sphere(s, "add_bonds_by_proximity");
  std::sort(ids.begin(), ids.end());
  ids.erase(std::unique(ids.begin(), ids.end()), ids.end());
  std::vector<std::pair<SphereId, SphereId>> existing;
  for (const auto& b : bonds_) existing.emplace_back(b.i, b.j);
  std::sort(existing.begin(), existing.end());
  std::vector<Vec3> x;
  std::vector<double> r;
  for (SphereId s : ids) {
    x.push_back(spheres_[s].position);
    r.push_back(spheres_[s].radius_m);
  }
  const auto pairs = detail::pairs_within(x, r, std::max(0.0, max_gap_m) + 1e-12);
  int made = 0;
  for (const auto& [a, b] : pairs) {
    const SphereId i = ids[a], j = ids[b];
    const double gap =
        (spheres_[i].position - spheres_[j].position).norm() - spheres_[i].radius_m - spheres_[j].radius_m;
    if (gap > max_gap_m) continue;
    if (spheres_[i].clump >= 0 && spheres_[i].clump == spheres_[j].clump) continue;
    if (std::binary_search(existing.begin(), existing.end(), std::make_pair(i, j))) continue;
    add_bond(i, j, parameters);
    ++made;
  }
  return made;
}

WallId Scene::add_wall(const Wall& wall) {
  check_material(wall.material, "wall '" + wall.name + "'");
  for (std::size_t k = 1; k < wall.motion.segments.size(); ++k)
    if (wall.motion.segments[k].start_time_s < wall.motion.segments[k - 1].start_time_s)
      throw Error("core.scene.111", "wall '" + wall.name + "': motion segments must be sorted by start_time_s");
  walls_.push_back(wall);
  wall_owner_.push_back(-1);
  return wall_count() - 1;
}

HingedBodyId Scene::add_hinged_body(const HingedBody& body) {
  const auto msgs = body.validate();
  if (!msgs.empty()) throw Error("core.scene.112", join(msgs));
  check_material(body.material, "hinged body '" + body.name + "'");
  const HingedBodyId id = static_cast<HingedBodyId>(hinged_.size());
  hinged_.push_back(body);
  hinged_.back().axis.normalize();
  hinged_walls_.emplace_back();
  for (std::size_t k = 0; k < body.shapes.size(); ++k) {
    Wall w;
    w.name = body.name + "/" + std::to_string(k);
    w.shape = body.shapes[k];
    w.material = body.material;
    walls_.push_back(w);
    wall_owner_.push_back(id);
    hinged_walls_.back().push_back(wall_count() - 1);
  }
  return id;
}

}  // namespace ricecal::core
