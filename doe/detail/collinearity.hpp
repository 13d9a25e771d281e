#pragma once
// Collinearity of a model's columns: Design-Expert's variance inflation factors,
// computed stably, and the words that name aliased and near-aliased terms.
//
// VIF_j = 1/(1 − R_j²) = [C⁻¹]_jj, C the correlation matrix of the non-intercept columns.
// C is never formed: with Z the centred columns scaled to unit norm and Z = Q_z R_z its
// QR, C = R_zᵀR_z, so [C⁻¹]_jj = ‖row j of R_z⁻¹‖², a sum of squares (no cancellation).
// Forming C and inverting it loses ~VIF·ε: at VIF 1e11 it printed VIFs of 1.000 and 0.000.
#include <Eigen/Dense>
#include <string>
#include <vector>

#include "doe/model.hpp"

namespace ricecal::doe::detail {

struct Collinearity {
  Eigen::VectorXd vif;                // per term; 1 for the intercept; NaN when not computable
  std::vector<std::string> warnings;  // near-aliased terms, in words, with the fix
};

// `x` is the model matrix (runs × terms, intercept first). A term is near-aliased when its
// VIF exceeds `near_alias_vif`, or when its column is nearly constant over the runs
// (‖x_j‖²/‖x_j − x̄_j‖² above the same bound: nearly aliased with the intercept).
// VIFs are not computable (NaN, with a warning) when |R_z,jj| <= rank_tolerance.
Collinearity collinearity(const Model& model, const std::vector<std::string>& names, const Eigen::MatrixXd& x,
                          double near_alias_vif, double rank_tolerance);

// "A + 0.5*B": column j of `columns` as the least-squares combination of the columns listed
// in `others` (terms of `model` with the same indices), naming the terms whose share
// |c_i|·‖column i‖ exceeds `threshold` of the largest (1e-8 for an exact alias, where the
// rest is round-off; larger for a near alias, where small shares only describe the misfit).
// Empty when none takes part.
std::string combination_text(const Model& model, const Eigen::MatrixXd& columns, Eigen::Index j,
                             const std::vector<Eigen::Index>& others, double threshold,
                             std::vector<Eigen::Index>* involved = nullptr);

// DX label, plus the label with names when the names are not the letters: "AB (kn*ks)".
std::string describe_term(const Term& t, const std::vector<std::string>& names);

}  // namespace ricecal::doe::detail
