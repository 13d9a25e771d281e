#pragma once
// A junction as the junction tests load it, cut from the plant that threshing
// builds (build_plant): two rigid pieces, one either side of the junction,
// and every bond of the junction's class between them, with the plant's
// sphere centres and radii (moved so the held piece sits at the origin).
//
//   grain_stalk                       the first grain (5-sphere clump) on its grain-stalk sphere, one bond
//                                     (held: the grain stalk; moved: the grain)
//   primary_branches-rachis           the first primary branch's base sphere on its rachis sphere, one bond
//                                     (held: the rachis sphere; moved: the branch sphere)
//   rachis-primary_stalk              the rachis's first sphere on the primary stalk's top ring, one bond per
//                                     ring sphere (13; held: the ring)
//   primary_stalks-secondary_stalks   the primary stalk's bottom ring on the secondary stalk's top ring, the
//                                     node's bonds (13; held: the secondary ring, the lower member)
//   secondary_stalks-tertiary_stalks  the secondary stalk's bottom ring on the tertiary stalk's top ring (16)
//
// The held piece is the member nearer the plant's base (the texture
// analyser's lower clamp, Section 2.3). Only the bodies that carry the
// junction's bonds are cut: in the fine plant a ring or one chain sphere; on
// the threshing fast path (coarse stalk and spike) the same bonds join larger
// rigid bodies with stiffness divisor 1 ("as built"), so the test, whose two
// pieces are rigid and held, loads the same bonds the same way.
#include "sims/plant/bond_classes.hpp"
#include "sims/plant/plant_geometry.hpp"

#include <Eigen/Core>

#include <vector>

namespace ricecal::sims {

// The junction as cut: body 0 is held still, body 1 moves; every geometry bond joins a body-0 sphere (i) to a
// body-1 sphere (j).
struct JunctionGeometry {
  PlantGeometry geometry;
  BondClass bond_class = BondClass::grain_stalk;
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();             // unit junction axis, held piece -> moved piece
  Eigen::Vector3d across = Eigen::Vector3d::UnitX();           // unit shear direction (perpendicular to axis)
  double centre_distance_m = 0;                                // L: bonded sphere centres apart (mean over bonds)
  int plant_grain_stalk_sphere = -1, plant_grain_sphere = -1;  // grain_stalk: the bond's two spheres in the plant
  std::vector<int> plant_bonds;                                // the plant's bond index of each junction bond
};

// grain_stalk: the first grain of `plant`, its grain stalk and their bond, moved so the grain stalk's centre is the
// origin; tensile along the bond (the grain's own axis), shear across it in the plane of branch and grain, away
// from the branch.
JunctionGeometry cut_junction(const PlantGeometry& plant);

// Any junction class (table above). Structure junctions: axis from the held piece's sphere centroid to the moved
// piece's (the stalk axis for the three ring junctions; the bond axis for primary_branches-rachis); across: for
// primary_branches-rachis the branch's own direction without its part along the axis (the branch leans up the
// rachis), for the ring junctions the plant's x axis (the rings' first-sphere side). A structure class that is not
// a junction is refused (std::invalid_argument: the settings check names the class first).
JunctionGeometry cut_junction(const PlantGeometry& plant, BondClass junction_class);

// True for the five classes a junction test loads (grain_stalk and the four structure-structure junctions).
bool is_junction_class(BondClass c);

}  // namespace ricecal::sims
