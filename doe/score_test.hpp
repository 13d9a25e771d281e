#pragma once
// The Lagrange-multiplier (Rao score) test for an effect left out of a weighted least-squares
// calibration: does adding parameters γ (absent at γ = 0) to a fitted model lower χ² by more
// than chance? Only the base fit is needed (Rao 1948; the form for least squares in
// ../shared/reference/discrepancy_anchors.md §1.5; statsmodels RegressionResults.compare_lm_test).
//
// Inputs, all whitened by the measurement σ:
//   r  (n)    residuals (y − f(θ̂))/σ at the base fit;
//   J  (n×p)  the base parameters' sensitivities (∂f/∂θ or ∂r/∂θ: the sign does not matter);
//   g  (n×q)  the candidate effect's sensitivity ∂f/∂γ / σ at γ = 0 (model, not residual,
//             so that γ̂₁ > 0 means the effect raises the model toward the data).
// With M = I − J(JᵀJ)⁻¹Jᵀ (computed by Householder QR of J, never the normal equations):
//   U       = gᵀMr                          the score (at the base optimum Jᵀr = 0, so Mr = r)
//   LM      = rᵀMg(gᵀMg)⁻¹gᵀMr / s²         ~ χ²_q under "γ = 0"; s² = 1 when σ is absolute,
//                                           s² = χ²/(n − p) (χ² = rᵀr) when σ is only relative
//   predicted_chi2_drop = rᵀMg(gᵀMg)⁻¹gᵀMr  the χ² decrease a refit with γ free gives for a
//                                           locally linear model (exact for a linear one)
//   γ̂₁     = (gᵀMg)⁻¹gᵀMr                  the one-step (Gauss–Newton) estimate of γ
//   se(γ̂₁) = √(s²·diag((gᵀMg)⁻¹))
//   ρ²_j    = 1 − ‖Mg_j‖²/‖g_j‖²            confounding of column j with the base parameters:
//                                           the R² of g_j regressed on J (no intercept). It is
//                                           per column and ignores the other columns of g;
//                                           near 1 the data cannot tell the effect from a
//                                           re-tuned base parameter.
// statsmodels' compare_lm_test (non-robust) is n·R² of r on [J, g] = n·predicted_chi2_drop/χ².
//
// Not testable (testable = false, `reason` in words, lm = 0, p_value = 1, γ̂₁ empty) when a
// column of g is zero, lies inside span(J) (‖Mg_j‖ ≤ 1e-8·‖g_j‖) or inside span(J and the
// earlier columns of g), or when q > n − p. A zero column has no ρ² (nullopt).
//
// Errors (doe::Error):
//   doe.score.411  mismatched sizes (r, J, g rows), no column in g, or n ≤ p
//   doe.score.412  a NaN or infinite entry (names the array and the entry)
//   doe.score.413  J is rank-deficient (names the dependent column): the base fit is singular
#include <Eigen/Dense>

#include <optional>
#include <string>
#include <vector>

namespace ricecal::doe {

struct ScoreTestOptions {
  bool scale_by_residual_variance = false;  // σ relative: divide LM by s² = χ²/(n − p)
};

struct ScoreTest {
  int n = 0, p = 0, q = 0;  // residuals, base parameters, effect parameters (q = the test's df)
  bool testable = false;
  std::string reason;              // why not testable, in words ("" when testable)
  double lm = 0;                   // the statistic, χ²_q under the null
  double p_value = 1;              // P(χ²_q > lm), GSL
  double predicted_chi2_drop = 0;  // in the whitening of r (not divided by s²)
  double scale = 1;                // s² used (1 with absolute σ)
  double chi2 = 0;                 // rᵀr of the base fit
  double base_stationarity = 0;  // ‖r − Mr‖/‖r‖: ≈ 0 at the base optimum; large means r is not a fit's residual
  Eigen::VectorXd score;         // U = gᵀMr (q)
  Eigen::VectorXd effect_estimate;                 // γ̂₁ (q); empty when not testable
  Eigen::VectorXd effect_standard_errors;          // (q); empty when not testable
  std::vector<std::optional<double>> confounding;  // ρ²_j per column of g (q)
};

ScoreTest score_test(const Eigen::VectorXd& r, const Eigen::MatrixXd& J, const Eigen::MatrixXd& g,
                     const ScoreTestOptions& options = {});

}  // namespace ricecal::doe
