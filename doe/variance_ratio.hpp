#pragma once
// Two variances against each other, each estimated with its own degrees of freedom: the
// measured specimens' scatter against a model's scatter over its seeds.
//  - variance_ratio_test: F = s1²/s2² on (df1, df2) degrees of freedom, the two-sided test
//    of equal variances of normal samples (Snedecor's F; NIST/SEMATECH e-Handbook §1.3.5.9
//    "F-Test for Equality of Two Variances"): p = 2·min(P(F ≤ f), P(F ≥ f)), at most 1.
//  - log_variance_residual: the difference of the log variances in its own standard
//    deviations when the two variances are equal. ln(s²/σ²) of a normal sample with ν df is
//    ln(χ²_ν/ν), with mean ψ(ν/2) − ln(ν/2) and variance ψ'(ν/2) (Bartlett & Kendall 1946,
//    JRSS Suppl. 8:128), so
//      r = (ln s1² − ln s2² − [ψ(ν1/2) − ln(ν1/2)] + [ψ(ν2/2) − ln(ν2/2)]) / √(ψ'(ν1/2) + ψ'(ν2/2)),
//    ≈ N(0, 1); for large ν it is (ln s1² − ln s2²)/√(2/ν1 + 2/ν2), but at 2 df (3 seeds) that
//    form would count ψ'(1) = π²/6 as 1 and ignore a bias of −0.58. A sum of r² over
//    independent pairs is ≈ χ² with one df per pair.
//  - welch_satterthwaite_dof: the effective degrees of freedom of a sum of independent
//    variance estimates v_i with ν_i df each, ν = (Σ v_i)² / Σ v_i²/ν_i (Satterthwaite 1946,
//    Biometrics Bull. 2:110; Welch 1947, Biometrika 34:28): what a Student t of a residual
//    divided by √(SE² + s_seed²/m) takes.
// Pure functions on numbers; they know nothing of specimens or seeds.
//
// Errors (doe::Error):
//   doe.variance.451  a variance that is negative, NaN or infinite, or degrees of freedom < 1
#include <string>
#include <utility>
#include <vector>

namespace ricecal::doe {

struct VarianceRatioTest {
  bool testable = false;  // false: a variance is 0 (the ratio is 0 or infinite); see reason
  double f = 0;           // s1²/s2²
  int df1 = 0, df2 = 0;
  double p_lower = 1;      // P(F ≤ f)
  double p_upper = 1;      // P(F ≥ f)
  double p_two_sided = 1;  // 2·min(p_lower, p_upper), at most 1
  std::string reason;
};

// F test of var1 (df1) against var2 (df2).
VarianceRatioTest variance_ratio_test(double var1, int df1, double var2, int df2);

// The upper critical value F_{α; df1, df2}: P(F ≥ value) = α (a published F table's entry).
double f_upper_critical(double alpha, int df1, int df2);

// r of var1 (df1) against var2 (df2), both > 0 (the exact log-χ² moments above).
double log_variance_residual(double var1, int df1, double var2, int df2);

// ν of the sum of independent variance estimates {value, its df}; a component with value 0
// adds nothing; all values 0: the smallest df given (the sum is then exactly 0).
double welch_satterthwaite_dof(const std::vector<std::pair<double, double>>& components);

}  // namespace ricecal::doe
