#pragma once
// The repose angle from a heap's surface profile, like the article's contour
// fit of the binarised side view (Figure 9): a least-squares line through the
// profile points on the heap's flank. Pure functions.
//
// The flank is the profile between layer + 10 % and layer + 90 % of
// (highest - layer), `layer` = one particle thickness (the bed the heap
// stands on). A profile is "not measurable" rather than given an angle when
//  - fewer than 3 points lie on the flank (the heap stands as a column),
//  - the flank points cover less than a third of the flank's heights (a
//    plateau ending in a cliff: the fit would measure the plateau's tilt),
//  - the surface does not fall away from the container (slope >= 0).
#include <string>
#include <vector>

namespace ricecal::sims {

struct SurfacePoint {
  double r_m = 0;  // distance from the tube axis (tube) or the back wall (box)
  double z_m = 0;  // highest particle surface in the bin
};

struct HeapFit {
  bool measurable = false;
  double angle_deg = 0;  // atan(-slope) in degrees; 0 for a bed at most 1.5 layers high
  int flank_points = 0;
  double flank_low_m = 0, flank_high_m = 0;  // the flank's height band
  std::string reason;                        // why not measurable ("" when measurable)
};
HeapFit fit_heap(const std::vector<SurfacePoint>& profile, double layer_m);

// fit_heap's angle, NaN when not measurable.
double repose_angle_deg(const std::vector<SurfacePoint>& profile, double layer_m);

}  // namespace ricecal::sims
