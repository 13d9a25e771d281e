#pragma once
// The whole rice plant of Section 2.4 and Appendix A as pure geometry: sphere
// centres and radii, the rigid bodies they form (rings, grains, single
// spheres), and the bonds between bodies with their Table A7 class. No DEM
// engine here; plant_scene.hpp turns this into a core::Scene.
//
// Frame (Appendix A): origin at the centre of the bottom ring of the
// tertiary stalk, z up the plant. Stalks are stacked bottom to top (tertiary,
// secondary, primary, Eqs A1-A4), the rachis continues the axis (A5), side
// primary branches leave it in opposite pairs at angle alpha, successive
// pairs turned by the stagger angle (A6-A9), two top branches continue it
// (A18), grain stalks sit on the branches (A10, A19) and carry 5-sphere grains
// at angle beta (A12-A22).
//
// Where Appendix A's literal placement would make two unbonded or bonded
// spheres of different bodies overlap (the 2 mm rachis on the 1.6 mm ring of
// the primary stalk overlaps it by 0.3 mm), the upper part is moved up to
// tangency instead, so that no contact is preloaded at t = 0.
#include "sims/plant/bond_classes.hpp"
#include "sims/plant/plant_options.hpp"

#include <Eigen/Core>
#include <Eigen/Geometry>

#include <string>
#include <vector>

namespace ricecal::sims {

enum class Part : int { tertiary_stalk, secondary_stalk, primary_stalk, rachis, primary_branch, grain_stalk, grain };
const char* name(Part p);
// Material family of a part: "stalk" (the three stalks), "branch" (rachis,
// branches, grain stalks) or "grain".
const char* material_of(Part p);

struct GeometrySphere {
  Eigen::Vector3d centre = Eigen::Vector3d::Zero();
  double radius_m = 0;
  int body = -1;  // index into PlantGeometry::bodies
};

// The shape of a multi-sphere body in its design frame; bodies of one shape
// share one clump template (its mass properties are computed once).
struct GeometryShape {
  std::vector<Eigen::Vector3d> centres;  // design-frame sphere centres
  std::vector<double> radii_m;
};

// A rigid body: a ring of a stalk, a grain clump, or a single sphere.
struct GeometryBody {
  int shape = -1;                                          // index into PlantGeometry::shapes; -1 = a single sphere
  Eigen::Vector3d origin = Eigen::Vector3d::Zero();        // design-frame origin in the world
  Eigen::Matrix3d rotation = Eigen::Matrix3d::Identity();  // design frame to world: x = origin + rotation * design
  Part part = Part::rachis;
  int first_sphere = 0;  // spheres first_sphere .. first_sphere + sphere_count - 1
  int sphere_count = 0;
  int index_in_part = 0;  // ring number from the bottom, grain number, sphere number in the chain
  int branch = -1;        // the primary branch it belongs to (branch spheres, grain stalks, grains)
};

struct GeometryBond {
  int i = 0, j = 0;  // sphere indices, i < j, spheres of different bodies
  BondClass bond_class = BondClass::rachis;
};

struct PlantGeometry {
  std::vector<GeometrySphere> spheres;
  std::vector<GeometryBody> bodies;
  std::vector<GeometryBond> bonds;
  std::vector<GeometryShape> shapes;

  int body_count(Part p) const;
  int sphere_count(Part p) const;
  int bond_count(BondClass c) const;
  std::vector<int> bodies_of(Part p) const;
  Part part_of_sphere(int s) const { return bodies[spheres[s].body].part; }
  // Appends another geometry (indices shifted), e.g. a second plant.
  void append(const PlantGeometry& other, const Eigen::Vector3d& offset);
};

// The whole plant. Throws Error with the settings' problems if invalid.
PlantGeometry build_plant(const PlantOptions& options = PlantOptions::article());

// A straight stalk segment of `rings` rings of `stalk`, its first ring centred
// at `origin`, along `axis`; ring spheres start at angle `phase_rad` from
// `reference` (a direction perpendicular to the axis). Bonds: ring j to ring
// j+1, sphere for sphere, of class `bond_class`.
PlantGeometry build_stalk_segment(const StalkOptions& stalk, int rings, BondClass bond_class, Part part,
                                  const Eigen::Vector3d& origin = Eigen::Vector3d::Zero(),
                                  const Eigen::Vector3d& axis = Eigen::Vector3d::UnitZ(),
                                  const Eigen::Vector3d& reference = Eigen::Vector3d::UnitX(), double phase_rad = 0.0);

// The coarse stalk: the same spheres, but every `rings_per_body` consecutive
// rings form one rigid body, and only the ring pairs across body boundaries
// are bonded. With the boundary bonds' stiffnesses divided by rings_per_body
// (coarse_bond) the axial, bending and shear compliance per length equal the
// ring-resolved stalk's (m bond layers in series become one of m times the
// compliance); strengths are unchanged (the layer carries the same forces).
// Time step grows ~m-fold and the bond count falls m-fold.
PlantGeometry build_coarse_stalk_segment(const StalkOptions& stalk, int rings, int rings_per_body, BondClass bond_class,
                                         Part part, const Eigen::Vector3d& origin = Eigen::Vector3d::Zero(),
                                         const Eigen::Vector3d& axis = Eigen::Vector3d::UnitZ(),
                                         const Eigen::Vector3d& reference = Eigen::Vector3d::UnitX(),
                                         double phase_rad = 0.0);
BondParameters coarse_bond(const BondParameters& fine, int rings_per_body);

// A straight chain of `count` spheres of diameter `d` (rachis, branch,
// grain stalk samples for the tensile and shear tests).
PlantGeometry build_chain(int count, double d, BondClass bond_class, Part part,
                          const Eigen::Vector3d& origin = Eigen::Vector3d::Zero(),
                          const Eigen::Vector3d& axis = Eigen::Vector3d::UnitZ());

}  // namespace ricecal::sims
