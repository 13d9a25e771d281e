#pragma once
// The coarse spike (the impact test's time step): what limits
// the explicit step of the whole plant is a few tiny, stiffly bonded bodies
// of the spike, not the stalk once it is coarse (coarse_stalk.hpp):
//  - the grain-stalk sphere (0.5 mm) between two grain-stalk bonds whose
//    bonded disk (Table A7 class grain_stalk) is ~11 times its radius;
//  - the 1 mm primary-branch spheres that carry those bonds, and the chain
//    bonds of the branches and the rachis.
// This applies to a CoarsePlant (after coarsen_stalks) the same reasoning as
// the coarse stalk:
//  - `branch_spheres_per_body` / `rachis_spheres_per_body` consecutive chain
//    spheres form one rigid segment; the chain bond between two segments of
//    k_a and k_b spheres gets S_n, S_t / ((k_a + k_b) / 2) (the k bond layers
//    in series it replaces: axial, shear and bending compliance per length
//    kept; strengths unchanged, the layer carries the same forces);
//  - `grain_stalk_on_branch`: the grain-stalk sphere becomes a rigid part of
//    the branch body it is bonded to; of its two bonds in series (branch -
//    grain stalk, grain stalk - grain, both class grain_stalk) the grain
//    stalk - grain bond is kept, with S_n, S_t / 2 (two layers become one),
//    and stays the breakable one whose failure is threshing;
//  - `twist_inertia_scale` multiplies the smallest principal moment of inertia
//    (not the mass, not the other two moments) of every elongated rigid body -
//    rachis and branch segments, coarse stalk bodies - capped at the middle
//    moment: the checked acceleration of twist about a body's own axis. That
//    twist (a 1 mm branch segment against the grain bonds' bending stiffness
//    S_n pi R_B^4 / 4, R_B = 2.88 mm; a 13-ring stalk body against its ring
//    bonds) is the fastest mode once the chains are segments, and core's step
//    estimate divides every bond's rotational stiffness by the smallest moment.
//    A branch's axial inertia is < 1e-3 of its grains' about that axis and the
//    stalk's < 1e-3 of the spike's, so a scale of tens leaves the modes the
//    impact excites unchanged to about a percent (tested, lab/threshing_test.cpp).
//    Bodies that are not elongated (spheres, rings, grains) are unchanged by
//    the cap. Translational masses are never scaled.
// Grains and the bonds between other classes are untouched; stalk bodies only get the twist scale.
// Equivalence with the fine spike is tested on the same short impact
// (lab/threshing_test.cpp: threshing rate at 0 %, 100 % and a partial rate,
// pendulum energy transfer).
#include "sims/plant/coarse_stalk.hpp"

#include <string>
#include <vector>

namespace ricecal::sims {

struct CoarseSpikeOptions {
  int branch_spheres_per_body = 1;  // primary-branch spheres per rigid segment (1 = resolved chain)
  int rachis_spheres_per_body = 1;  // rachis spheres per rigid segment (1 = resolved chain)
  bool grain_stalk_on_branch =
      false;  // grain-stalk sphere rigid on its branch body; the grain-stalk - grain bond (S / 2) is kept
  double twist_inertia_scale =
      1;  // smallest principal moment of elongated bodies x this, capped at the middle one (>= 1; 1 = physical)
  bool active() const {
    return branch_spheres_per_body > 1 || rachis_spheres_per_body > 1 || grain_stalk_on_branch ||
           twist_inertia_scale != 1;
  }
  std::vector<Problem> validate(const std::string& path) const;
};

// Coarsens the spike of `plant` (bodies of Part::rachis, primary_branch,
// grain_stalk that are single spheres). The result's bodies of those parts are
// clumps where they hold several spheres (shape_parts of one-sphere fine
// shapes); body_inertia_scale holds the twist scale of every composite body;
// every geometry sphere is kept (same centres and radii). Throws Error if
// the options are invalid.
CoarsePlant coarsen_spike(const CoarsePlant& plant, const CoarseSpikeOptions& options);

}  // namespace ricecal::sims
