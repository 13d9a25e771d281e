#pragma once
// Canonical analysis of a second-order fit (Myers, Montgomery & Anderson-Cook, RSM §6.3;
// rsm's canonical()): with ŷ = b0 + xᵀb + xᵀBx (B symmetric: pure quadratics on the diagonal,
// half the interactions off it) the stationary point is x_s = −½ B⁻¹ b, and the eigenvalues
// of B say whether it is a maximum (all < 0), a minimum (all > 0) or a saddle. Terms absent
// from the model count as zero; cubic and higher terms are not allowed.
#include <Eigen/Dense>
#include <string>

namespace ricecal::doe {

struct Fit;

struct CanonicalAnalysis {
  Eigen::VectorXd b;                  // linear coefficients (coded)
  Eigen::MatrixXd B;                  // symmetric quadratic-form matrix (coded)
  Eigen::VectorXd stationary_coded;   // −½ B⁻¹ b (NaN when B is singular)
  Eigen::VectorXd stationary_actual;  // same point in actual units
  double predicted = 0.0;             // ŷ at the stationary point
  Eigen::VectorXd eigenvalues;        // of B, ascending
  Eigen::MatrixXd eigenvectors;       // columns, coded directions
  std::string nature;                 // "maximum", "minimum", "saddle", or "ridge (singular B)"
  bool inside_region = false;         // stationary point within |x_i| <= 1
};

// Throws doe.fit.207 when the model has a term of degree > 2.
CanonicalAnalysis canonical_analysis(const Fit& fit);

}  // namespace ricecal::doe
