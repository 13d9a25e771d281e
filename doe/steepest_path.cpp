#include "doe/steepest_path.hpp"

#include <cmath>
#include <sstream>

#include "doe/detail/assemble.hpp"
#include "doe/error.hpp"
#include "doe/fit.hpp"

namespace ricecal::doe {

std::vector<std::string> SteepestPathOptions::validate() const {
  std::vector<std::string> m;
  if (!(base_step > 0.0) || !std::isfinite(base_step))
    m.push_back("base_step = " + std::to_string(base_step) + " must be a finite coded step > 0");
  if (steps < 1) m.push_back("steps = 0: ask for at least one step");
  return m;
}

Design steepest_path(const Eigen::VectorXd& b, std::vector<Coding> coding, const SteepestPathOptions& options) {
  if (static_cast<std::size_t>(b.size()) != coding.size()) {
    throw Error("doe.design.117", "coefficients",
                std::to_string(b.size()) + " coefficients for " + std::to_string(coding.size()) + " factors");
  }
  if (auto msgs = options.validate(); !msgs.empty()) throw Error("doe.design.116", "options", msgs.front());
  if (!b.allFinite()) throw Error("doe.design.116", "coefficients", "coefficients must be finite");
  Eigen::Index base = 0;
  if (options.base_factor) {
    if (*options.base_factor >= coding.size())
      throw Error("doe.design.116", "options/base_factor",
                  "factor index " + std::to_string(*options.base_factor) + " out of range 0.." +
                      std::to_string(coding.size() - 1));
    base = static_cast<Eigen::Index>(*options.base_factor);
  } else {
    b.cwiseAbs().maxCoeff(&base);
  }
  if (b(base) == 0.0) {
    throw Error("doe.design.116", "options/base_factor",
                "coefficient of base factor " + coding[static_cast<std::size_t>(base)].name +
                    " is zero, so the path is undefined; choose another base factor");
  }
  // Δx_j = b_j · Δx_base / |b_base|; descent reverses the sign (RSM §5.2).
  const double sign = options.descent ? -1.0 : 1.0;
  const Eigen::VectorXd step = sign * b * (options.base_step / std::abs(b(base)));
  const std::size_t first = options.include_origin ? 0 : 1;
  Eigen::MatrixXd pts(static_cast<Eigen::Index>(options.steps + 1 - first), b.size());
  for (std::size_t s = first; s <= options.steps; ++s)
    pts.row(static_cast<Eigen::Index>(s - first)) = (static_cast<double>(s) * step).transpose();
  std::ostringstream os;
  os.precision(8);
  os << (options.descent ? "steepest descent" : "steepest ascent") << ", base factor "
     << coding[static_cast<std::size_t>(base)].name << ", coded step " << options.base_step;
  return detail::assemble("steepest_path", std::move(coding), pts, 0, {os.str()});
}

Design steepest_path(const Fit& fit, const SteepestPathOptions& options) {
  const std::size_t k = fit.model.factors;
  Eigen::VectorXd b = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(k));
  for (std::size_t i = 0; i < fit.model.size(); ++i) {
    const Term& t = fit.model.terms[i];
    if (t.degree() != 1) continue;
    for (std::size_t j = 0; j < k; ++j)
      if (t.powers[j] == 1) b(static_cast<Eigen::Index>(j)) = fit.beta(static_cast<Eigen::Index>(i));
  }
  return steepest_path(b, fit.coding, options);
}

Design corner_path(const Eigen::VectorXd& from, const Eigen::VectorXd& to, std::vector<Coding> coding,
                   std::size_t steps) {
  if (from.size() != to.size() || static_cast<std::size_t>(from.size()) != coding.size()) {
    throw Error("doe.design.117", "corner_path",
                "from/to/coding sizes differ: " + std::to_string(from.size()) + ", " + std::to_string(to.size()) +
                    ", " + std::to_string(coding.size()));
  }
  if (steps < 1) throw Error("doe.design.116", "steps", "steps = 0: ask for at least one step");
  Eigen::MatrixXd pts(static_cast<Eigen::Index>(steps + 1), from.size());
  for (std::size_t s = 0; s <= steps; ++s) {
    const double f = static_cast<double>(s) / static_cast<double>(steps);
    pts.row(static_cast<Eigen::Index>(s)) = ((1.0 - f) * from + f * to).transpose();
  }
  return detail::assemble("corner_path", std::move(coding), pts, 0, {"equal coded steps between two points"});
}

}  // namespace ricecal::doe
