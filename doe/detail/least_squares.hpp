#pragma once
// Unpivoted Householder QR of the column-scaled model matrix, in model order.
// Column order matters: |R_jj| (columns scaled to unit norm) is the distance of
// column j from the span of the earlier columns, so the first aliased term is the
// first j with a tiny |R_jj|; and (Qᵀy)_j² is term j's sequential (Type I) SS.
// The thin Q gives the leverages without forming (XᵀX)⁻¹: h_ii = ‖Q_i‖² (row i), which
// stays accurate when columns are nearly dependent (an explicit inverse loses
// ~cond(XᵀX)·ε there: leverages off by 1e-5 at VIF 1e11).
#include <Eigen/Dense>

namespace ricecal::doe::detail {

struct OrderedQr {
  Eigen::VectorXd scale;   // column norms of X (X = Xs · diag(scale))
  Eigen::MatrixXd q;       // n × p thin Q (orthonormal columns spanning X)
  Eigen::MatrixXd r;       // p × p upper triangle of Xs
  Eigen::VectorXd qty;     // first p entries of Qᵀy
  Eigen::VectorXd r_diag;  // |R_jj|
};

OrderedQr ordered_qr(const Eigen::MatrixXd& x, const Eigen::VectorXd& y);

}  // namespace ricecal::doe::detail
