#include "doe/score_test.hpp"

#include <gsl/gsl_cdf.h>

#include <algorithm>
#include <cmath>
#include <cstdio>

#include "doe/error.hpp"

namespace ricecal::doe {

namespace {

using Eigen::Index;
using Eigen::MatrixXd;
using Eigen::VectorXd;

// A column whose part outside the span of the others is below this fraction of its length is
// numerically inside that span (1 − ρ² below 1e-16).
constexpr double kInsideSpan = 1e-8;
// Unit-norm columns of J closer than this to the span of the earlier ones: the base fit is singular.
constexpr double kDependentColumn = 1e-10;

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

void require_finite(const MatrixXd& a, const char* name) {
  for (Index j = 0; j < a.cols(); ++j)
    for (Index i = 0; i < a.rows(); ++i)
      if (!std::isfinite(a(i, j)))
        throw Error("doe.score.412", std::string(name) + "(" + std::to_string(i) + "," + std::to_string(j) + ")",
                    "is " + num(a(i, j)) + "; every residual and sensitivity must be a finite number");
}

// Upper triangle of the QR of `a` with unit-norm columns; |R_jj| is column j's distance from
// the span of the earlier columns.
MatrixXd unit_column_r(const MatrixXd& a) {
  const VectorXd norm = a.colwise().norm().transpose();
  const MatrixXd s = a * norm.cwiseInverse().asDiagonal();
  return s.householderQr().matrixQR().topRows(a.cols()).triangularView<Eigen::Upper>();
}

}  // namespace

ScoreTest score_test(const VectorXd& r, const MatrixXd& J, const MatrixXd& g, const ScoreTestOptions& options) {
  const Index n = r.size(), p = J.cols(), q = g.cols();
  if (J.rows() != n || g.rows() != n)
    throw Error("doe.score.411", "sizes",
                "r has " + std::to_string(n) + " entries but J has " + std::to_string(J.rows()) + " rows and g " +
                    std::to_string(g.rows()) + "; give one row per residual");
  if (q == 0) throw Error("doe.score.411", "g", "no effect columns: give at least one sensitivity column");
  if (n <= p)
    throw Error("doe.score.411", "sizes",
                std::to_string(n) + " residuals leave no degrees of freedom after " + std::to_string(p) +
                    " base parameters; the test needs n > p");
  require_finite(r, "r");
  require_finite(J, "J");
  require_finite(g, "g");

  ScoreTest t;
  t.n = static_cast<int>(n);
  t.p = static_cast<int>(p);
  t.q = static_cast<int>(q);
  t.chi2 = r.squaredNorm();

  // M·v = v minus its projection on span(J): Householder QR of J, zero the first p rotated entries.
  VectorXd mr = r;
  MatrixXd mg = g;
  if (p > 0) {
    for (Index j = 0; j < p; ++j)
      if (J.col(j).norm() == 0)
        throw Error("doe.score.413", "J column " + std::to_string(j),
                    "is zero: the base fit does not determine this parameter; drop it from J");
    const MatrixXd rj = unit_column_r(J);
    for (Index j = 0; j < p; ++j)
      if (std::abs(rj(j, j)) <= kDependentColumn)
        throw Error("doe.score.413", "J column " + std::to_string(j),
                    "is a linear combination of the earlier columns: the base fit is singular; drop the parameter");
    const Eigen::HouseholderQR<MatrixXd> qr(J);
    auto project_out = [&](auto&& v) {
      v.applyOnTheLeft(qr.householderQ().adjoint());
      v.topRows(p).setZero();
      v.applyOnTheLeft(qr.householderQ());
    };
    project_out(mr);
    project_out(mg);
  }
  t.base_stationarity = t.chi2 > 0 ? (r - mr).norm() / r.norm() : 0;
  t.score = mg.transpose() * mr;

  // Confounding per column, and the degenerate columns.
  t.confounding.assign(static_cast<std::size_t>(q), std::nullopt);
  for (Index j = 0; j < q; ++j) {
    const double gn = g.col(j).norm(), mn = mg.col(j).norm();
    if (gn == 0) {
      if (t.reason.empty())
        t.reason = "column " + std::to_string(j) +
                   " of g is zero: the outputs do not change with this effect parameter at its absent value, "
                   "so the data carry no information about it";
      continue;
    }
    t.confounding[static_cast<std::size_t>(j)] = std::clamp(1 - (mn / gn) * (mn / gn), 0.0, 1.0);
    if (mn <= kInsideSpan * gn && t.reason.empty())
      t.reason = "column " + std::to_string(j) +
                 " of g lies inside the span of the base parameters' sensitivities (confounding 1): a re-tuned "
                 "base parameter absorbs the effect completely, so these data cannot test it; add a condition "
                 "that the effect changes differently";
  }
  if (t.reason.empty() && q > n - p)
    t.reason = "the effect has " + std::to_string(q) + " parameters but only " + std::to_string(n - p) +
               " residual degrees of freedom remain after the base fit; test fewer effect parameters at once";
  if (t.reason.empty() && q > 1) {
    const MatrixXd rg = unit_column_r(mg);
    for (Index j = 1; j < q && t.reason.empty(); ++j)
      if (std::abs(rg(j, j)) <= kInsideSpan)
        t.reason = "column " + std::to_string(j) +
                   " of g is, once the base parameters are projected out, a combination of the earlier columns: "
                   "the effect's parameters cannot be told apart; test them separately or drop one";
  }

  if (options.scale_by_residual_variance) {
    t.scale = t.chi2 / static_cast<double>(n - p);
    if (t.scale == 0 && t.reason.empty())
      t.reason = "the base fit has zero residuals, so s² = 0 and the scaled statistic is undefined; use absolute σ";
  }
  if (!t.reason.empty()) return t;

  // LM = ‖Q_gᵀ·Mr‖² with Q_g from the QR of Mg; γ̂₁ and (gᵀMg)⁻¹ from its R.
  const Eigen::HouseholderQR<MatrixXd> qg(mg);
  VectorXd qty = mr;
  qty.applyOnTheLeft(qg.householderQ().adjoint());
  const MatrixXd rg = qg.matrixQR().topRows(q).triangularView<Eigen::Upper>();
  const VectorXd head = qty.head(q);
  t.effect_estimate = rg.triangularView<Eigen::Upper>().solve(head);
  const MatrixXd rinv = rg.triangularView<Eigen::Upper>().solve(MatrixXd::Identity(q, q));
  t.effect_standard_errors = (t.scale * (rinv * rinv.transpose()).diagonal()).cwiseSqrt();
  t.predicted_chi2_drop = head.squaredNorm();
  t.lm = t.predicted_chi2_drop / t.scale;
  t.p_value = gsl_cdf_chisq_Q(t.lm, static_cast<double>(q));
  t.testable = true;
  return t;
}

}  // namespace ricecal::doe
