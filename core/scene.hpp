#pragma once
// Scene: everything a Simulation starts from -- materials and the pair table,
// spheres, clumps, bonds, walls and hinged bodies. Build it, then hand it to
// Simulation (simulation.hpp), which checks it and runs it.
//
//   Scene scene;
//   MaterialId steel = scene.add_material({"steel", 2e11, 0.3, 7800});
//   scene.set_pair(steel, steel, {.restitution = 0.9, .friction = 0.3});
//   SphereId a = scene.add_sphere({0, 0, 0.01}, 0.002, steel);
//   scene.add_wall({.name = "floor", .shape = Plane{}, .material = steel});
//   Simulation sim(std::move(scene), {.gravity = {0, 0, -9.81}});
//   sim.run_for(0.1);
//
// Methods throw Error for invalid input (ids out of range, non-positive
// radii, a bond inside one clump, ...), naming the object and the value.
#include <optional>
#include <string>
#include <vector>

#include "bond.hpp"
#include "clump.hpp"
#include "hinged_body.hpp"
#include "material.hpp"
#include "types.hpp"
#include "wall.hpp"

namespace ricecal::core {

struct SphereSpec {
  Vec3 position = Vec3::Zero();
  double radius_m = 0.001;
  MaterialId material = 0;
  Vec3 velocity = Vec3::Zero();
  Vec3 angular_velocity = Vec3::Zero();
  ClumpId clump = -1;  // set by add_clump; -1 for a free sphere
  bool fixed = false;  // true: moves with `velocity` forever, ignores forces (supports, test rigs)
};

struct ClumpSpec {
  ClumpTemplate shape;
  Vec3 position = Vec3::Zero();         // centre of mass, world
  Quat orientation = Quat::Identity();  // body to world
  Vec3 velocity = Vec3::Zero();
  Vec3 angular_velocity = Vec3::Zero();  // world frame
  MaterialId material = 0;
  SphereId first_sphere = 0;  // its spheres are first_sphere .. first_sphere + size - 1
  bool fixed = false;         // true: moves at constant velocity, ignores forces
};

struct BondSpec {
  SphereId i = 0, j = 0;  // i < j after add_bond
  BondParameters parameters;
};

class Scene {
 public:
  // --- materials and the pair table -----------------------------------------
  MaterialId add_material(const Material& material);
  // Sets the properties of the pair (a, b) -- symmetric. Every pair that can
  // meet must be set before the Simulation is made.
  void set_pair(MaterialId a, MaterialId b, const PairProperties& properties);
  std::optional<PairProperties> pair(MaterialId a, MaterialId b) const;

  // --- spheres and clumps ---------------------------------------------------
  SphereId add_sphere(const Vec3& position, double radius_m, MaterialId material, const Vec3& velocity = Vec3::Zero(),
                      const Vec3& angular_velocity = Vec3::Zero());
  // A sphere that ignores forces and moves at constant `velocity` (0 = fixed in space).
  SphereId add_fixed_sphere(const Vec3& position, double radius_m, MaterialId material,
                            const Vec3& velocity = Vec3::Zero());
  // Places a clump; its spheres are appended as consecutive sphere ids.
  // The template's mass is rescaled to this material's density.
  ClumpId add_clump(const ClumpTemplate& shape, const Vec3& position, const Quat& orientation, MaterialId material,
                    const Vec3& velocity = Vec3::Zero(), const Vec3& angular_velocity = Vec3::Zero());

  // A clump that ignores forces and moves at constant `velocity` without rotating (a clamp).
  ClumpId add_fixed_clump(const ClumpTemplate& shape, const Vec3& position, const Quat& orientation,
                          MaterialId material, const Vec3& velocity = Vec3::Zero());

  // --- bonds ------------------------------------------------------------------
  // A parallel bond between two spheres (of any clumps, but not both of one clump).
  BondId add_bond(SphereId i, SphereId j, const BondParameters& parameters);
  // Bonds every pair among `spheres` (all spheres if empty) whose surface gap
  // is <= max_gap_m (negative gap = overlap), except pairs inside one clump and
  // pairs already bonded. Returns the number of bonds made. Deterministic order.
  int add_bonds_by_proximity(double max_gap_m, const BondParameters& parameters,
                             const std::vector<SphereId>& spheres = {});

  // --- walls and hinged bodies --------------------------------------------
  WallId add_wall(const Wall& wall);
  // The body's shapes become walls (their ids are returned by hinged_walls()).
  HingedBodyId add_hinged_body(const HingedBody& body);

  // --- reading back -------------------------------------------------------
  int sphere_count() const { return static_cast<int>(spheres_.size()); }
  int clump_count() const { return static_cast<int>(clumps_.size()); }
  int bond_count() const { return static_cast<int>(bonds_.size()); }
  int wall_count() const { return static_cast<int>(walls_.size()); }
  const std::vector<Material>& materials() const { return materials_; }
  const std::vector<SphereSpec>& spheres() const { return spheres_; }
  const std::vector<ClumpSpec>& clumps() const { return clumps_; }
  const std::vector<BondSpec>& bonds() const { return bonds_; }
  const std::vector<Wall>& walls() const { return walls_; }
  const std::vector<HingedBody>& hinged_bodies() const { return hinged_; }
  const std::vector<std::vector<WallId>>& hinged_walls() const { return hinged_walls_; }
  // Hinged body owning each wall, -1 for kinematic walls.
  const std::vector<int>& wall_owners() const { return wall_owner_; }
  // Pair table as a dense symmetric matrix (row-major, materials^2), unset = nullopt.
  const std::vector<std::optional<PairProperties>>& pair_table() const { return pairs_; }

 private:
  void check_material(MaterialId m, const std::string& who) const;
  void check_sphere(SphereId s, const std::string& who) const;

  std::vector<Material> materials_;
  std::vector<std::optional<PairProperties>> pairs_;  // materials_.size()^2
  std::vector<SphereSpec> spheres_;
  std::vector<ClumpSpec> clumps_;
  std::vector<BondSpec> bonds_;
  std::vector<Wall> walls_;
  std::vector<HingedBody> hinged_;
  std::vector<std::vector<WallId>> hinged_walls_;
  std::vector<int> wall_owner_;  // hinged body of each wall, -1 for kinematic walls
};

}  // namespace ricecal::core
