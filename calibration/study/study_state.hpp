#pragma once
// What the stages of a study hand on to the ones after them, and the record
// of everything they did (the "stages" of the result JSON). A stage reads the
// typed outcome of earlier stages and appends its record; nothing else is
// shared, so a rerun that takes every run from the store ends in the same state.
#include <Eigen/Dense>
#include <nlohmann/json.hpp>

#include <optional>
#include <string>
#include <vector>

#include "calibration/analysis/analysis.hpp"
#include "calibration/analysis/analyze_file.hpp"
#include "doe/coding.hpp"

namespace ricecal::calibration {

struct ScreeningOutcome {
  std::vector<doe::Coding> coding;       // every factor, in scaled units (log10 for log factors)
  std::vector<std::size_t> significant;  // factor indices carried on, largest |t| first
  std::size_t response = 0;              // response the choice was made on
  Eigen::VectorXd linear;                // coded linear coefficient of every factor (that response)
  double intercept = 0;                  // predicted response at the centre
};

// A straight line of points in the screening's coded space: point(s) = origin + s * delta.
struct PathOutcome {
  std::vector<std::size_t> factors;  // the factors that move
  Eigen::VectorXd origin, delta;     // coded (screening coding), one entry per path factor
  std::vector<int> steps;            // the step numbers in the table, in walking order
  std::vector<double> responses;     // mean response at each of them
  int chosen = 0;                    // step nearest the target (or best)
  bool reached = false;              // the response passed the target (or peaked)
  std::size_t response = 0;
};

struct SurfaceOutcome {
  std::vector<std::size_t> factors;  // varied factors
  std::vector<doe::Coding> coding;   // their coding (scaled units)
  std::vector<double> base;          // every factor's value (actual) where it is not varied
  AnalyzeFile file;                  // the analysis input (runs, responses, model)
  Analysis analysis;
  bool reached = true;  // the target lies inside the surface's reachable range
};

struct PointOutcome {                                                   // an optimum or a least-squares estimate
  std::vector<double> point;                                            // every factor, actual units
  std::string from;                                                     // "optimum" | "least_squares"
  nlohmann::ordered_json predicted = nlohmann::ordered_json::object();  // response -> {mean, pi_low, pi_high}
};

struct StudyState {
  std::optional<ScreeningOutcome> screening;
  std::optional<PathOutcome> path;
  std::optional<SurfaceOutcome> surface;
  std::optional<PointOutcome> optimum;
  std::optional<PointOutcome> least_squares;
  std::optional<PointOutcome> verified;                                   // the point the verification ran at
  nlohmann::ordered_json stages = nlohmann::ordered_json::array();        // one record per finished stage
  nlohmann::ordered_json reachability = nlohmann::ordered_json::array();  // every reachability finding, in order
  std::vector<std::string> notes;                                         // automatic choices, in words
};

}  // namespace ricecal::calibration
