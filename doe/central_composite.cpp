#include "doe/central_composite.hpp"

#include <cmath>
#include <sstream>

#include "doe/detail/assemble.hpp"
#include "doe/error.hpp"
#include "doe/factorial.hpp"

namespace ricecal::doe {

std::vector<std::string> CentralCompositeOptions::validate() const {
  std::vector<std::string> m;
  if (alpha == CcdAlpha::custom && !(custom_alpha > 0.0 && std::isfinite(custom_alpha)))
    m.push_back("custom_alpha = " + std::to_string(custom_alpha) + " must be a finite number > 0");
  return m;
}

double ccd_alpha(CcdAlpha rule, std::size_t k, std::size_t nf, std::size_t n0, double custom_alpha) {
  switch (rule) {
    case CcdAlpha::face_centred: return 1.0;
    case CcdAlpha::rotatable: return std::pow(static_cast<double>(nf), 0.25);
    case CcdAlpha::orthogonal: {
      const double n = static_cast<double>(nf + 2 * k + n0);
      const double f = static_cast<double>(nf);
      const double s = std::sqrt(n) - std::sqrt(f);
      return std::pow(f * s * s / 4.0, 0.25);
    }
    case CcdAlpha::custom: return custom_alpha;
  }
  return 1.0;
}

Design central_composite(std::vector<Coding> factors, const CentralCompositeOptions& options) {
  const std::size_t k = factors.size();
  if (k < 2 || k > 12) {
    throw Error("doe.design.114", "factors",
                "a central composite design takes 2..12 factors, got " + std::to_string(k));
  }
  if (auto msgs = options.validate(); !msgs.empty()) throw Error("doe.design.115", "options", msgs.front());
  const Design core =
      options.generators.empty() ? full_factorial(factors, 0) : fractional_factorial(factors, options.generators, 0);
  const std::size_t nf = core.runs();
  const double a = ccd_alpha(options.alpha, k, nf, options.centre_points, options.custom_alpha);
  Eigen::MatrixXd pts = Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(nf + 2 * k), static_cast<Eigen::Index>(k));
  pts.topRows(static_cast<Eigen::Index>(nf)) = core.coded;
  for (std::size_t j = 0; j < k; ++j) {
    pts(static_cast<Eigen::Index>(nf + 2 * j), static_cast<Eigen::Index>(j)) = -a;
    pts(static_cast<Eigen::Index>(nf + 2 * j + 1), static_cast<Eigen::Index>(j)) = a;
  }
  std::ostringstream os;
  os.precision(10);
  os << "alpha = " << a;
  std::vector<std::string> notes = core.notes;
  notes.push_back(os.str());
  return detail::assemble("central_composite", std::move(factors), pts, options.centre_points, std::move(notes));
}

}  // namespace ricecal::doe
