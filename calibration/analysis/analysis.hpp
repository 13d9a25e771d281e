#pragma once
// The computation behind `ricecal analyze`: for every response of an analyze-file,
// the full fit (ANOVA, fit statistics, coefficients, coded and actual equations),
// the backward elimination when the file asks for it, and the desirability optimum
// toward the file's goals. Pure: the same file gives the same Analysis.
#include <optional>
#include <string>
#include <vector>

#include "calibration/analysis/analyze_file.hpp"
#include "doe/elimination.hpp"
#include "doe/equation.hpp"
#include "doe/fit.hpp"
#include "doe/optimize.hpp"

namespace ricecal::calibration {

struct ResponseAnalysis {
  std::string response;
  doe::Fit full;                                // the model of the file, all terms
  std::optional<doe::Elimination> elimination;  // backward elimination, when the file asks for it
  doe::Polynomial coded_full, actual_full;      // equations of the full fit
  doe::Polynomial coded_final, actual_final;    // of the final fit (reduced, or full)

  // True when elimination removed at least one term (the final model is then "reduced").
  bool reduced() const { return elimination && !elimination->steps.empty(); }
  const doe::Fit& final_fit() const { return elimination ? elimination->fit : full; }
};

struct OptimumResult {
  std::vector<doe::ResponseGoal> goals;     // as given to the optimiser (limits filled in)
  std::vector<std::size_t> response_index;  // response of each goal
  std::vector<doe::Solution> solutions;     // best first
};

struct Analysis {
  std::vector<doe::Coding> coding;  // per factor
  Eigen::MatrixXd coded;            // runs × factors
  std::vector<ResponseAnalysis> responses;
  std::optional<OptimumResult> optimum;  // when the file has goals
  std::vector<std::string> notes;        // asymmetric levels, elimination steps ...
};

// Coding of the file's factors (Design-Expert: coded 0 at the midpoint of low/high).
std::vector<doe::Coding> file_coding(const AnalyzeFile& file);
// The file's model as doe::Model.
doe::Model file_model(const AnalyzeFile& file);

// Throws calibration::Error analyze.fit.201 (naming the response) when the statistics
// layer refuses the fit (fewer runs than terms, singular design, ...).
Analysis analyze(const AnalyzeFile& file);

}  // namespace ricecal::calibration
