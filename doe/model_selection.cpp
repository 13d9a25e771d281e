#include "doe/model_selection.hpp"

#include <gsl/gsl_cdf.h>

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <numbers>
#include <numeric>

#include "doe/error.hpp"

namespace ricecal::doe {

namespace {

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.4g", v);
  return b;
}

void require_chi2(double v, const char* what) {
  if (!std::isfinite(v) || v < 0) throw Error("doe.select.422", what, num(v) + " must be a finite number >= 0");
}

void require_count(long long v, long long min, const char* what) {
  if (v < min) throw Error("doe.select.421", what, std::to_string(v) + " must be at least " + std::to_string(min));
}

}  // namespace

// --- information criteria --------------------------------------------------------------------

InformationCriteria information_criteria(double m2ll, int n, int k) {
  if (!std::isfinite(m2ll)) throw Error("doe.select.422", "-2 ln L", "must be a finite number");
  require_count(n, 1, "n");
  require_count(k, 0, "k");
  InformationCriteria c;
  c.minus_two_log_likelihood = m2ll;
  c.n = n;
  c.k = k;
  c.aic = m2ll + 2.0 * k;
  c.bic = m2ll + k * std::log(static_cast<double>(n));
  const int room = n - k - 1;
  if (room > 0)
    c.aicc = c.aic + 2.0 * k * (k + 1) / room;
  else
    c.note = "AICc is undefined: it needs n > k + 1, here n = " + std::to_string(n) + " and k = " + std::to_string(k) +
             "; add conditions or compare by BIC";
  return c;
}

double gaussian_minus_two_log_likelihood(double rss, int n) {
  require_chi2(rss, "rss");
  require_count(n, 1, "n");
  if (rss == 0) throw Error("doe.select.422", "rss", "is 0: the likelihood with estimated σ is unbounded");
  return n * (std::log(2 * std::numbers::pi * rss / n) + 1);
}

// --- evidence words ---------------------------------------------------------------------------------

EvidenceStrength kass_raftery(double two_log_b) {
  const double a = std::abs(two_log_b);
  if (a < 2) return EvidenceStrength::weak;
  if (a < 6) return EvidenceStrength::positive;
  if (a <= 10) return EvidenceStrength::strong;
  return EvidenceStrength::very_strong;
}

const char* to_string(EvidenceStrength s) {
  switch (s) {
    case EvidenceStrength::weak: return "weak";
    case EvidenceStrength::positive: return "positive";
    case EvidenceStrength::strong: return "strong";
    case EvidenceStrength::very_strong: return "very strong";
  }
  return "weak";
}

Evidence bic_evidence(double bic_base, double bic_extended) {
  if (!std::isfinite(bic_base) || !std::isfinite(bic_extended))
    throw Error("doe.select.422", "BIC", "both BIC values must be finite");
  Evidence e;
  e.two_log_bayes_factor = bic_base - bic_extended;
  e.strength = kass_raftery(e.two_log_bayes_factor);
  e.favours_extended = e.two_log_bayes_factor > 0;
  const std::string side = e.favours_extended ? "extended" : "base";
  e.words = e.strength == EvidenceStrength::weak
                ? "weak evidence either way (it leans to the " + side + " model; "
                : std::string(to_string(e.strength)) + " evidence for the " + side + " model (";
  e.words += "2 ln B ≈ " + num(e.two_log_bayes_factor) + " from ΔBIC)";
  return e;
}

// --- nested fits, multiple testing ---------------------------------------------------------------

LikelihoodRatioTest likelihood_ratio_test(double chi2_base, double chi2_extended, int extra) {
  require_chi2(chi2_base, "chi2_base");
  require_chi2(chi2_extended, "chi2_extended");
  require_count(extra, 1, "extra_parameters");
  LikelihoodRatioTest t;
  t.df = extra;
  const double d = chi2_base - chi2_extended;
  if (d < -1e-9 * chi2_base) {
    t.statistic = d;
    t.note = "the extended fit has the larger chi2 (" + num(chi2_extended) + " > " + num(chi2_base) +
             "): the fits are not nested or the extended fit did not converge; no p-value";
    return t;
  }
  t.statistic = std::max(d, 0.0);
  t.p_value = gsl_cdf_chisq_Q(t.statistic, extra);
  return t;
}

namespace {
void require_p_values(const std::vector<double>& p) {
  for (std::size_t i = 0; i < p.size(); ++i)
    if (!(p[i] >= 0 && p[i] <= 1))
      throw Error("doe.select.422", "p[" + std::to_string(i) + "]", num(p[i]) + " is not a p-value in [0, 1]");
}
}  // namespace

std::vector<double> holm_adjust(const std::vector<double>& p) {
  require_p_values(p);
  const std::size_t m = p.size();
  std::vector<std::size_t> order(m);
  std::iota(order.begin(), order.end(), 0);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return p[a] < p[b]; });
  std::vector<double> adj(m);
  double running = 0;
  for (std::size_t i = 0; i < m; ++i) {
    running = std::max(running, std::min(1.0, static_cast<double>(m - i) * p[order[i]]));
    adj[order[i]] = running;
  }
  return adj;
}

std::vector<double> bonferroni_adjust(const std::vector<double>& p) {
  require_p_values(p);
  std::vector<double> adj(p.size());
  for (std::size_t i = 0; i < p.size(); ++i) adj[i] = std::min(1.0, static_cast<double>(p.size()) * p[i]);
  return adj;
}

// --- goodness of fit ----------------------------------------------------------------------------------

GoodnessOfFit chi2_goodness_of_fit(double chi2, int dof) {
  require_chi2(chi2, "chi2");
  require_count(dof, 0, "dof");
  GoodnessOfFit g;
  g.chi2 = chi2;
  g.dof = dof;
  if (dof == 0) {
    g.note = "no degrees of freedom left (as many parameters as conditions): chi2/dof is undefined";
    return g;
  }
  g.ratio = chi2 / dof;
  g.p_value = gsl_cdf_chisq_Q(chi2, dof);
  return g;
}

TrendTest residual_trend(const Eigen::VectorXd& e, const Eigen::VectorXd& sigma, const Eigen::VectorXd& x,
                         bool known_sigma) {
  const Eigen::Index n = e.size();
  if (sigma.size() != n || x.size() != n)
    throw Error("doe.select.423", "sizes",
                std::to_string(n) + " residuals, " + std::to_string(sigma.size()) + " sigmas and " +
                    std::to_string(x.size()) + " covariate values; give one of each per condition");
  for (Eigen::Index i = 0; i < n; ++i) {
    if (!std::isfinite(e(i)) || !std::isfinite(x(i)))
      throw Error("doe.select.422", "condition " + std::to_string(i), "residual and covariate must be finite");
    if (!(sigma(i) > 0) || !std::isfinite(sigma(i)))
      throw Error("doe.select.424", "condition " + std::to_string(i), "sigma " + num(sigma(i)) + " must be > 0");
  }
  TrendTest t;
  t.known_sigma = known_sigma;
  t.df = static_cast<int>(n) - 2;
  if (n < (known_sigma ? 2 : 3)) {
    t.reason =
        "a trend needs at least " + std::string(known_sigma ? "2" : "3") + " conditions, here " + std::to_string(n);
    return t;
  }
  const Eigen::VectorXd w = sigma.array().square().inverse();
  const double sw = w.sum();
  const double xm = w.dot(x) / sw, em = w.dot(e) / sw;
  const Eigen::VectorXd dx = x.array() - xm;
  const double sxx = w.dot(dx.cwiseProduct(dx));
  if (x.maxCoeff() == x.minCoeff() || !(sxx > 0)) {
    t.reason = "the covariate takes a single value across the conditions, so no trend can be estimated";
    return t;
  }
  t.slope = w.dot(dx.cwiseProduct((e.array() - em).matrix())) / sxx;
  t.intercept = em - t.slope * xm;
  double var = 1 / sxx;
  if (!known_sigma) {
    const Eigen::VectorXd res = e.array() - t.intercept - t.slope * x.array();
    var *= w.dot(res.cwiseProduct(res)) / t.df;
  }
  t.standard_error = std::sqrt(var);
  t.testable = true;
  if (t.standard_error == 0) {  // σ relative and the residuals lie exactly on a line
    t.statistic = t.slope == 0 ? 0 : std::copysign(HUGE_VAL, t.slope);
    t.p_value = t.slope == 0 ? 1 : 0;
    return t;
  }
  t.statistic = t.slope / t.standard_error;
  t.p_value =
      known_sigma ? 2 * gsl_cdf_ugaussian_Q(std::abs(t.statistic)) : 2 * gsl_cdf_tdist_Q(std::abs(t.statistic), t.df);
  return t;
}

LackOfFitTest lack_of_fit(const std::vector<ConditionSample>& c, const Eigen::VectorXd& predicted, int parameters) {
  if (static_cast<Eigen::Index>(c.size()) != predicted.size())
    throw Error("doe.select.423", "sizes",
                std::to_string(c.size()) + " conditions but " + std::to_string(predicted.size()) +
                    " predictions; give one prediction per condition");
  require_count(parameters, 0, "parameters");
  LackOfFitTest t;
  int total = 0;
  for (std::size_t i = 0; i < c.size(); ++i) {
    const std::string where = "condition " + std::to_string(i);
    if (c[i].n < 1) throw Error("doe.select.424", where, "has no values (n = " + std::to_string(c[i].n) + ")");
    if (!std::isfinite(c[i].mean) || !std::isfinite(c[i].sd) || c[i].sd < 0 || !std::isfinite(predicted(i)))
      throw Error("doe.select.422", where, "mean, sd (>= 0) and prediction must be finite");
    total += c[i].n;
    t.ss_pure_error += (c[i].n - 1) * c[i].sd * c[i].sd;
    const double d = c[i].mean - predicted(static_cast<Eigen::Index>(i));
    t.ss_lack_of_fit += c[i].n * d * d;
  }
  const int m = static_cast<int>(c.size());
  t.df_pure_error = total - m;
  t.df_lack_of_fit = m - parameters;
  if (t.df_pure_error == 0)
    t.reason = "no condition has replicates, so there is no pure error to test against";
  else if (t.df_lack_of_fit <= 0)
    t.reason = "the fit has " + std::to_string(parameters) + " parameters for " + std::to_string(m) +
               " conditions: no degrees of freedom are left for lack of fit";
  else if (t.ss_pure_error == 0)
    t.reason = "the replicates are identical (pure error 0): F is undefined";
  if (!t.reason.empty()) return t;
  t.f = (t.ss_lack_of_fit / t.df_lack_of_fit) / (t.ss_pure_error / t.df_pure_error);
  t.p_value = gsl_cdf_fdist_Q(t.f, t.df_lack_of_fit, t.df_pure_error);
  t.testable = true;
  return t;
}

LackOfFitTest lack_of_fit(const std::vector<std::vector<double>>& replicates, const Eigen::VectorXd& predicted,
                          int parameters) {
  std::vector<ConditionSample> c;
  for (std::size_t i = 0; i < replicates.size(); ++i) {
    const std::vector<double>& v = replicates[i];
    if (v.empty()) throw Error("doe.select.424", "condition " + std::to_string(i), "has no values");
    ConditionSample s;
    s.n = static_cast<int>(v.size());
    s.mean = std::accumulate(v.begin(), v.end(), 0.0) / s.n;
    double ss = 0;
    for (double y : v) ss += (y - s.mean) * (y - s.mean);
    s.sd = s.n > 1 ? std::sqrt(ss / (s.n - 1)) : 0;
    c.push_back(s);
  }
  return lack_of_fit(c, predicted, parameters);
}

// --- cross-validation -----------------------------------------------------------------------------------

CrossValidation leave_one_group_out(int groups, const std::function<Eigen::VectorXd(int)>& predict) {
  require_count(groups, 1, "groups");
  if (!predict) throw Error("doe.select.421", "predict_held_out", "no refit function given");
  CrossValidation cv;
  double total = 0;
  std::string failed;
  for (int g = 0; g < groups; ++g) {
    CrossValidationFold f;
    f.group = g;
    try {
      f.errors = predict(g);
      f.ok = true;
      for (Eigen::Index i = 0; i < f.errors.size() && f.ok; ++i)
        if (!std::isfinite(f.errors(i))) {
          f.ok = false;
          f.message = "prediction error " + std::to_string(i) + " is not finite";
        }
    } catch (const std::exception& e) {
      f.message = e.what();
    }
    if (f.ok) {
      f.sum_of_squares = f.errors.squaredNorm();
      total += f.sum_of_squares;
      cv.observations += static_cast<int>(f.errors.size());
    } else {
      failed += (failed.empty() ? "" : ", ") + std::to_string(g);
    }
    cv.folds.push_back(std::move(f));
  }
  if (!failed.empty()) {
    cv.note = "the refit without group(s) " + failed + " failed (see the folds' messages): the CV error is undefined";
  } else if (cv.observations == 0) {
    cv.note = "the held-out groups returned no observations";
  } else {
    cv.cv_chi2 = total;
    cv.cv_rms = std::sqrt(total / cv.observations);
  }
  return cv;
}

}  // namespace ricecal::doe
