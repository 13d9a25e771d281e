#include "doe/detail/collinearity.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>

#include "doe/report.hpp"

namespace ricecal::doe::detail {

std::string describe_term(const Term& t, const std::vector<std::string>& names) {
  const std::string letters = t.label(), named = t.label(names);
  std::string plain = named;
  plain.erase(std::remove(plain.begin(), plain.end(), '*'), plain.end());
  return plain == letters ? letters : letters + " (" + named + ")";
}

std::string combination_text(const Model& model, const Eigen::MatrixXd& columns, Eigen::Index j,
                             const std::vector<Eigen::Index>& others, double threshold,
                             std::vector<Eigen::Index>* involved) {
  if (others.empty()) return "";
  Eigen::MatrixXd a(columns.rows(), static_cast<Eigen::Index>(others.size()));
  for (std::size_t k = 0; k < others.size(); ++k) a.col(static_cast<Eigen::Index>(k)) = columns.col(others[k]);
  const Eigen::VectorXd c = a.colPivHouseholderQr().solve(columns.col(j));
  // A term takes part when its share of the combination, |c_i|·‖column i‖, is above
  // `threshold` of the largest share.
  Eigen::VectorXd share(c.size());
  for (Eigen::Index i = 0; i < c.size(); ++i) share(i) = std::abs(c(i)) * a.col(i).norm();
  const double big = share.size() ? share.maxCoeff() : 0.0;
  std::string text;
  for (Eigen::Index i = 0; i < c.size(); ++i) {
    if (!(share(i) > threshold * big)) continue;
    const Eigen::Index term = others[static_cast<std::size_t>(i)];
    if (involved) involved->push_back(term);
    std::ostringstream os;
    os.precision(4);
    os << (c(i) < 0 ? (text.empty() ? "-" : " - ") : (text.empty() ? "" : " + "));
    std::ostringstream magnitude;
    magnitude.precision(4);
    magnitude << std::abs(c(i));
    if (magnitude.str() != "1") os << magnitude.str() << "*";
    os << model.terms[static_cast<std::size_t>(term)].label();
    text += os.str();
  }
  return text;
}

Collinearity collinearity(const Model& model, const std::vector<std::string>& names, const Eigen::MatrixXd& x,
                          double near_alias_vif, double rank_tolerance) {
  const Eigen::Index p = x.cols(), m = p - 1;
  Collinearity out;
  out.vif = Eigen::VectorXd::Ones(p);
  if (m < 1) return out;
  // Centred columns (the intercept's becomes zero); a term that is nearly constant over the
  // runs is nearly the intercept.
  Eigen::MatrixXd centred = x;
  centred.rowwise() -= centred.colwise().mean();
  std::string constant;
  for (Eigen::Index j = 1; j < p; ++j) {
    const double spread = centred.col(j).squaredNorm(), size = x.col(j).squaredNorm();
    if (spread > 0.0 && size / spread > near_alias_vif)
      constant += (constant.empty() ? "" : ", ") + describe_term(model.terms[static_cast<std::size_t>(j)], names);
  }
  if (!constant.empty())
    out.warnings.push_back("nearly constant over the runs (nearly aliased with the intercept): " + constant +
                           "; code the factors (centre and half-range) or widen their levels");
  if (m == 1) return out;  // one term: no other term to be correlated with
  Eigen::MatrixXd zs = centred.rightCols(m);
  for (Eigen::Index j = 0; j < m; ++j) {
    const double norm = zs.col(j).norm();
    if (norm > 0.0) zs.col(j) /= norm;
  }
  const Eigen::HouseholderQR<Eigen::MatrixXd> qr(zs);
  const Eigen::MatrixXd r = qr.matrixQR().topRows(m).triangularView<Eigen::Upper>();
  if (r.diagonal().cwiseAbs().minCoeff() <= rank_tolerance) {
    out.vif.tail(m).setConstant(std::numeric_limits<double>::quiet_NaN());
    out.warnings.push_back(
        "VIF not computable: the centred model columns are linearly dependent to within the rank tolerance " +
        shortest_text(rank_tolerance));
    return out;
  }
  const Eigen::MatrixXd rinv = r.triangularView<Eigen::Upper>().solve(Eigen::MatrixXd::Identity(m, m));
  out.vif.tail(m) = rinv.rowwise().squaredNorm();

  // Near-aliased terms, worst first, and what the worst one nearly is.
  std::vector<Eigen::Index> high;
  for (Eigen::Index j = 1; j < p; ++j)
    if (out.vif(j) > near_alias_vif) high.push_back(j);
  if (high.empty()) return out;
  std::stable_sort(high.begin(), high.end(), [&](auto a, auto b) { return out.vif(a) > out.vif(b); });
  std::string list;
  for (auto j : high)
    list += (list.empty() ? "" : ", ") + describe_term(model.terms[static_cast<std::size_t>(j)], names) + " (VIF " +
            format_number(out.vif(j)) + ")";
  std::vector<Eigen::Index> others;
  for (Eigen::Index j = 1; j < p; ++j)
    if (j != high.front()) others.push_back(j);
  const std::string combination = combination_text(model, centred, high.front(), others, 1e-3);
  out.warnings.push_back(
      "near-aliased terms (VIF above " + format_number(near_alias_vif) + "): " + list +
      (combination.empty() ? std::string()
                           : "; on these runs " + model.terms[static_cast<std::size_t>(high.front())].label() + " ≈ " +
                                 combination + " (centred)") +
      ". The design can hardly tell these terms apart: their coefficients are ill-determined (standard errors grow "
      "as √VIF); remove one of them or add runs that separate them");
  return out;
}

}  // namespace ricecal::doe::detail
