#pragma once
// Rigid clumps of (possibly overlapping) spheres.
//
// A ClumpTemplate is the shape in its own body frame, made once and placed
// many times. Its mass, centre of mass and principal inertia are those of the
// *union* of the spheres: overlapping volume is counted once. They are
// integrated on a regular grid (a fixed, deterministic midpoint rule; see
// clump.cpp for the accuracy, checked by clump_test.cpp against exact
// single-sphere and two-sphere-lens values).
#include <vector>

#include "types.hpp"

namespace ricecal::core {

struct ClumpSphere {
  Vec3 centre = Vec3::Zero();  // position in the frame the spheres are given in
  double radius_m = 0.001;
};

struct MassProperties {
  double volume_m3 = 0.0;
  double mass_kg = 0.0;
  Vec3 centre_of_mass = Vec3::Zero();      // in the frame the spheres were given in
  Vec3 principal_inertia = Vec3::Zero();   // I1, I2, I3 about the centre of mass [kg m^2]
  Mat3 principal_axes = Mat3::Identity();  // columns: principal axes in the given frame (right-handed)
};

struct MassIntegrationOptions {
  int cells_per_min_diameter = 40;  // grid resolution: cells across the smallest sphere diameter
  std::vector<std::string> validate() const;
};

// Mass properties of the union of `spheres` with uniform density.
MassProperties union_mass_properties(const std::vector<ClumpSphere>& spheres, double density_kg_m3,
                                     const MassIntegrationOptions& options = {});

// A clump shape in its principal body frame: centre of mass at the origin,
// principal axes along x, y, z. A hand-made template is valid: nothing in core
// recomputes mass, volume or inertia from `spheres` (the contact spheres may be
// fewer than the body the mass describes). Scene::add_clump only rescales mass
// and inertia by material density * volume_m3 / mass_kg; each clump sphere
// reports mass_kg / sphere count as its own mass().
struct ClumpTemplate {
  std::vector<ClumpSphere> spheres;       // centres in the body frame
  double volume_m3 = 0.0;                 // of the union
  double mass_kg = 0.0;                   // at the density it was made with
  Vec3 principal_inertia = Vec3::Zero();  // about the centre of mass, at that density
};

// Builds a template from spheres given in any frame (e.g. a grain's design
// frame). `design_to_body` receives the rotation that maps the design frame
// onto the body frame, so a clump placed with orientation q = identity has its
// principal axes along world x, y, z.
ClumpTemplate make_clump_template(const std::vector<ClumpSphere>& spheres, double density_kg_m3,
                                  const MassIntegrationOptions& options = {}, Quat* design_to_body = nullptr);

}  // namespace ricecal::core
