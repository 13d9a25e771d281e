#pragma once
// Printed versus computed, cell by cell: every value a printed block of an
// analyze-file carries is set beside the value recomputed from the file's data, with
// the verdict "agrees to printed precision" or "disagrees".
//   anova        SS, df, MS, F, p of each printed row (terms resolved by label)
//   fit          R (= √R²), R², adjusted R², predicted R², std dev, mean, C.V. %, PRESS, Adeq Precision
//   coefficients each printed term of the coded or actual equation (full or reduced model)
//   optimum      ŷ at the printed settings vs the goal's target (the interval ŷ spans over the
//                rounding of the printed settings counts as agreement), the verification mean,
//                and the relative error |mean − target|/target
//   path         each intermediate step vs the equal-step progression between the first and last
//                printed steps, and the chosen step vs the step whose response is nearest the target
#include <optional>
#include <string>
#include <vector>

#include "calibration/analysis/analysis.hpp"

namespace ricecal::calibration {

struct CellComparison {
  std::string row;     // "Model", "x2", "Intercept", "r2", "step 3"
  std::string column;  // "SS", "df", "MS", "F", "p", "coefficient", "value", "x5"
  PrintedValue printed;
  std::optional<double> computed;  // absent when nothing corresponds (e.g. a label naming no factor)
  std::optional<doe::Term> term;   // the term the row's label resolves to, when it does
  bool agrees = false;
  int explained_by = -1;  // index into FileAudit::explanations, set by the audit
};

struct BlockComparison {
  const PrintedBlock* block = nullptr;
  std::string title;  // "Table 9, y1: ANOVA (full model)"
  std::vector<CellComparison> cells;
  std::vector<std::string> notes;  // computed facts shown with the block
  std::size_t agreeing() const;
};

std::vector<BlockComparison> compare_printed(const AnalyzeFile& file, const Analysis& analysis);

// The DX-style ANOVA row name for a printed label ("lack_of_fit" → "Lack of Fit"), or "".
std::string special_anova_row(const std::string& label);

// The range of ŷ over the box spanned by printed settings ± half a unit of their last
// digit (factors not set stay at `centre_actual`), coded with `coding`.
std::pair<double, double> prediction_span(const doe::Fit& fit, const std::vector<doe::Coding>& coding,
                                          const std::vector<std::pair<std::size_t, PrintedValue>>& settings,
                                          const Eigen::VectorXd& centre_actual);

// The fitted model (full or reduced) a printed block refers to.
const doe::Fit& block_fit(const PrintedBlock& block, const AnalyzeFile& file, const Analysis& analysis);

}  // namespace ricecal::calibration
