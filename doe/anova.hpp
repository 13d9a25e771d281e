#pragma once
// ANOVA table as data: rows {source, ss, df, ms, f, p} in Design-Expert's layout:
//   Model, one row per term (not the intercept), Residual, Lack of Fit, Pure Error, Cor Total.
// Per-term SS are Type III partial (default; SS of a term after all others,
// = b_j²/[(XᵀX)⁻¹]_jj for a 1-df term) or Type I sequential (in model order).
// With Type III the term SS need not add up to the Model SS (doe_anchors §1.1).
// Model SS = ‖ŷ − ȳ‖² (never negative; = SS_cor − SS_res with an intercept).
// F = MS/MS_residual for Model and terms, F = MS_LOF/MS_PE for Lack of Fit; p from
// GSL's F distribution upper tail (gsl_cdf_fdist_Q). F and p are absent when undefined
// (a constant response, a saturated model, a zero residual); test_note says why.
#include <optional>
#include <string>
#include <string_view>
#include <vector>

namespace ricecal::doe {

struct Fit;

enum class SumOfSquaresType { partial_type_iii, sequential_type_i };

struct AnovaRow {
  std::string source;       // "Model", term label (DX letters, e.g. "AB", "A^2"), "Residual",
                            // "Lack of Fit", "Pure Error", "Cor Total"
  double ss = 0.0;          // sum of squares
  double df = 0.0;          // degrees of freedom
  double ms = 0.0;          // ss / df (0 when df == 0)
  std::optional<double> f;  // F value, when defined
  std::optional<double> p;  // Prob > F, when defined
};

struct AnovaTable {
  SumOfSquaresType type = SumOfSquaresType::partial_type_iii;
  std::vector<AnovaRow> rows;
  // "" when Lack of Fit / Pure Error are computed; otherwise the reason, e.g.
  // "not computable: no replicated points" (the two rows are then absent).
  std::string lack_of_fit_note;
  // "" when F and p of the Model and term rows are computed; otherwise why they are not.
  std::string test_note;

  const AnovaRow* row(std::string_view source) const;  // nullptr when absent
};

// Recompute the table of a fit with another SS type (same data, same model).
AnovaTable anova(const Fit& fit, SumOfSquaresType type);

}  // namespace ricecal::doe
