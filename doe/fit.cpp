#include "doe/fit.hpp"

#include <cmath>
#include <limits>

#include "doe/detail/collinearity.hpp"
#include "doe/detail/distributions.hpp"
#include "doe/detail/least_squares.hpp"
#include "doe/error.hpp"
#include "doe/report.hpp"

namespace ricecal::doe {

namespace {
constexpr double nan = std::numeric_limits<double>::quiet_NaN();

void check_inputs(const Model& model, const Eigen::MatrixXd& coded, const Eigen::VectorXd& y,
                  const std::vector<Coding>& coding, const FitOptions& options) {
  if (auto m = options.validate(); !m.empty()) throw Error("doe.fit.206", "options", m.front());
  if (coded.rows() != y.size()) {
    throw Error("doe.fit.204", "responses",
                std::to_string(y.size()) + " response values for " + std::to_string(coded.rows()) +
                    " runs; give one value per run");
  }
  if (static_cast<std::size_t>(coded.cols()) != model.factors) {
    throw Error("doe.fit.204", "factors",
                "the design has " + std::to_string(coded.cols()) + " factor columns but the model refers to " +
                    std::to_string(model.factors) + " factors");
  }
  if (coding.size() != model.factors) {
    throw Error("doe.fit.204", "coding",
                std::to_string(coding.size()) + " codings for " + std::to_string(model.factors) + " factors");
  }
  for (Eigen::Index i = 0; i < y.size(); ++i) {
    if (!std::isfinite(y(i)))
      throw Error("doe.fit.203", "run " + std::to_string(i + 1),
                  "response is " + std::string(std::isnan(y(i)) ? "NaN" : "infinite") +
                      "; every run needs a finite response (remove the run or supply its value)");
    for (Eigen::Index j = 0; j < coded.cols(); ++j)
      if (!std::isfinite(coded(i, j)))
        throw Error("doe.fit.203", "run " + std::to_string(i + 1) + "/" + coding[static_cast<std::size_t>(j)].name,
                    "factor setting is not finite");
  }
  // The sums of squares square the responses: beyond 1e150 a square overflows a double
  // (the ANOVA turns to inf and NaN), and responses that differ by less than 1e-150 have a
  // spread whose square underflows to 0 (a false exact fit). Both are a matter of units.
  constexpr double kLargest = 1e150, kSmallestSpread = 1e-150;
  if (y.size() > 0) {
    Eigen::Index far = 0;
    const double largest = y.cwiseAbs().maxCoeff(&far);
    if (largest > kLargest)
      throw Error("doe.fit.208", "run " + std::to_string(far + 1),
                  "response " + shortest_text(y(far)) +
                      " is beyond ±1e150: the sums of squares square it, which overflows a double; give the "
                      "response in a larger unit (e.g. kN for N)");
    const double spread = y.maxCoeff() - y.minCoeff();
    if (spread > 0 && spread < kSmallestSpread &&
        spread > 8.0 * std::numeric_limits<double>::epsilon() * largest)  // not constant to within rounding
      throw Error("doe.fit.208", "responses",
                  "the responses differ by at most " + shortest_text(spread) +
                      ", below 1e-150: the sums of squares square that spread, which underflows a double; give the "
                      "response in a smaller unit (e.g. mN for N)");
  }
  if (y.size() < static_cast<Eigen::Index>(model.size())) {
    throw Error("doe.fit.202", "model",
                std::to_string(y.size()) + " runs cannot estimate " + std::to_string(model.size()) +
                    " model terms (intercept included); remove terms or add runs");
  }
}

// Name the first aliased term and what it is aliased with.
[[noreturn]] void throw_singular(const Model& model, const std::vector<std::string>& names, const Eigen::MatrixXd& x,
                                 Eigen::Index j) {
  std::vector<Eigen::Index> earlier;
  for (Eigen::Index i = 0; i < j; ++i) earlier.push_back(i);
  std::vector<Eigen::Index> involved;
  const std::string combination = detail::combination_text(model, x, j, earlier, 1e-8, &involved);
  std::string with;
  for (auto i : involved)
    with += (with.empty() ? "" : ", ") + detail::describe_term(model.terms[static_cast<std::size_t>(i)], names);
  const Term& t = model.terms[static_cast<std::size_t>(j)];
  if (!combination.empty()) with += " (on these runs " + t.label() + " = " + combination + ")";
  throw Error("doe.fit.201", "term " + t.label(),
              "singular design: term " + detail::describe_term(t, names) + " is aliased with " +
                  (with.empty() ? "nothing estimable (its column is zero)" : with) + "; remove " + t.label() +
                  " from the model or add runs that separate it");
}

// The response does not vary: max − min within rounding of its magnitude (exactly equal
// values included), so there is nothing for a model to explain.
bool is_constant(const Eigen::VectorXd& y) {
  const double scale = y.cwiseAbs().maxCoeff();
  return y.maxCoeff() - y.minCoeff() <= 8.0 * std::numeric_limits<double>::epsilon() * scale;
}

std::string list_runs(const std::vector<Eigen::Index>& runs) {
  std::string s;
  for (auto i : runs) s += (s.empty() ? "" : ", ") + std::to_string(i + 1);
  return s;
}

// Residual diagnostics and the fit statistics, with the reason for every undefined one.
void fill_statistics(Fit& f, const detail::OrderedQr& qr) {
  const auto n = static_cast<Eigen::Index>(f.runs());
  const auto p = static_cast<Eigen::Index>(f.model.size());
  const double dfr = static_cast<double>(f.df_residual);
  const double s = std::sqrt(f.ms_residual);
  Diagnostics& d = f.diagnostics;
  d.leverage = qr.q.rowwise().squaredNorm();
  d.studentized_internal.resize(n);
  d.studentized_external.resize(n);
  d.cooks_distance.resize(n);
  double press = 0.0;
  std::vector<Eigen::Index> leverage_one;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double h = d.leverage(i), e = d.residual(i);
    const bool one = 1.0 - h <= f.options.leverage_one_tolerance;
    if (one) leverage_one.push_back(i);
    const double ri = one ? nan : e / (s * std::sqrt(1.0 - h));
    d.studentized_internal(i) = ri;
    const double dfe = dfr - 1.0;
    d.studentized_external(i) = (dfe > 0.0 && dfr - ri * ri > 0.0) ? ri * std::sqrt(dfe / (dfr - ri * ri)) : nan;
    d.cooks_distance(i) = one ? nan : ri * ri * h / (static_cast<double>(p) * (1.0 - h));
    press += one ? nan : (e / (1.0 - h)) * (e / (1.0 - h));
  }

  FitStatistics& st = f.statistics;
  const double ss_res = d.residual.squaredNorm();
  const double ss_cor = (f.y.array() - st.mean).matrix().squaredNorm();
  st.std_dev = s;
  st.cv_pct = 100.0 * s / st.mean;
  st.r2 = 1.0 - ss_res / ss_cor;
  st.adj_r2 = 1.0 - (ss_res / dfr) / (ss_cor / static_cast<double>(n - 1));
  st.press = press;
  st.pred_r2 = 1.0 - press / ss_cor;
  st.adeq_precision = (d.fitted.maxCoeff() - d.fitted.minCoeff()) /
                      std::sqrt(static_cast<double>(p) * f.ms_residual / static_cast<double>(n));

  auto undefined = [&](double& field, const char* name, const std::string& why) {
    field = nan;
    st.undefined.emplace(name, why);  // the first reason given is the one that applies
  };
  const std::string constant = "the response is constant (every run is " + rounded_text(st.mean) +
                               "): there is no variation for a model to explain";
  const std::string saturated = "the model is saturated: " + std::to_string(n) + " runs for " + std::to_string(p) +
                                " terms leave no residual degrees of freedom to estimate the error";
  if (f.constant_response) {
    for (auto [field, name] : {std::pair{&st.r2, "r2"},
                               {&st.adj_r2, "adj_r2"},
                               {&st.pred_r2, "pred_r2"},
                               {&st.adeq_precision, "adeq_precision"}})
      undefined(*field, name, constant);
    f.warnings.push_back(constant + "; R², adjusted and predicted R², Adeq Precision, F, t and p are undefined");
  }
  if (f.saturated()) {
    for (auto [field, name] : {std::pair{&st.std_dev, "std_dev"},
                               {&st.cv_pct, "cv_pct"},
                               {&st.adj_r2, "adj_r2"},
                               {&st.press, "press"},
                               {&st.pred_r2, "pred_r2"},
                               {&st.adeq_precision, "adeq_precision"}})
      undefined(*field, name, saturated);
    f.warnings.push_back(saturated +
                         "; the standard deviation, adjusted and predicted R², F, t, p and the "
                         "intervals are undefined. Remove terms or add runs (replicates give pure error)");
  } else if (!leverage_one.empty()) {
    const bool many = leverage_one.size() > 1;
    const std::string why = (many ? "runs " : "run ") + list_runs(leverage_one) +
                            (many ? " have leverage 1 (the model passes through them exactly), so their deleted "
                                    "residuals are undefined"
                                  : " has leverage 1 (the model passes through it exactly), so its deleted residual "
                                    "is undefined");
    undefined(st.press, "press", why);
    undefined(st.pred_r2, "pred_r2", why);
    f.warnings.push_back(why + "; PRESS and predicted R² are undefined. Add runs that vary the same factors");
  }
  if (!std::isfinite(st.cv_pct)) undefined(st.cv_pct, "cv_pct", "the mean response is 0");
  if (f.exact_fit || !std::isfinite(st.adeq_precision))
    undefined(st.adeq_precision, "adeq_precision",
              "the residual is zero to within rounding (the model reproduces every run)");

  if (f.saturated())
    f.inference_note = "standard errors, t, p and intervals are undefined: " + saturated;
  else if (f.constant_response)
    f.inference_note = "t and p are undefined: " + constant;
  else if (f.exact_fit || !(f.ms_residual > 0.0))
    f.inference_note =
        "t and p are undefined: the residual is zero to within rounding (the model reproduces every run)";
}
}  // namespace

std::vector<std::string> FitOptions::validate() const {
  std::vector<std::string> m;
  // Above 1 - 1e-6 the t quantile of an interval is not finite in double precision.
  if (!(confidence > 0.0 && confidence <= 0.999999))
    m.push_back("confidence = " + shortest_text(confidence) + " must be in (0, 0.999999], e.g. 0.95");
  if (!(replicate_tolerance >= 0.0)) m.push_back("replicate_tolerance must be >= 0");
  if (!(rank_tolerance > 0.0 && rank_tolerance < 1.0)) m.push_back("rank_tolerance must be in (0, 1)");
  if (!(near_alias_vif > 1.0)) m.push_back("near_alias_vif must be > 1");
  if (!(leverage_one_tolerance >= 0.0 && leverage_one_tolerance < 1.0))
    m.push_back("leverage_one_tolerance must be in [0, 1)");
  return m;
}

std::vector<std::string> Fit::factor_names() const {
  std::vector<std::string> names;
  for (const auto& c : coding) names.push_back(c.name);
  return names;
}

double Fit::predict(const Eigen::VectorXd& p) const { return model.row(p).dot(beta); }

Prediction Fit::predict_interval(const Eigen::VectorXd& p, double confidence) const {
  const Eigen::VectorXd x0 = model.row(p);
  Prediction out;
  out.mean = x0.dot(beta);
  const double v = (covariance_factor.transpose() * x0).squaredNorm();
  const double s = std::sqrt(ms_residual);
  out.se_mean = s * std::sqrt(v);
  out.se_pred = s * std::sqrt(1.0 + v);
  const double t = df_residual > 0 ? detail::t_quantile(0.5 + 0.5 * confidence, static_cast<double>(df_residual)) : nan;
  out.ci_low = out.mean - t * out.se_mean;
  out.ci_high = out.mean + t * out.se_mean;
  out.pi_low = out.mean - t * out.se_pred;
  out.pi_high = out.mean + t * out.se_pred;
  return out;
}

Fit fit_model(const Model& model, const Eigen::MatrixXd& coded, const Eigen::VectorXd& y, std::vector<Coding> coding,
              const FitOptions& options) {
  if (coding.empty()) coding = default_coding(model.factors);
  check_inputs(model, coded, y, coding, options);
  std::vector<std::string> names;
  for (const auto& c : coding) names.push_back(c.name);

  const Eigen::MatrixXd x = model.matrix(coded);
  const auto n = x.rows();
  const auto p = x.cols();
  const detail::OrderedQr qr = detail::ordered_qr(x, y);
  for (Eigen::Index j = 0; j < p; ++j)
    if (qr.scale(j) == 0.0 || qr.r_diag(j) <= options.rank_tolerance) throw_singular(model, names, x, j);

  Fit f;
  f.model = model;
  f.coding = std::move(coding);
  f.coded = coded;
  f.y = y;
  f.options = options;
  f.constant_response = is_constant(y);
  f.statistics.mean = y.mean();
  // β_s = R⁻¹ Qᵀy on scaled columns; β = S⁻¹ β_s; (XᵀX)⁻¹ = W Wᵀ with W = S⁻¹ R⁻¹.
  const auto r = qr.r.triangularView<Eigen::Upper>();
  const Eigen::VectorXd sinv = qr.scale.cwiseInverse();
  f.covariance_factor = sinv.asDiagonal() * r.solve(Eigen::MatrixXd::Identity(p, p));
  f.xtx_inverse = f.covariance_factor * f.covariance_factor.transpose();
  Diagnostics& d = f.diagnostics;
  if (f.constant_response) {
    // The exact least-squares solution: the intercept at the mean, every other term 0.
    f.beta = Eigen::VectorXd::Zero(p);
    f.beta(0) = f.statistics.mean;
    d.fitted = Eigen::VectorXd::Constant(n, f.statistics.mean);
  } else {
    f.beta = r.solve(qr.qty).cwiseProduct(sinv);
    d.fitted = qr.q * qr.qty;  // the projection of y, free of the cancellation in X·β
  }
  d.residual = y - d.fitted;
  f.df_residual = static_cast<std::size_t>(n - p);
  f.exact_fit =
      !f.constant_response && f.df_residual > 0 &&
      d.residual.cwiseAbs().maxCoeff() <= 8.0 * std::numeric_limits<double>::epsilon() * y.cwiseAbs().maxCoeff();
  const double dfr = static_cast<double>(f.df_residual);
  f.ms_residual = f.df_residual > 0 ? d.residual.squaredNorm() / dfr : nan;
  const double s = std::sqrt(f.ms_residual);
  fill_statistics(f, qr);

  const detail::Collinearity col =
      detail::collinearity(model, names, x, options.near_alias_vif, options.rank_tolerance);
  f.warnings.insert(f.warnings.end(), col.warnings.begin(), col.warnings.end());
  const double tq = f.df_residual > 0 ? detail::t_quantile(0.5 + 0.5 * options.confidence, dfr) : nan;
  const bool no_t = !f.inference_note.empty();
  for (Eigen::Index j = 0; j < p; ++j) {
    Coefficient c;
    c.term = model.terms[static_cast<std::size_t>(j)].label();
    c.name_term = model.terms[static_cast<std::size_t>(j)].label(names);
    c.estimate = f.beta(j);
    c.std_error = s * f.covariance_factor.row(j).norm();
    c.t = no_t ? nan : c.estimate / c.std_error;
    c.p = no_t || f.df_residual == 0 ? nan : detail::t_two_sided_p(c.t, dfr);
    c.vif = col.vif(j);
    c.ci_low = c.estimate - tq * c.std_error;
    c.ci_high = c.estimate + tq * c.std_error;
    f.coefficients.push_back(c);
  }
  f.anova = anova(f, options.ss_type);
  if (options.require_lack_of_fit && !f.anova.lack_of_fit_note.empty())
    throw Error("doe.fit.205", "lack_of_fit",
                "lack of fit was requested but is " + f.anova.lack_of_fit_note +
                    "; add replicated runs (e.g. centre points) or do not require it");
  return f;
}

Fit fit_model(const Model& model, const Design& design, const Eigen::VectorXd& y, const FitOptions& options) {
  return fit_model(model, design.coded, y, design.coding, options);
}

}  // namespace ricecal::doe
