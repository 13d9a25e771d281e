#pragma once
// Fills for granular tests: where each particle (a sphere or a rigid clump of
// spheres) starts. Two fills, both deterministic from the seed and both
// guaranteeing that no two spheres of different particles overlap at t = 0:
//
//  - factory_fill: seeded random sequential insertion (position uniform in the
//    region, orientation uniform on SO(3)); a candidate that overlaps a placed
//    sphere or leaves the region is redrawn. Like a DEM "particle factory"
//    (EDEM) or LIGGGHTS' `fix insert/pack`, except that every particle is
//    placed at t = 0 (core cannot add particles to a running simulation) and
//    then falls under gravity, so the factory's generation rate is not
//    reproduced, only its place and count.
//  - packed_fill: a lattice of cells, one particle per cell, bottom-up;
//    elongated particles lie with their long axis along world y.
//
// Pure geometry: no DEM engine here.
#include <Eigen/Core>
#include <Eigen/Geometry>

#include <cstdint>
#include <string>
#include <vector>

namespace ricecal::sims {

// A particle's spheres about its reference point (a clump's centre of mass).
struct ParticleShape {
  std::vector<Eigen::Vector3d> centres;
  std::vector<double> radii_m;
  double bounding_radius_m() const;  // of the farthest sphere surface from the reference point
};

// An axis-aligned box [lo, hi]; with cylinder_radius_m > 0 the region is
// instead the vertical cylinder of that radius about the z axis, lo.z..hi.z.
struct FillRegion {
  Eigen::Vector3d lo = Eigen::Vector3d::Zero();
  Eigen::Vector3d hi = Eigen::Vector3d::Zero();
  double cylinder_radius_m = 0;
  bool contains(const Eigen::Vector3d& x, double r) const;  // the sphere (x, r) lies wholly inside
  double volume_m3() const;
};

struct Placement {
  int shape = 0;  // index into the shapes handed to the fill
  Eigen::Vector3d position = Eigen::Vector3d::Zero();
  Eigen::Quaterniond orientation = Eigen::Quaterniond::Identity();
};

struct FactoryOptions {
  std::uint64_t seed = 1;            // the fill is a pure function of the seed
  int attempts_per_particle = 2000;  // candidates drawn before giving up on one particle (or growing the region)
  double grow_m = 0;  // > 0: a column that grows upwards by this much, up to 200 times, when a particle does not fit
  std::string path = "/stack/fill";  // JSON path named in errors
};

// counts[k] particles of shapes[k], inserted in a seeded random order of
// kinds. Throws Error sims.run.392 (naming options.path) when a particle
// cannot be placed: the region is too small or too full. `used` (if given)
// receives the region as finally used (grown if grow_m > 0).
std::vector<Placement> factory_fill(const std::vector<ParticleShape>& shapes, const std::vector<int>& counts,
                                    FillRegion region, const FactoryOptions& options, FillRegion* used = nullptr);

// Lattice fill of the region's footprint, layer over layer from region.lo.z
// upwards (region.hi.z is ignored: the stack grows as high as it needs).
// Layers alternate between kinds while more than one kind remains (a
// layered mixture). Cells are the particle's axis-aligned extent x `spacing`;
// `jitter` (fraction of the spare room) shifts each particle at random.
// random_orientation = true: cubic cells of the bounding diameter, random
// orientation. Throws sims.run.393 when not one particle fits the footprint.
std::vector<Placement> packed_fill(const std::vector<ParticleShape>& shapes, const std::vector<int>& counts,
                                   const FillRegion& region, std::uint64_t seed, bool random_orientation,
                                   const std::string& path, double spacing = 1.1);

// True when no two spheres of different placements overlap (by more than tolerance_m).
bool placements_overlap(const std::vector<ParticleShape>& shapes, const std::vector<Placement>& placements,
                        double tolerance_m = 0);

}  // namespace ricecal::sims
