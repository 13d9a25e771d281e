#include "doe/detail/assemble.hpp"

#include "doe/error.hpp"

namespace ricecal::doe::detail {

Design assemble(std::string kind, std::vector<Coding> coding, const Eigen::MatrixXd& points, std::size_t centre_points,
                std::vector<std::string> notes) {
  if (centre_points > kMaxCentrePoints)
    throw Error(
        "doe.design.119", "centre_points",
        std::to_string(centre_points) + " centre points: a design takes 0.." + std::to_string(kMaxCentrePoints));
  Design d;
  d.kind = std::move(kind);
  const Eigen::Index n = points.rows() + static_cast<Eigen::Index>(centre_points);
  d.coded = Eigen::MatrixXd::Zero(n, points.cols());
  d.coded.topRows(points.rows()) = points;
  d.centre_points = centre_points;
  d.std_order.resize(static_cast<std::size_t>(n));
  for (std::size_t i = 0; i < d.std_order.size(); ++i) d.std_order[i] = i + 1;
  for (const auto& c : coding)
    if (c.asymmetric()) notes.push_back(c.asymmetry_note());
  d.coding = std::move(coding);
  d.notes = std::move(notes);
  return d;
}

Eigen::MatrixXd yates_full_factorial(std::size_t k) {
  const Eigen::Index n = Eigen::Index{1} << k;
  Eigen::MatrixXd m(n, static_cast<Eigen::Index>(k));
  for (Eigen::Index i = 0; i < n; ++i)
    for (std::size_t j = 0; j < k; ++j) m(i, static_cast<Eigen::Index>(j)) = ((i >> j) & 1) ? 1.0 : -1.0;
  return m;
}

}  // namespace ricecal::doe::detail
