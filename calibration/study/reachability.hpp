#pragma once
// What a fitted surface can reach inside its region: the smallest and largest
// prediction over the coded cube |x_i| <= 1 (NLopt multistart from every design
// point, doe::multistart_maximize), and the point whose prediction is nearest a
// target. A target outside [low, high] cannot be met inside this region; the
// study then says so and moves the region (surface_stage.cpp).
#include <Eigen/Dense>

#include "doe/fit.hpp"

namespace ricecal::calibration {

struct ReachableRange {
  double low = 0, high = 0;         // smallest and largest prediction in the region
  Eigen::VectorXd at_low, at_high;  // where (coded)
  Eigen::VectorXd nearest;          // coded point whose prediction is nearest the target
  double nearest_value = 0;         // its prediction
  bool contains(double target, double tolerance) const {
    return target >= low - tolerance && target <= high + tolerance;
  }
};

ReachableRange reachable_range(const doe::Fit& fit, double target);

}  // namespace ricecal::calibration
