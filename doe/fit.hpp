#pragma once
// Least-squares fit of a Model to coded settings and one response, by Householder QR of
// the column-scaled model matrix in model order (Eigen) with an explicit rank check. A Fit
// is data: coefficients in coded units with their inference, the ANOVA table,
// Design-Expert's fit statistics and residual diagnostics. Definitions (doe_anchors §1.2–1.4):
//   std_dev = √MS_residual, mean = ȳ, cv_pct = 100·std_dev/ȳ,
//   r2 = 1 − SS_res/SS_cor, adj_r2 = 1 − (SS_res/df_res)/(SS_cor/(n−1)),
//   press = Σ (e_i/(1−h_ii))², pred_r2 = 1 − PRESS/SS_cor,
//   adeq_precision = (max ŷ − min ŷ)/√(p·MS_res/n) over the runs.
// Coefficient: se = √(MS_res·[(XᵀX)⁻¹]_jj), t = b/se, p = 2·P(T > |t|) (gsl_cdf_tdist_Q),
// CI = b ± t_{1−α/2, df_res}·se, VIF_j = [C⁻¹]_jj of the correlation matrix C of the
// non-intercept columns (Design-Expert's VIF; 1 for orthogonal columns).
// Computed without cancellation: leverages h_ii = ‖row i of Q‖² (thin Q of the QR), VIFs from
// a QR of the centred columns (detail/collinearity.hpp), (XᵀX)⁻¹ = W Wᵀ with W = S⁻¹R⁻¹.
// A statistic that is undefined for the data (a constant response, a saturated model, a run
// with leverage 1) is NaN, and the fit says why in words: FitStatistics::undefined,
// Fit::inference_note, AnovaTable::test_note and Fit::warnings.
#include <Eigen/Dense>
#include <map>
#include <string>
#include <vector>

#include "doe/anova.hpp"
#include "doe/coding.hpp"
#include "doe/design.hpp"
#include "doe/model.hpp"

namespace ricecal::doe {

struct FitOptions {
  SumOfSquaresType ss_type = SumOfSquaresType::partial_type_iii;  // per-term SS in the ANOVA
  double confidence = 0.95;                                       // two-sided level of coefficient CIs, in (0, 1)
  double replicate_tolerance = 1e-6;  // max coded |Δ| per factor for runs to count as replicates
  bool require_lack_of_fit = false;   // true: doe.fit.205 when there are no replicated points
  // Term j is aliased (doe.fit.201) when its column, scaled to unit norm, lies within this
  // distance of the span of the earlier columns (|R_jj| of the QR in model order): a tolerance
  // relative to the column's own norm. The same bound applies to the centred columns behind VIF.
  double rank_tolerance = 1e-10;
  // A warning names the terms whose VIF exceeds this (R_j² > 1 − 1/near_alias_vif: the design
  // can hardly tell them from the other terms), and terms nearly constant over the runs.
  double near_alias_vif = 1000.0;
  // A run has leverage 1 (the model passes through it exactly) when 1 − h_ii <= this.
  double leverage_one_tolerance = 1e-10;
  std::vector<std::string> validate() const;
};

struct Coefficient {
  std::string term;        // DX label ("A", "AB", "A^2", "Intercept")
  std::string name_term;   // label with factor names ("x1*x2")
  double estimate = 0.0;   // coded-unit coefficient
  double std_error = 0.0;  // NaN when undefined (Fit::inference_note says why), also t, p, ci
  double t = 0.0;
  double p = 0.0;    // two-sided
  double vif = 1.0;  // 1 for the intercept; NaN when not computable (Fit::warnings)
  double ci_low = 0.0;
  double ci_high = 0.0;
};

// NaN marks a statistic the data leave undefined; `undefined` gives the reason for each.
struct FitStatistics {
  double std_dev = 0.0;
  double mean = 0.0;
  double cv_pct = 0.0;
  double r2 = 0.0;
  double adj_r2 = 0.0;
  double pred_r2 = 0.0;
  double press = 0.0;
  double adeq_precision = 0.0;
  std::map<std::string, std::string> undefined;  // field name ("r2") → why it is undefined, in words
};

struct Diagnostics {
  Eigen::VectorXd fitted;                // ŷ_i
  Eigen::VectorXd residual;              // e_i = y_i − ŷ_i
  Eigen::VectorXd leverage;              // h_ii = ‖Q_i‖²
  Eigen::VectorXd studentized_internal;  // e_i / (s·√(1 − h_ii)); NaN for a run with leverage 1
  Eigen::VectorXd studentized_external;  // e_i / (s_(i)·√(1 − h_ii)), s_(i) without run i
  Eigen::VectorXd cooks_distance;        // r_i² h_ii / (p (1 − h_ii))
};

struct Prediction {
  double mean = 0.0;                   // ŷ(x0)
  double se_mean = 0.0;                // s·√(x0ᵀ(XᵀX)⁻¹x0)
  double se_pred = 0.0;                // s·√(1 + x0ᵀ(XᵀX)⁻¹x0)
  double ci_low = 0.0, ci_high = 0.0;  // ŷ ± t·se_mean
  double pi_low = 0.0, pi_high = 0.0;  // ŷ ± t·se_pred (prediction interval)
};

struct Fit {
  Model model;
  std::vector<Coding> coding;         // one per factor (default_coding(k) when not given)
  Eigen::MatrixXd coded;              // runs × factors used in the fit
  Eigen::VectorXd y;                  // response per run
  Eigen::VectorXd beta;               // coded coefficients, in model.terms order
  Eigen::MatrixXd xtx_inverse;        // (XᵀX)⁻¹ = W Wᵀ, terms × terms
  Eigen::MatrixXd covariance_factor;  // W = S⁻¹R⁻¹: x0ᵀ(XᵀX)⁻¹x0 = ‖Wᵀx0‖² (a sum of squares)
  double ms_residual = 0.0;           // s²; NaN when the model is saturated
  std::size_t df_residual = 0;
  bool constant_response = false;  // max − min of y within 8ε of max |y|: nothing to explain
  // The residual is zero to within rounding (every |e_i| at most 8ε·max|y|, residual df > 0):
  // the model reproduces every run, and F, t and p would only measure round-off.
  bool exact_fit = false;
  FitOptions options;
  std::vector<Coefficient> coefficients;  // same order as model.terms
  AnovaTable anova;
  FitStatistics statistics;
  Diagnostics diagnostics;
  // Why the coefficients' standard errors, t, p and CIs (and prediction intervals) are
  // undefined, in words; "" when they are defined.
  std::string inference_note;
  // What a reader must know about this fit, in words with the fix: a constant response, a
  // saturated model, runs with leverage 1, near-aliased terms.
  std::vector<std::string> warnings;

  std::size_t runs() const { return static_cast<std::size_t>(y.size()); }
  bool saturated() const { return df_residual == 0; }
  double predict(const Eigen::VectorXd& coded_point) const;
  // Confidence and prediction intervals at a coded point (t quantile with df_residual).
  Prediction predict_interval(const Eigen::VectorXd& coded_point, double confidence = 0.95) const;
  std::vector<std::string> factor_names() const;
};

// Throws: doe.fit.204 (coded.rows() != y.size(), coded.cols() != model.factors or coding size),
// doe.fit.203 (NaN/Inf in y or coded; names the run, 1-based), doe.fit.202 (runs < terms),
// doe.fit.201 (rank deficient: names the first aliased term and the terms it is aliased with),
// doe.fit.205 (require_lack_of_fit without replicates), doe.fit.206 (bad options).
Fit fit_model(const Model& model, const Eigen::MatrixXd& coded, const Eigen::VectorXd& y,
              std::vector<Coding> coding = {}, const FitOptions& options = {});

// Convenience: coded settings and coding from a design (standard order rows; y in the same order).
Fit fit_model(const Model& model, const Design& design, const Eigen::VectorXd& y, const FitOptions& options = {});

}  // namespace ricecal::doe
