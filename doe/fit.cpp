#include "doe/fit.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "doe/detail/distributions.hpp"
#include "doe/detail/least_squares.hpp"
#include "doe/error.hpp"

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
  if (y.size() < static_cast<Eigen::Index>(model.size())) {
    throw Error("doe.fit.202", "model",
                std::to_string(y.size()) + " runs cannot estimate " + std::to_string(model.size()) +
                    " model terms (intercept included); remove terms or add runs");
  }
}

// DX label, plus the label with names when the names are not the letters: "AB (kn*ks)".
std::string describe(const Term& t, const std::vector<std::string>& names) {
  const std::string letters = t.label(), named = t.label(names);
  std::string plain = named;
  plain.erase(std::remove(plain.begin(), plain.end(), '*'), plain.end());
  return plain == letters ? letters : letters + " (" + named + ")";
}

// Name the first aliased term and what it is aliased with.
[[noreturn]] void throw_singular(const Model& model, const std::vector<std::string>& names, const Eigen::MatrixXd& x,
                                 Eigen::Index j) {
  const Eigen::MatrixXd earlier = x.leftCols(j);
  const Eigen::VectorXd c = j > 0 ? Eigen::VectorXd(earlier.colPivHouseholderQr().solve(x.col(j))) : Eigen::VectorXd();
  const double big = c.size() ? std::max(1.0, c.cwiseAbs().maxCoeff()) : 1.0;
  std::string with, combination;
  for (Eigen::Index i = 0; i < c.size(); ++i) {
    if (std::abs(c(i)) <= 1e-8 * big) continue;
    const std::string label = model.terms[static_cast<std::size_t>(i)].label();
    with += (with.empty() ? "" : ", ") + describe(model.terms[static_cast<std::size_t>(i)], names);
    std::ostringstream os;
    os.precision(4);
    os << (c(i) < 0 ? (combination.empty() ? "-" : " - ") : (combination.empty() ? "" : " + "));
    if (std::abs(std::abs(c(i)) - 1.0) > 1e-9) os << std::abs(c(i)) << "*";
    os << label;
    combination += os.str();
  }
  const Term& t = model.terms[static_cast<std::size_t>(j)];
  if (!combination.empty()) with += " (on these runs " + t.label() + " = " + combination + ")";
  throw Error("doe.fit.201", "term " + t.label(),
              "singular design: term " + describe(t, names) + " is aliased with " +
                  (with.empty() ? "nothing estimable (its column is zero)" : with) + "; remove " + t.label() +
                  " from the model or add runs that separate it");
}
}  // namespace

std::vector<std::string> FitOptions::validate() const {
  std::vector<std::string> m;
  if (!(confidence > 0.0 && confidence < 1.0))
    m.push_back("confidence = " + std::to_string(confidence) + " must be in (0, 1)");
  if (!(replicate_tolerance >= 0.0)) m.push_back("replicate_tolerance must be >= 0");
  if (!(rank_tolerance > 0.0 && rank_tolerance < 1.0)) m.push_back("rank_tolerance must be in (0, 1)");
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
  const double v = x0.dot(xtx_inverse * x0);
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
  // β_s = R⁻¹ Qᵀy on scaled columns; β = S⁻¹ β_s; (XᵀX)⁻¹ = S⁻¹ R⁻¹ R⁻ᵀ S⁻¹.
  const auto r = qr.r.triangularView<Eigen::Upper>();
  const Eigen::VectorXd beta_s = r.solve(qr.qty);
  const Eigen::MatrixXd rinv = r.solve(Eigen::MatrixXd::Identity(p, p));
  const Eigen::VectorXd sinv = qr.scale.cwiseInverse();
  f.beta = beta_s.cwiseProduct(sinv);
  f.xtx_inverse = sinv.asDiagonal() * (rinv * rinv.transpose()) * sinv.asDiagonal();

  Diagnostics& d = f.diagnostics;
  d.fitted = x * f.beta;
  d.residual = y - d.fitted;
  f.df_residual = static_cast<std::size_t>(n - p);
  const double ss_res = d.residual.squaredNorm();
  const double dfr = static_cast<double>(f.df_residual);
  f.ms_residual = f.df_residual > 0 ? ss_res / dfr : nan;
  const double s = std::sqrt(f.ms_residual);
  d.leverage = (x * f.xtx_inverse).cwiseProduct(x).rowwise().sum();
  d.studentized_internal.resize(n);
  d.studentized_external.resize(n);
  d.cooks_distance.resize(n);
  double press = 0.0;
  for (Eigen::Index i = 0; i < n; ++i) {
    const double h = d.leverage(i);
    const double e = d.residual(i);
    const double ri = (h < 1.0 - 1e-12) ? e / (s * std::sqrt(1.0 - h)) : nan;
    d.studentized_internal(i) = ri;
    const double dfe = dfr - 1.0;
    d.studentized_external(i) = (dfe > 0.0 && dfr - ri * ri > 0.0) ? ri * std::sqrt(dfe / (dfr - ri * ri)) : nan;
    d.cooks_distance(i) = ri * ri * h / (static_cast<double>(p) * (1.0 - h));
    press += (h < 1.0 - 1e-12) ? (e / (1.0 - h)) * (e / (1.0 - h)) : nan;
  }

  FitStatistics& st = f.statistics;
  st.mean = y.mean();
  const double ss_cor = (y.array() - st.mean).matrix().squaredNorm();
  st.std_dev = s;
  st.cv_pct = 100.0 * s / st.mean;
  st.r2 = 1.0 - ss_res / ss_cor;
  st.adj_r2 = 1.0 - (ss_res / dfr) / (ss_cor / static_cast<double>(n - 1));
  st.press = press;
  st.pred_r2 = 1.0 - press / ss_cor;
  st.adeq_precision = (d.fitted.maxCoeff() - d.fitted.minCoeff()) /
                      std::sqrt(static_cast<double>(p) * f.ms_residual / static_cast<double>(n));

  // VIF: diagonal of the inverse correlation matrix of the non-intercept columns.
  Eigen::VectorXd vif = Eigen::VectorXd::Ones(p);
  if (p > 2) {
    Eigen::MatrixXd z = x.rightCols(p - 1);
    z.rowwise() -= z.colwise().mean();
    for (Eigen::Index j = 0; j < z.cols(); ++j) {
      const double nj = z.col(j).norm();
      if (nj > 0.0) z.col(j) /= nj;
    }
    const Eigen::MatrixXd corr = z.transpose() * z;
    vif.tail(p - 1) = corr.ldlt().solve(Eigen::MatrixXd::Identity(p - 1, p - 1)).diagonal();
  }
  const double tq = f.df_residual > 0 ? detail::t_quantile(0.5 + 0.5 * options.confidence, dfr) : nan;
  for (Eigen::Index j = 0; j < p; ++j) {
    Coefficient c;
    c.term = model.terms[static_cast<std::size_t>(j)].label();
    c.name_term = model.terms[static_cast<std::size_t>(j)].label(names);
    c.estimate = f.beta(j);
    c.std_error = s * std::sqrt(f.xtx_inverse(j, j));
    c.t = c.estimate / c.std_error;
    c.p = f.df_residual > 0 ? detail::t_two_sided_p(c.t, dfr) : nan;
    c.vif = vif(j);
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
