#include "doe/design.hpp"

namespace ricecal::doe {

Eigen::MatrixXd Design::actual() const { return to_actual(coded, coding); }

Eigen::MatrixXd Design::coded_in_run_order() const {
  if (run_order.empty()) return coded;
  Eigen::MatrixXd out(coded.rows(), coded.cols());
  for (std::size_t i = 0; i < run_order.size(); ++i) out.row(static_cast<Eigen::Index>(i)) = coded.row(run_order[i]);
  return out;
}

std::vector<std::string> Design::factor_names() const {
  std::vector<std::string> names;
  for (const auto& c : coding) names.push_back(c.name);
  return names;
}

}  // namespace ricecal::doe
