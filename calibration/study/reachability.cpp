#include "calibration/study/reachability.hpp"

#include <cmath>

#include "doe/optimize.hpp"

namespace ricecal::calibration {

ReachableRange reachable_range(const doe::Fit& fit, double target) {
  const std::size_t k = fit.model.factors;
  std::vector<Eigen::VectorXd> starts;
  starts.push_back(Eigen::VectorXd::Zero(static_cast<Eigen::Index>(k)));
  for (Eigen::Index i = 0; i < fit.coded.rows(); ++i) {
    const Eigen::VectorXd x = fit.coded.row(i).transpose();
    if (x.cwiseAbs().maxCoeff() <= 1.0 + 1e-12) starts.push_back(x);
  }
  doe::OptimizeOptions o;
  o.max_solutions = 1;
  auto best = [&](const std::function<double(const Eigen::VectorXd&)>& f) {
    return doe::multistart_maximize(f, k, starts, o).front();
  };
  ReachableRange r;
  const auto hi = best([&](const Eigen::VectorXd& x) { return fit.predict(x); });
  const auto lo = best([&](const Eigen::VectorXd& x) { return -fit.predict(x); });
  r.high = hi.value;
  r.at_high = hi.x;
  r.low = -lo.value;
  r.at_low = lo.x;
  const auto near = best([&](const Eigen::VectorXd& x) { return -std::abs(fit.predict(x) - target); });
  r.nearest = near.x;
  r.nearest_value = fit.predict(near.x);
  return r;
}

}  // namespace ricecal::calibration
