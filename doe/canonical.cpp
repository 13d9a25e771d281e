#include "doe/canonical.hpp"

#include <cmath>
#include <limits>

#include "doe/error.hpp"
#include "doe/fit.hpp"

namespace ricecal::doe {

CanonicalAnalysis canonical_analysis(const Fit& fit) {
  const auto k = static_cast<Eigen::Index>(fit.model.factors);
  CanonicalAnalysis c;
  c.b = Eigen::VectorXd::Zero(k);
  c.B = Eigen::MatrixXd::Zero(k, k);
  double b0 = 0.0;
  for (std::size_t t = 0; t < fit.model.size(); ++t) {
    const Term& term = fit.model.terms[t];
    const double v = fit.beta(static_cast<Eigen::Index>(t));
    if (term.degree() > 2)
      throw Error("doe.fit.207", "term " + term.label(),
                  "canonical analysis needs a model of degree <= 2; " + term.label() + " has degree " +
                      std::to_string(term.degree()));
    std::vector<Eigen::Index> idx;
    for (Eigen::Index j = 0; j < k; ++j)
      for (int p = 0; p < term.powers[static_cast<std::size_t>(j)]; ++p) idx.push_back(j);
    if (idx.empty())
      b0 = v;
    else if (idx.size() == 1)
      c.b(idx[0]) = v;
    else if (idx[0] == idx[1])
      c.B(idx[0], idx[0]) = v;
    else
      c.B(idx[0], idx[1]) = c.B(idx[1], idx[0]) = 0.5 * v;
  }
  const Eigen::SelfAdjointEigenSolver<Eigen::MatrixXd> eig(c.B);
  c.eigenvalues = eig.eigenvalues();
  c.eigenvectors = eig.eigenvectors();
  const double scale = c.eigenvalues.cwiseAbs().maxCoeff();
  // rsm ≥ 2.10 treats eigenvalues below 0.1·max as zero for its ridge handling; here only an
  // exactly (numerically) singular B is called a ridge, so the stationary point stays defined.
  const bool singular = scale == 0.0 || c.eigenvalues.cwiseAbs().minCoeff() <= 1e-12 * scale;
  if (singular) {
    c.stationary_coded = Eigen::VectorXd::Constant(k, std::numeric_limits<double>::quiet_NaN());
    c.nature = "ridge (singular B)";
    c.predicted = std::numeric_limits<double>::quiet_NaN();
  } else {
    c.stationary_coded = -0.5 * eig.eigenvectors() *
                         (eig.eigenvalues().cwiseInverse().asDiagonal() * (eig.eigenvectors().transpose() * c.b));
    c.nature = c.eigenvalues.maxCoeff() < 0.0 ? "maximum" : (c.eigenvalues.minCoeff() > 0.0 ? "minimum" : "saddle");
    c.predicted = b0 + 0.5 * c.b.dot(c.stationary_coded);  // ŷ_s = b0 + ½ x_sᵀ b
    c.inside_region = c.stationary_coded.cwiseAbs().maxCoeff() <= 1.0;
  }
  c.stationary_actual.resize(k);
  for (Eigen::Index j = 0; j < k; ++j)
    c.stationary_actual(j) = fit.coding[static_cast<std::size_t>(j)].to_actual(c.stationary_coded(j));
  return c;
}

}  // namespace ricecal::doe
