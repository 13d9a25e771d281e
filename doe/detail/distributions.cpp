#include "doe/detail/distributions.hpp"

#include <gsl/gsl_cdf.h>

#include <cmath>

namespace ricecal::doe::detail {

double t_quantile(double p, double df) { return gsl_cdf_tdist_Pinv(p, df); }

double t_two_sided_p(double t, double df) { return 2.0 * gsl_cdf_tdist_Q(std::abs(t), df); }

double f_upper_p(double f, double df1, double df2) { return gsl_cdf_fdist_Q(f, df1, df2); }

}  // namespace ricecal::doe::detail
