#pragma once
// Numerical optimisation of overall desirability over the coded region, as Design-Expert
// does it (doe_anchors §1.6): a derivative-free local search (NLopt, Nelder–Mead with
// bounds by default) from every design point plus `random_starts` seeded random points;
// the best distinct solutions (de-duplicated by coded distance) are returned, each with
// coded and actual settings, predicted responses with prediction intervals
// (ŷ ± t·s·√(1 + x0ᵀ(XᵀX)⁻¹x0)), the individual d_i and D. Deterministic given the seed.
// Desirability has flat zero plateaus; like DX's "tail", the first search maximises
// D + 10⁻³·mean_i(s_i), where s_i is an unbounded linear version of d_i that keeps a slope
// outside the limits; each distinct optimum is then polished on D alone and ranked on D.
#include <Eigen/Dense>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

#include "doe/desirability.hpp"
#include "doe/fit.hpp"

namespace ricecal::doe {

enum class Region { cuboidal, spherical };

struct OptimizeOptions {
  std::uint64_t seed = 20240101;       // seed of the random starting points (mt19937_64)
  std::size_t random_starts = 30;      // random starts in addition to every design point
  Region region = Region::cuboidal;    // cuboidal: |x_i| <= radius; spherical: ‖x‖ <= radius
  double radius = 1.0;                 // coded half-width of the cube or radius of the sphere (e.g. α of a CCD)
  std::size_t max_evaluations = 4000;  // per local search
  double xtol = 1e-9;                  // NLopt absolute tolerance on coded x
  double duplicate_distance = 0.05;    // coded Euclidean distance under which solutions are the same
  std::size_t max_solutions = 10;      // solutions returned, best first
  double confidence = 0.95;            // level of the prediction intervals
  std::vector<std::string> validate() const;
};

struct Solution {
  Eigen::VectorXd coded;              // factor settings, coded
  Eigen::VectorXd actual;             // factor settings, actual units
  std::vector<Prediction> responses;  // one per fit: ŷ with CI and PI
  std::vector<double> d;              // individual desirabilities, one per goal
  double desirability = 0.0;          // overall D
};

// fits[i] predicts the response of goals[i]; all fits share the factors and coding of fits[0].
// Starts: the coded rows of fits[0] (inside the region) + random_starts random points.
// Throws doe.optimize.301 (bad goal), doe.optimize.302 (no fits, size mismatch, bad options).
std::vector<Solution> optimize(const std::vector<Fit>& fits, const std::vector<ResponseGoal>& goals,
                               const OptimizeOptions& options = {});

// General multi-start maximiser of f over the coded region (the engine of optimize()).
// Returns distinct local maxima, best first, as (x, f(x)) pairs.
struct LocalOptimum {
  Eigen::VectorXd x;
  double value = 0.0;
};
std::vector<LocalOptimum> multistart_maximize(const std::function<double(const Eigen::VectorXd&)>& f,
                                              std::size_t dimensions, const std::vector<Eigen::VectorXd>& starts,
                                              const OptimizeOptions& options = {});

}  // namespace ricecal::doe
