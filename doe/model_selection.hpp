#pragma once
// Comparing and checking least-squares fits: information criteria, Bayes-factor words,
// likelihood-ratio and multiple-testing corrections, χ²/dof, a residual trend test, the
// lack-of-fit F test with replicates and leave-one-group-out cross-validation. Pure functions
// of plain numbers; sources in ../shared/reference/discrepancy_anchors.md §1.3, §1.4, §1.5, §1.7.
//
// Errors (doe::Error):
//   doe.select.421  a count out of range (n < 1, k < 0, dof < 0, extra parameters < 1, groups < 1)
//   doe.select.422  a NaN, infinite or negative χ² / sum of squares, or a p-value outside [0, 1]
//   doe.select.423  mismatched sizes (residuals, σ and covariate; conditions and predictions)
//   doe.select.424  a σ ≤ 0, a condition without values, or a count n < 1
#include <Eigen/Dense>

#include <functional>
#include <optional>
#include <string>
#include <vector>

namespace ricecal::doe {

// --- Information criteria ------------------------------------------------------------------
// With Gaussian errors and absolute σ, −2 ln L = χ² + constant, and the constant (the same for
// every model fitted to the same data) is dropped: AIC = χ² + 2k, BIC = χ² + k·ln n,
// AICc = AIC + 2k(k + 1)/(n − k − 1) (Hurvich & Tsai 1989), undefined when n − k − 1 ≤ 0.
// With σ estimated, pass gaussian_minus_two_log_likelihood(rss, n) and count σ or not as the
// comparison requires (statsmodels counts the regression coefficients only).
struct InformationCriteria {
  double minus_two_log_likelihood = 0;
  int n = 0, k = 0;  // observations, fitted parameters
  double aic = 0, bic = 0;
  std::optional<double> aicc;  // nullopt when n − k − 1 ≤ 0 (see note)
  std::string note;            // why aicc is missing ("" otherwise)
};
InformationCriteria information_criteria(double minus_two_log_likelihood, int n, int k);

// n·(ln(2π·rss/n) + 1): −2 ln L at the maximum-likelihood σ² = rss/n (statsmodels' −2·llf).
double gaussian_minus_two_log_likelihood(double rss, int n);

// --- Bayes factors in words (Kass & Raftery 1995, the 2 ln B scale) ------------------------
enum class EvidenceStrength { weak, positive, strong, very_strong };
// |2 ln B| in [0, 2): weak; [2, 6): positive; [6, 10]: strong; above 10: very strong.
EvidenceStrength kass_raftery(double two_log_bayes_factor);
const char* to_string(EvidenceStrength s);  // "weak", "positive", "strong", "very strong"

struct Evidence {
  double two_log_bayes_factor = 0;  // 2 ln B(extended : base) ≈ −ΔBIC = BIC_base − BIC_extended
  EvidenceStrength strength = EvidenceStrength::weak;
  bool favours_extended = false;  // 2 ln B > 0
  std::string words;              // e.g. "very strong evidence for the extended model (2 ln B ≈ 29.8 from ΔBIC)"
};
// Schwarz's approximation ΔBIC ≈ −2 ln B (Kass & Raftery 1995, §4.1.3).
Evidence bic_evidence(double bic_base, double bic_extended);

// --- Nested fits -----------------------------------------------------------------------------
// Δχ² = χ²_base − χ²_extended ~ χ²_q for q extra parameters (absolute σ). A negative Δχ²
// beyond rounding (1e-9·χ²_base) means the fits are not nested or the extended fit did not
// converge: p_value is then nullopt and the note says so.
struct LikelihoodRatioTest {
  double statistic = 0;  // Δχ² (0 when within rounding of 0)
  int df = 0;
  std::optional<double> p_value;
  std::string note;
};
LikelihoodRatioTest likelihood_ratio_test(double chi2_base, double chi2_extended, int extra_parameters);

// Family-wise adjusted p-values, in the input order, capped at 1: Holm's step-down
// (Holm 1979: p_(i)·(m − i + 1), made monotone) and Bonferroni (m·p).
std::vector<double> holm_adjust(const std::vector<double>& p_values);
std::vector<double> bonferroni_adjust(const std::vector<double>& p_values);

// --- Goodness of fit ---------------------------------------------------------------------------
// χ²/dof and P(χ²_dof > χ²) (upper tail: small p = misfit beyond the measurement noise).
// dof = 0 leaves both undefined (nullopt, note).
struct GoodnessOfFit {
  double chi2 = 0;
  int dof = 0;
  std::optional<double> ratio, p_value;
  std::string note;
};
GoodnessOfFit chi2_goodness_of_fit(double chi2, int dof);

// Weighted straight-line trend of residuals e_i (σ_i their standard deviations) against a
// covariate x_i: weights 1/σ_i², slope b = Σw(x − x̄)(e − ē)/Σw(x − x̄)², x̄ and ē weighted means.
//   known σ (default): SE = 1/√Σw(x − x̄)², z = b/SE, two-sided normal p (the score test of a
//     linear term after a free offset: z² = LM with J = 1/σ, g = x/σ);
//   σ relative: SE scaled by s² = Σw(e − a − bx)²/(n − 2), t = b/SE, two-sided t_{n−2} p
//     (statsmodels WLS bse and pvalues).
// The residuals' own fitted parameters are not projected out here; for that, use score_test
// with the calibrated sensitivities as J. A covariate with one value is not testable.
struct TrendTest {
  bool testable = false;
  std::string reason;  // why not ("" when testable)
  bool known_sigma = true;
  double intercept = 0, slope = 0, standard_error = 0;
  double statistic = 0;  // z (known σ) or t
  int df = 0;            // n − 2 (used by the t form only)
  double p_value = 1;    // two-sided
};
TrendTest residual_trend(const Eigen::VectorXd& residuals, const Eigen::VectorXd& sigma,
                         const Eigen::VectorXd& covariate, bool known_sigma = true);

// Lack-of-fit F test with replicates (Montgomery, Applied Statistics and Probability for
// Engineers §11-5; NIST e-Handbook 4.4.4): m conditions with n_i values each, N = Σn_i, model
// prediction ŷ_i per condition from a fit with p parameters, common σ:
//   SS_PE = Σ(n_i − 1)s_i², df_PE = N − m;  SS_LOF = Σn_i(ȳ_i − ŷ_i)², df_LOF = m − p;
//   F = (SS_LOF/df_LOF)/(SS_PE/df_PE), p = P(F_{df_LOF, df_PE} > F).
// Not testable (note) when df_PE = 0 (no replicates), df_LOF ≤ 0 or SS_PE = 0.
struct ConditionSample {
  double mean = 0, sd = 0;  // sd: sample standard deviation of the n values (0 for n = 1)
  int n = 0;
};
struct LackOfFitTest {
  bool testable = false;
  std::string reason;
  double ss_pure_error = 0, ss_lack_of_fit = 0;
  int df_pure_error = 0, df_lack_of_fit = 0;
  double f = 0, p_value = 1;
};
LackOfFitTest lack_of_fit(const std::vector<ConditionSample>& conditions, const Eigen::VectorXd& predicted,
                          int parameters);
LackOfFitTest lack_of_fit(const std::vector<std::vector<double>>& replicates, const Eigen::VectorXd& predicted,
                          int parameters);

// --- Leave-one-group-out cross-validation ---------------------------------------------------------
// For every group g = 0..groups−1, predict_held_out(g) refits the model without group g and
// returns the whitened prediction errors (y − ŷ)/σ of group g's observations. A fold whose
// callback throws is kept with ok = false and its message; the CV error is then undefined.
//   cv_chi2 = Σ over folds of Σ errors², cv_rms = √(cv_chi2 / observations).
// Folds run in order on the calling thread (the callback may run its simulations in parallel).
struct CrossValidationFold {
  int group = 0;
  bool ok = false;
  std::string message;  // the callback's error when !ok
  Eigen::VectorXd errors;
  double sum_of_squares = 0;
};
struct CrossValidation {
  std::vector<CrossValidationFold> folds;
  int observations = 0;
  std::optional<double> cv_chi2, cv_rms;
  std::string note;  // names the failed folds
};
CrossValidation leave_one_group_out(int groups, const std::function<Eigen::VectorXd(int held_out)>& predict_held_out);

}  // namespace ricecal::doe
