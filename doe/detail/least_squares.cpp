#include "doe/detail/least_squares.hpp"

namespace ricecal::doe::detail {

OrderedQr ordered_qr(const Eigen::MatrixXd& x, const Eigen::VectorXd& y) {
  OrderedQr out;
  const Eigen::Index n = x.rows(), p = x.cols();
  out.scale = x.colwise().norm().transpose();
  Eigen::MatrixXd xs = x;
  for (Eigen::Index j = 0; j < p; ++j)
    if (out.scale(j) > 0.0) xs.col(j) /= out.scale(j);
  Eigen::HouseholderQR<Eigen::MatrixXd> qr(xs);
  out.r = qr.matrixQR().topRows(p).triangularView<Eigen::Upper>();
  out.q = qr.householderQ() * Eigen::MatrixXd::Identity(n, p);
  Eigen::VectorXd qty = y;
  qty.applyOnTheLeft(qr.householderQ().adjoint());
  out.qty = qty.head(p);
  out.r_diag = out.r.diagonal().cwiseAbs();
  return out;
}

}  // namespace ricecal::doe::detail
