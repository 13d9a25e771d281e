#pragma once
// Paths away from a design centre (Myers, Montgomery & Anderson-Cook, RSM §5.2):
// steepest ascent/descent from a first-order fit — steps proportional to the coded
// coefficients, Δx_j = b_j · Δx_base / |b_base| — and the equal-coded-step path between
// two points (e.g. two corners of the region).
#include <Eigen/Dense>
#include <optional>
#include <string>
#include <vector>

#include "doe/design.hpp"

namespace ricecal::doe {

struct Fit;

struct SteepestPathOptions {
  std::optional<std::size_t> base_factor;  // factor whose coded step is `base_step`; empty = largest |b|
  double base_step = 1.0;                  // coded step of the base factor per path step (> 0)
  std::size_t steps = 5;                   // number of steps after the origin (>= 1)
  bool descent = false;                    // true: move against the gradient (minimise)
  bool include_origin = true;              // first point is the centre (step 0)
  std::vector<std::string> validate() const;
};

// Path from the centre along ±b (b = coded linear coefficients, one per factor). The
// returned Design has kind "steepest_path", rows = path points in order, coded and
// (via coding) actual settings. Throws doe.design.116 (all b zero, bad options),
// doe.design.117 (b.size() != coding.size()).
Design steepest_path(const Eigen::VectorXd& linear_coefficients, std::vector<Coding> coding,
                     const SteepestPathOptions& options = {});

// Same, taking b from the linear terms of a fit (terms A, B, ... absent from the model count as 0).
Design steepest_path(const Fit& first_order_fit, const SteepestPathOptions& options = {});

// `steps` + 1 equally spaced points from `from` to `to` in coded space (kind "corner_path").
Design corner_path(const Eigen::VectorXd& from, const Eigen::VectorXd& to, std::vector<Coding> coding,
                   std::size_t steps);

}  // namespace ricecal::doe
