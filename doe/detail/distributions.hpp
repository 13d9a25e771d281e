#pragma once
// The distribution functions used by the fit and the ANOVA, all from GSL (one place to
// change them). GSL's t quantile is consistent with its CDF to ~1e-15; note that
// scipy's stats.t.ppf (used by statsmodels) differs from it by ~1e-9 relative.
namespace ricecal::doe::detail {

double t_quantile(double p, double df);              // t with P(T <= t) = p
double t_two_sided_p(double t, double df);           // 2·P(T > |t|)
double f_upper_p(double f, double df1, double df2);  // P(F > f)

}  // namespace ricecal::doe::detail
