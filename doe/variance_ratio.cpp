#include "doe/variance_ratio.hpp"

#include <gsl/gsl_cdf.h>
#include <gsl/gsl_sf_psi.h>

#include <algorithm>
#include <cmath>
#include <limits>

#include "doe/error.hpp"

namespace ricecal::doe {

namespace {

void check_variance(double v, const char* which) {
  if (!std::isfinite(v) || v < 0)
    throw Error("doe.variance.451", which,
                "a variance must be a finite number >= 0, found " + std::to_string(v) +
                    "; pass the square of a standard deviation");
}

void check_dof(double df, const char* which) {
  if (!(df >= 1))
    throw Error(
        "doe.variance.451", which,
        "degrees of freedom must be at least 1, found " + std::to_string(df) + "; a variance from n values has n - 1");
}

}  // namespace

VarianceRatioTest variance_ratio_test(double var1, int df1, double var2, int df2) {
  check_variance(var1, "var1");
  check_variance(var2, "var2");
  check_dof(df1, "df1");
  check_dof(df2, "df2");
  VarianceRatioTest t;
  t.df1 = df1;
  t.df2 = df2;
  if (var2 == 0) {
    t.reason = var1 == 0 ? "both variances are 0" : "the second variance is 0 (no scatter to compare against)";
    t.f = var1 == 0 ? 0 : std::numeric_limits<double>::infinity();
    return t;
  }
  if (var1 == 0) {
    t.reason = "the first variance is 0 (no scatter to compare)";
    return t;
  }
  t.testable = true;
  t.f = var1 / var2;
  t.p_lower = gsl_cdf_fdist_P(t.f, df1, df2);
  t.p_upper = gsl_cdf_fdist_Q(t.f, df1, df2);
  t.p_two_sided = std::min(1.0, 2 * std::min(t.p_lower, t.p_upper));
  return t;
}

double f_upper_critical(double alpha, int df1, int df2) {
  if (!(alpha > 0 && alpha < 1))
    throw Error("doe.variance.451", "alpha", "a level must lie in (0, 1), found " + std::to_string(alpha));
  check_dof(df1, "df1");
  check_dof(df2, "df2");
  return gsl_cdf_fdist_Qinv(alpha, df1, df2);
}

double log_variance_residual(double var1, int df1, double var2, int df2) {
  check_variance(var1, "var1");
  check_variance(var2, "var2");
  check_dof(df1, "df1");
  check_dof(df2, "df2");
  if (var1 == 0 || var2 == 0)
    throw Error("doe.variance.451", var1 == 0 ? "var1" : "var2",
                "the log of a variance of 0 is not finite; compare only variances > 0");
  // E and Var of ln(χ²_ν/ν): ψ(ν/2) − ln(ν/2) and ψ'(ν/2).
  auto bias = [](int df) { return gsl_sf_psi(0.5 * df) - std::log(0.5 * df); };
  const double sd = std::sqrt(gsl_sf_psi_1(0.5 * df1) + gsl_sf_psi_1(0.5 * df2));
  return (std::log(var1) - std::log(var2) - bias(df1) + bias(df2)) / sd;
}

double welch_satterthwaite_dof(const std::vector<std::pair<double, double>>& components) {
  if (components.empty()) throw Error("doe.variance.451", "components", "no variance component given");
  double sum = 0, denominator = 0, smallest = std::numeric_limits<double>::infinity();
  for (const auto& [v, df] : components) {
    check_variance(v, "component value");
    if (!(df >= 1)) check_dof(df, "component dof");
    smallest = std::min(smallest, df);
    sum += v;
    if (v > 0 && std::isfinite(df)) denominator += v * v / df;
  }
  if (sum == 0) return smallest;
  if (denominator == 0) return std::numeric_limits<double>::infinity();  // every component known exactly
  return sum * sum / denominator;
}

}  // namespace ricecal::doe
