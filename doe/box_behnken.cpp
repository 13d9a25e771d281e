#include "doe/box_behnken.hpp"

#include "doe/detail/assemble.hpp"
#include "doe/error.hpp"

namespace ricecal::doe {

std::vector<std::vector<std::size_t>> box_behnken_blocks(std::size_t k) {
  // 1-based, transcribed from Stat-Ease dexpy data/BB_0k.csv (Design-Expert order);
  // k = 6 and 7 are the incomplete-block designs of Box & Behnken (1960), Technometrics 2:455.
  std::vector<std::vector<std::size_t>> b;
  switch (k) {
    case 3: b = {{1, 2}, {1, 3}, {2, 3}}; break;
    case 4: b = {{1, 2}, {3, 4}, {1, 4}, {2, 3}, {1, 3}, {2, 4}}; break;
    case 5: b = {{1, 2}, {3, 4}, {2, 5}, {1, 3}, {4, 5}, {2, 3}, {1, 4}, {3, 5}, {1, 5}, {2, 4}}; break;
    case 6: b = {{1, 2, 4}, {2, 3, 5}, {3, 4, 6}, {1, 4, 5}, {2, 5, 6}, {1, 3, 6}}; break;
    case 7: b = {{4, 5, 6}, {1, 6, 7}, {2, 5, 7}, {1, 2, 4}, {3, 4, 7}, {1, 3, 5}, {2, 3, 6}}; break;
    default:
      throw Error("doe.design.111", "factors",
                  "Box-Behnken designs are defined here for 3..7 factors, got " + std::to_string(k));
  }
  for (auto& block : b)
    for (auto& i : block) --i;
  return b;
}

Design box_behnken(std::vector<Coding> factors, std::size_t centre_points) {
  const std::size_t k = factors.size();
  const auto blocks = box_behnken_blocks(k);
  const std::size_t m = blocks.front().size();
  const Eigen::MatrixXd corner = detail::yates_full_factorial(m);  // first listed factor fastest
  Eigen::MatrixXd pts =
      Eigen::MatrixXd::Zero(static_cast<Eigen::Index>(blocks.size()) * corner.rows(), static_cast<Eigen::Index>(k));
  Eigen::Index row = 0;
  for (const auto& block : blocks)
    for (Eigen::Index r = 0; r < corner.rows(); ++r, ++row)
      for (std::size_t j = 0; j < m; ++j)
        pts(row, static_cast<Eigen::Index>(block[j])) = corner(r, static_cast<Eigen::Index>(j));
  return detail::assemble("box_behnken", std::move(factors), pts, centre_points);
}

}  // namespace ricecal::doe
