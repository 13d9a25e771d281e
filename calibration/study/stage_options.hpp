#pragma once
// What each stage of a study can be told. Every field has a default (the
// automatic choice) and a one-line comment; a study overrides any of them in
// its stage entry ("stages": [{"kind": "screening", "runs": 20}, ...]).
#include <nlohmann/json.hpp>

#include <cstdint>
#include <limits>
#include <map>
#include <optional>
#include <string>
#include <variant>
#include <vector>

namespace ricecal::calibration {

struct ScreeningOptions {
  std::string design = "plackett_burman";  // "plackett_burman" | "fractional_factorial" | "full_factorial"
  int runs = 0;                            // Plackett-Burman N (12, 20, 24); 0 = the smallest that holds the factors
  std::vector<std::string> generators;     // fractional factorial generators ("D=ABC")
  int centre_points = 0;                   // centre runs added to the design (fitted with it)
  double alpha = 0.05;                     // a factor is significant when its effect's p < alpha
  int max_significant = 3;                 // keep at most this many significant factors (largest |t| first)
  std::vector<std::string> significant;    // override: the factors to carry on, whatever the p-values say
  int scatter_seeds = 3;                   // seeds run at the centre to show the seed scatter (0 = none)
  bool one_at_a_time = true;               // also each factor alone at low and high (2k runs): its effect
                                           // free of the design's aliasing with interactions
  std::map<std::string, double> probe;     // where the scatter and one-at-a-time runs sit: these factor values,
                                           // the rest at the centre (default: the centre)
  double no_effect_pct = 0.1;              // |effect| below this % of the mean response = "no effect"
  std::string response;                    // response the choice is made on ("" = the first with a goal)
};

struct PathOptions {
  std::string method = "steepest";  // "steepest" (steps ∝ coefficients) | "corner" (equal coded steps, the article's)
  std::vector<std::string> factors;  // factors moved ("" = the significant ones of the screening)
  std::string base_factor;           // steepest: factor whose coded step is base_step ("" = the largest |b|)
  double base_step = 0.5;            // coded step (screening half-ranges) of the base factor per path step
  int corner_steps = 4;              // corner: steps from one corner to the opposite one
  int max_steps = 12;                // steps at most (after the origin), extensions included
  std::string response;              // response followed ("" = the screening's)
};

struct SurfaceOptions {
  std::string design = "box_behnken";   // "box_behnken" | "central_composite"
  int centre_points = -1;               // -1 = the design's default (Box-Behnken 5, CCD 6)
  std::string ccd_alpha = "rotatable";  // "rotatable" | "face" | "orthogonal" | a number
  std::vector<std::string> factors;     // factors varied ("" = the path's, else the significant ones)
  std::optional<int> centre_step;       // override: path step at the centre (default: nearest the target)
  std::map<std::string, std::pair<double, double>> region;  // override: {factor: [low, high]} actual units
  double min_half_range = 0.1;           // smallest half-range, in screening half-ranges (flat path directions)
  std::string model = "quadratic";       // "linear" | "2fi" | "quadratic"
  bool eliminate = true;                 // backward elimination of terms after the full fit
  double alpha_out = 0.10;               // elimination removes terms with p > alpha_out
  std::string extend = "path";           // unreachable target: "path" (move along the path) | "optimum" | "none"
  int max_extensions = 3;                // region moves at most
  std::string on_unreachable = "error";  // after the last extension: "error" (exit 2) | "continue" (flagged)
  std::string response;                  // response the reachability is judged on ("" = the first with a goal)
};

struct OptimumOptions {
  std::uint64_t seed = 1;    // seed of the random starts (NLopt multistart)
  int random_starts = 30;    // random starts besides every design point
  int max_solutions = 5;     // distinct solutions reported
  double confidence = 0.95;  // level of the prediction interval
};

struct VerificationOptions {
  int runs = 3;                         // fresh seeds run at the optimum
  std::vector<std::uint64_t> seeds;     // override: the seeds (default: base + 1000, base + 1001, ...)
  std::string at = "";                  // "optimum" | "least_squares" ("" = the last of them that ran)
  std::map<std::string, double> point;  // override: factor values (actual units) to verify
};

struct LeastSquaresOptions {
  std::vector<std::string> factors;           // factors fitted ("" = the surface's, else the significant, else all)
  std::string start = "";                     // "optimum" | "centre" ("" = the optimum when there is one)
  std::map<std::string, double> start_point;  // override: starting values (actual units)
  double relative_step = 1e-3;                // finite-difference step, relative to the coded range
  int max_iterations = 50;                    // Levenberg-Marquardt iterations at most
  double tolerance = 1e-8;                    // relative change of chi2 / step at which the fit stops
  bool central_differences = false;           // central instead of forward differences
  bool stop_below_step = false;               // stop when a step is shorter than relative_step (noisy responses)
  std::uint64_t seed = 0;                     // common seed of every run (0 = the study's base seed)
  double box_half_ranges = 5;  // search box: the screening centre ± this many half-ranges, within the limits
  std::string data;            // what is fitted: "responses" (their "measured" blocks) | "measurements" (every
                               // condition of the study's measurements files) ("" = responses when one is measured)
};

using StageOptions = std::variant<ScreeningOptions, PathOptions, SurfaceOptions, OptimumOptions, VerificationOptions,
                                  LeastSquaresOptions>;

struct StageSpec {
  std::string kind;     // "screening", "path", "surface", "optimum", "verification", "least_squares"
  std::string pointer;  // "/stages/2"
  StageOptions options;
  nlohmann::json given;  // the stage entry as written
};

}  // namespace ricecal::calibration
