#pragma once
// Turns plant geometry into a core::Scene: materials and the pair table of
// Table 1 / Table A3, rigid clumps for rings and grains (one clump template
// per shape), free spheres for the chains, and one parallel bond per
// geometry bond with its class's parameters (a strength of 0 placed as the
// smallest positive stress core accepts: a bond that fails under any load).
#include "sims/plant/bond_classes.hpp"
#include "sims/plant/coarse_stalk.hpp"
#include "sims/plant/material_set.hpp"
#include "sims/plant/plant_geometry.hpp"

#include "core/scene.hpp"

#include <functional>
#include <optional>
#include <vector>

namespace ricecal::sims {

// Material ids in the scene for the plant's and the rigs' materials.
// grain_stalk is the branch material unless add_materials was asked to scale
// the grain stalks' density on their own (threshing's checked acceleration).
struct SceneMaterials {
  core::MaterialId grain = -1, branch = -1, stalk = -1, steel = -1, acrylic = -1, grain_stalk = -1;
  core::MaterialId of(Part p) const;
};

// Adds the five materials (densities of the plant x density_scale) and every
// pair among them that can touch (plant-plant and plant-rig).
// grain_stalk_density_scale != 1 adds a sixth material, "grain_stalk": the
// branch material with its density x that factor (and x density_scale).
SceneMaterials add_materials(core::Scene& scene, const MaterialSet& materials, double density_scale = 1.0,
                             double grain_stalk_density_scale = 1.0);

struct PlacedGeometry {
  std::vector<core::SphereId> sphere;  // geometry sphere -> scene sphere
  std::vector<core::ClumpId> clump;    // geometry body -> scene clump (-1 for a free sphere)
  std::vector<core::BondId> bond;      // geometry bond -> scene bond
};

// A body for which this returns a velocity is added as a fixed (kinematic)
// body moving at that velocity: the clamps of the tensile and shear tests.
using FixedBodies = std::function<std::optional<Eigen::Vector3d>(int body)>;

// Changes one bond's parameters before it is placed (geometry bond index;
// the effects' per-bond hook). Empty: every bond has its class's parameters.
using BondHook = std::function<void(int bond, BondParameters& parameters)>;

PlacedGeometry add_geometry(core::Scene& scene, const PlantGeometry& geometry, const BondTable& bonds,
                            const SceneMaterials& materials, const FixedBodies& fixed = {},
                            const BondHook& bond_hook = {});

// The same for a plant with a coarse stalk: coarse bodies get the summed mass
// and inertia of their rings (parallel-axis theorem over the rings' own union
// mass properties, so a coarse body weighs exactly what its rings weigh),
// spheres with sphere_touches = 0 are left out of the scene (sphere = -1),
// and each bond's S_n, S_t are divided by its bond_stiffness_divisor (after the hook).
PlacedGeometry add_geometry(core::Scene& scene, const CoarsePlant& plant, const BondTable& bonds,
                            const SceneMaterials& materials, const FixedBodies& fixed = {},
                            const BondHook& bond_hook = {});

}  // namespace ricecal::sims
