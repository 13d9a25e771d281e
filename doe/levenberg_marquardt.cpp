#include "doe/levenberg_marquardt.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <optional>

#include "doe/error.hpp"

namespace ricecal::doe {

namespace {

using Eigen::MatrixXd;
using Eigen::VectorXd;

constexpr double kEps = std::numeric_limits<double>::epsilon();
// A unit-norm Jacobian column closer than this to the span of the earlier columns makes
// (JᵀJ)⁻¹ meaningless (condition number ≳ 1e10).
constexpr double kDependentColumn = 1e-10;
constexpr double kMaxDamping = 1e16;

std::string num(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

std::string vec(const VectorXd& v) {
  std::string s = "(";
  for (Eigen::Index i = 0; i < v.size(); ++i) s += (i ? ", " : "") + num(v(i));
  return s + ")";
}

std::string param(Eigen::Index i) { return "theta[" + std::to_string(i) + "]"; }

void validate(const LeastSquaresProblem& pr, const LeastSquaresOptions& o) {
  const Eigen::Index p = pr.start.size();
  if (p == 0) throw Error("doe.lsq.401", "start", "no parameters: give at least one start value");
  if (pr.lower.size() != p || pr.upper.size() != p)
    throw Error("doe.lsq.401", "bounds",
                "lower has " + std::to_string(pr.lower.size()) + " and upper " + std::to_string(pr.upper.size()) +
                    " entries but start has " + std::to_string(p) + "; give one bound of each per parameter");
  for (Eigen::Index i = 0; i < p; ++i) {
    if (!std::isfinite(pr.lower(i)) || !std::isfinite(pr.upper(i)) || !std::isfinite(pr.start(i)))
      throw Error("doe.lsq.401", param(i), "bounds and start must be finite numbers");
    if (!(pr.lower(i) < pr.upper(i)))
      throw Error("doe.lsq.401", param(i),
                  "lower " + num(pr.lower(i)) + " must be less than upper " + num(pr.upper(i)));
    if (pr.start(i) < pr.lower(i) || pr.start(i) > pr.upper(i))
      throw Error("doe.lsq.401", param(i),
                  "start " + num(pr.start(i)) + " lies outside [" + num(pr.lower(i)) + ", " + num(pr.upper(i)) +
                      "]; start inside the bounds");
  }
  if (!pr.evaluate) throw Error("doe.lsq.401", "evaluate", "no residual function given");
  if (!(o.relative_step > 0 && o.relative_step <= 0.25))
    throw Error("doe.lsq.402", "relative_step",
                num(o.relative_step) + " must lie in (0, 0.25] (a fraction of upper − lower)");
  if (o.max_iterations < 1) throw Error("doe.lsq.402", "max_iterations", "must be at least 1");
  if (!(o.tolerance >= 0) || !std::isfinite(o.tolerance))
    throw Error("doe.lsq.402", "tolerance", "must be a finite number >= 0");
}

// Calls the user's batch function and checks what comes back.
class Residuals {
 public:
  Residuals(const LeastSquaresProblem& pr) : pr_(pr) {}

  // Every point must be accepted by the model (the start, a Jacobian's points).
  std::vector<VectorXd> operator()(const std::vector<VectorXd>& thetas) {
    std::vector<VectorXd> out = call(thetas);
    for (std::size_t k = 0; k < out.size(); ++k)
      if (out[k].size() == 0)
        throw Error("doe.lsq.407", "theta = " + vec(thetas[k]),
                    "the model refuses this parameter vector (no residuals); start further inside the region "
                    "the model accepts, or narrow the bounds to it");
    return out;
  }

  // One trial point that the model may refuse: nullopt then.
  std::optional<VectorXd> trial(const VectorXd& theta) {
    VectorXd r = call({theta})[0];
    if (r.size() == 0) return std::nullopt;
    return r;
  }

  int evaluations = 0;
  Eigen::Index n = -1;

 private:
  std::vector<VectorXd> call(const std::vector<VectorXd>& thetas) {
    std::vector<VectorXd> out = pr_.evaluate(thetas);
    evaluations += static_cast<int>(thetas.size());
    if (out.size() != thetas.size())
      throw Error("doe.lsq.406", "evaluate",
                  "returned " + std::to_string(out.size()) + " residual vectors for " + std::to_string(thetas.size()) +
                      " parameter vectors; return one per parameter vector");
    for (std::size_t k = 0; k < out.size(); ++k) {
      if (out[k].size() == 0) continue;  // refused: the caller decides what that means
      if (n < 0) {
        n = out[k].size();
        if (n < pr_.start.size())
          throw Error("doe.lsq.406", "evaluate",
                      std::to_string(n) + " residuals cannot determine " + std::to_string(pr_.start.size()) +
                          " parameters; give at least as many residuals as parameters");
      }
      if (out[k].size() != n)
        throw Error("doe.lsq.406", "evaluate",
                    "returned " + std::to_string(out[k].size()) + " residuals at theta = " + vec(thetas[k]) + " but " +
                        std::to_string(n) + " before; the residual vector must keep its length");
      for (Eigen::Index i = 0; i < n; ++i)
        if (!std::isfinite(out[k](i)))
          throw Error("doe.lsq.403", "theta = " + vec(thetas[k]),
                      "residual " + std::to_string(i) + " is " + num(out[k](i)) +
                          "; the model failed at this parameter vector (check it, or narrow the bounds)");
    }
    return out;
  }

  const LeastSquaresProblem& pr_;
};

// ∂r/∂θ by finite differences, every point in one batch.
MatrixXd jacobian(Residuals& res, const LeastSquaresProblem& pr, const LeastSquaresOptions& o, const VectorXd& theta,
                  const VectorXd& r0) {
  const Eigen::Index p = theta.size();
  struct Rule {
    int first;  // index of the first point in the batch
    int kind;   // 0 forward (+h), 1 backward (−h), 2 central, 3 one-sided second order (+h, +2h), 4 (−h, −2h)
    double h;
  };
  std::vector<VectorXd> points;
  std::vector<Rule> rules;
  for (Eigen::Index i = 0; i < p; ++i) {
    const double h = o.relative_step * (pr.upper(i) - pr.lower(i));
    const bool up = theta(i) + h <= pr.upper(i), down = theta(i) - h >= pr.lower(i);
    Rule rule{static_cast<int>(points.size()), 0, h};
    auto add = [&](double step) {
      VectorXd t = theta;
      t(i) += step;
      points.push_back(t);
    };
    if (!o.central_differences) {
      rule.kind = up ? 0 : 1;
      add(up ? h : -h);
    } else if (up && down) {
      rule.kind = 2;
      add(h);
      add(-h);
    } else {
      // relative_step <= 1/4 keeps θ ± 2h inside the box on the side away from the bound.
      const double s = up ? 1.0 : -1.0;
      rule.kind = up ? 3 : 4;
      add(s * h);
      add(2 * s * h);
    }
    rules.push_back(rule);
  }
  const std::vector<VectorXd> r = res(points);
  MatrixXd j(r0.size(), p);
  for (Eigen::Index i = 0; i < p; ++i) {
    const Rule& u = rules[i];
    switch (u.kind) {
      case 0: j.col(i) = (r[u.first] - r0) / u.h; break;
      case 1: j.col(i) = (r0 - r[u.first]) / u.h; break;
      case 2: j.col(i) = (r[u.first] - r[u.first + 1]) / (2 * u.h); break;
      case 3: j.col(i) = (-3 * r0 + 4 * r[u.first] - r[u.first + 1]) / (2 * u.h); break;
      default: j.col(i) = (3 * r0 - 4 * r[u.first] + r[u.first + 1]) / (2 * u.h); break;
    }
  }
  return j;
}

// Refuses a Jacobian whose columns do not determine the parameters, naming the parameter.
void require_full_rank(const MatrixXd& j, const VectorXd& theta) {
  const Eigen::Index p = j.cols();
  VectorXd norm(p);
  for (Eigen::Index i = 0; i < p; ++i) {
    norm(i) = j.col(i).norm();
    if (norm(i) == 0)
      throw Error("doe.lsq.404", param(i),
                  "the residuals do not depend on this parameter at theta = " + vec(theta) +
                      " (its finite-difference Jacobian column is zero); fix it, widen its range so the step "
                      "changes the model, or check that it reaches the model");
  }
  // Unpivoted QR of the unit-norm columns: |R_ii| is the distance of column i from the span of
  // the earlier ones, so the first small one names the parameter that adds nothing new.
  MatrixXd s = j * norm.cwiseInverse().asDiagonal();
  Eigen::HouseholderQR<MatrixXd> qr(s);
  const MatrixXd r = qr.matrixQR().topRows(p).triangularView<Eigen::Upper>();
  for (Eigen::Index i = 0; i < p; ++i) {
    if (std::abs(r(i, i)) > kDependentColumn) continue;
    std::string others;
    if (i > 0) {
      const VectorXd c = r.topLeftCorner(i, i).triangularView<Eigen::Upper>().solve(r.col(i).head(i));
      for (Eigen::Index k = 0; k < i; ++k)
        if (std::abs(c(k)) > 1e-6) others += (others.empty() ? "" : ", ") + param(k);
    }
    throw Error("doe.lsq.405", param(i),
                "its effect on the residuals at theta = " + vec(theta) + " is a linear combination of the effects of " +
                    (others.empty() ? std::string("the other parameters") : others) +
                    " (dependent Jacobian columns), so the data cannot separate them; fix one of them or add "
                    "measurements that respond to them differently");
  }
}

// Gauss–Newton step on the columns in `free` and the χ² decrease it predicts (‖J_f δ‖², as
// the residual of the least-squares solve is orthogonal to J_f).
double gauss_newton_prediction(const MatrixXd& j, const VectorXd& r, const std::vector<int>& free) {
  if (free.empty()) return 0;
  MatrixXd jf(j.rows(), static_cast<Eigen::Index>(free.size()));
  for (std::size_t k = 0; k < free.size(); ++k) jf.col(static_cast<Eigen::Index>(k)) = j.col(free[k]);
  const VectorXd d = jf.colPivHouseholderQr().solve(-r);
  return (jf * d).squaredNorm();
}

}  // namespace

LeastSquaresFit levenberg_marquardt(const LeastSquaresProblem& pr, const LeastSquaresOptions& o) {
  validate(pr, o);
  const Eigen::Index p = pr.start.size();
  Residuals res(pr);
  VectorXd theta = pr.start;
  VectorXd r = res({theta})[0];
  double chi2 = r.squaredNorm();
  MatrixXd j = jacobian(res, pr, o, theta, r);
  require_full_rank(j, theta);
  VectorXd d = j.colwise().norm().transpose();  // Moré's scaling: running maximum of column norms
  // The first step is Gauss–Newton (λ = 0): exact for a linear model. Damping starts at λ₀ when
  // a step fails or gains little.
  constexpr double kLambda0 = 1e-3;
  double lambda = 0, nu = 2;
  int iterations = 0;
  bool converged = false;
  bool resolution_stop = false;  // stop_below_step: the next step is below the differences' resolution
  int refused = 0;               // trial points the model refused (counted as failed steps)
  std::string reason;

  while (true) {
    // Free set: parameters not held on a bound by a gradient pointing out of the box.
    const VectorXd g = j.transpose() * r;  // gradient of χ²/2
    std::vector<int> free;
    for (Eigen::Index i = 0; i < p; ++i) {
      const bool held = (theta(i) <= pr.lower(i) && g(i) > 0) || (theta(i) >= pr.upper(i) && g(i) < 0);
      if (!held) free.push_back(static_cast<int>(i));
    }
    const double predicted_gn = gauss_newton_prediction(j, r, free);
    if (chi2 == 0 || predicted_gn <= o.tolerance * chi2) {
      converged = true;
      reason = chi2 == 0 ? "the residuals are zero"
                         : "the Gauss–Newton step predicts a relative chi2 decrease of " + num(predicted_gn / chi2) +
                               " (tolerance " + num(o.tolerance) + ")";
      if (free.size() < static_cast<std::size_t>(p))
        reason += "; " + std::to_string(p - static_cast<Eigen::Index>(free.size())) +
                  " parameter(s) held on their bounds by a gradient pointing out of the box";
      break;
    }
    if (iterations >= o.max_iterations) {
      reason = "stopped after " + std::to_string(iterations) +
               " iterations (max_iterations); the Gauss–Newton step still predicts a relative chi2 decrease of " +
               num(predicted_gn / chi2);
      break;
    }
    const Eigen::Index nf = static_cast<Eigen::Index>(free.size());
    MatrixXd jf(j.rows(), nf);
    VectorXd df(nf);
    for (Eigen::Index k = 0; k < nf; ++k) {
      jf.col(k) = j.col(free[k]);
      df(k) = d(free[k]);
    }
    // Try damped steps until one lowers χ².
    bool accepted = false;
    auto fail_step = [&] {
      if (lambda == 0) {
        lambda = kLambda0;
        nu = 2;
      } else {
        lambda *= nu;
        nu *= 2;
      }
    };
    while (!accepted) {
      MatrixXd a(j.rows() + nf, nf);
      a.topRows(j.rows()) = jf;
      a.bottomRows(nf) = (std::sqrt(lambda) * df).asDiagonal();
      VectorXd b = VectorXd::Zero(j.rows() + nf);
      b.head(j.rows()) = -r;
      const VectorXd step = a.householderQr().solve(b);
      VectorXd trial = theta;
      for (Eigen::Index k = 0; k < nf; ++k) {
        const int i = free[k];
        trial(i) = std::clamp(theta(i) + step(k), pr.lower(i), pr.upper(i));
      }
      const VectorXd moved = trial - theta;
      const double predicted = chi2 - (r + j * moved).squaredNorm();
      if (o.stop_below_step && moved.norm() > 0 && predicted > 0) {
        bool below = true;
        for (Eigen::Index k = 0; k < nf; ++k)
          below = below && std::abs(moved(free[k])) < o.relative_step * (pr.upper(free[k]) - pr.lower(free[k]));
        if (below) {
          resolution_stop = true;
          break;
        }
      }
      std::optional<VectorXd> tried;
      if (moved.norm() > 0 && predicted > 0) {
        tried = res.trial(trial);
        if (!tried) ++refused;
      }
      if (!tried) {
        fail_step();
      } else {
        const VectorXd& rt = *tried;
        const double chi2t = rt.squaredNorm();
        const double rho = (chi2 - chi2t) / predicted;
        if (chi2t < chi2) {
          accepted = true;
          const double decrease = chi2 - chi2t;
          const double old_chi2 = chi2;
          theta = trial;
          r = rt;
          chi2 = chi2t;
          ++iterations;
          if (lambda == 0)
            lambda = rho < 0.25 ? kLambda0 : 0.0;
          else
            lambda *= std::max(1.0 / 3.0, 1.0 - std::pow(2 * rho - 1, 3));
          nu = 2;
          j = jacobian(res, pr, o, theta, r);
          require_full_rank(j, theta);
          d = d.cwiseMax(j.colwise().norm().transpose());
          if (rho > 0.25 && decrease <= o.tolerance * old_chi2) {
            converged = true;
            reason = "the last step lowered chi2 by a relative " + num(decrease / old_chi2) + " (tolerance " +
                     num(o.tolerance) + ")";
          } else if (moved.norm() <= o.tolerance * (o.tolerance + theta.norm())) {
            converged = true;
            reason = "the last step moved theta by a relative " + num(moved.norm() / (o.tolerance + theta.norm())) +
                     " (tolerance " + num(o.tolerance) + ")";
          }
        } else {
          fail_step();
        }
      }
      if (!accepted && lambda > kMaxDamping) break;
    }
    if (converged) break;
    if (resolution_stop) {
      converged = true;
      reason = "the next step moves every parameter by less than the finite-difference step (relative_step " +
               num(o.relative_step) + "): converged at the resolution of the finite differences " +
               "(stop_below_step); the Gauss–Newton step predicts a relative chi2 decrease of " +
               num(predicted_gn / chi2);
      break;
    }
    if (!accepted) {
      // No damping lowers χ²: θ is a minimum to rounding if the Gauss–Newton prediction is at
      // the level of rounding errors in χ²; otherwise the residuals are not smooth here.
      converged = predicted_gn <= std::sqrt(kEps) * chi2;
      reason =
          std::string("no step lowers chi2 any more") +
          (converged ? " (the minimum is reached to rounding; the Gauss–Newton step predicts a relative "
                       "decrease of " +
                           num(predicted_gn / chi2) + ")"
                     : ", although the Gauss–Newton step predicts a relative decrease of " + num(predicted_gn / chi2) +
                           ": the residuals may not be smooth in theta (noisy model?); try a larger "
                           "relative_step or central differences");
      break;
    }
  }

  LeastSquaresFit fit;
  fit.estimate = theta;
  fit.residuals = r;
  fit.jacobian = j;
  fit.chi2 = chi2;
  fit.dof = static_cast<int>(r.size() - p);
  fit.evaluations = res.evaluations;
  fit.iterations = iterations;
  fit.converged = converged;
  // (JᵀJ)⁻¹ = S⁻¹ R⁻¹ R⁻ᵀ S⁻¹ from the QR of the column-scaled J (J = Js·S).
  const VectorXd norm = j.colwise().norm().transpose();
  const MatrixXd js = j * norm.cwiseInverse().asDiagonal();
  const MatrixXd rr = js.householderQr().matrixQR().topRows(p).triangularView<Eigen::Upper>();
  const MatrixXd rinv = rr.triangularView<Eigen::Upper>().solve(MatrixXd::Identity(p, p));
  fit.covariance = norm.cwiseInverse().asDiagonal() * (rinv * rinv.transpose()) * norm.cwiseInverse().asDiagonal();
  fit.standard_errors = fit.covariance.diagonal().cwiseSqrt();
  fit.at_bound.assign(static_cast<std::size_t>(p), false);
  for (Eigen::Index i = 0; i < p; ++i) {
    const bool lo = theta(i) <= pr.lower(i), hi = theta(i) >= pr.upper(i);
    if (!lo && !hi) continue;
    fit.at_bound[static_cast<std::size_t>(i)] = true;
    reason += "; " + param(i) + " is on its " + (lo ? "lower" : "upper") +
              " bound: its standard error is computed as if it were free and is not meaningful";
  }
  if (refused > 0)
    reason += "; the model refused " + std::to_string(refused) +
              " trial point(s), counted as failed steps (shorter steps were tried instead)";
  fit.stop_reason = reason;
  return fit;
}

}  // namespace ricecal::doe
