#include "doe/plackett_burman.hpp"

#include "doe/detail/assemble.hpp"
#include "doe/error.hpp"

namespace ricecal::doe {

std::vector<int> plackett_burman_generator(std::size_t runs) {
  // First rows of Plackett & Burman (1946), Biometrika 33:305, for N = 12, 20, 24.
  const char* text = nullptr;
  switch (runs) {
    case 12: text = "++-+++---+-"; break;
    case 20: text = "++--++++-+-+----++-"; break;
    case 24: text = "+++++-+-++--++--+-+----"; break;
    default:
      throw Error("doe.design.112", "runs",
                  "Plackett-Burman designs are available for N = 12, 20 or 24 runs, got " + std::to_string(runs));
  }
  std::vector<int> g;
  for (const char* c = text; *c; ++c) g.push_back(*c == '+' ? 1 : -1);
  return g;
}

Design plackett_burman(std::vector<Coding> factors, std::size_t runs, std::size_t centre_points) {
  const std::vector<int> g = plackett_burman_generator(runs);
  const std::size_t k = factors.size();
  if (k < 1 || k > runs - 1) {
    throw Error("doe.design.112", "factors",
                "a " + std::to_string(runs) + "-run Plackett-Burman design takes 1.." + std::to_string(runs - 1) +
                    " factors, got " + std::to_string(k) + (k > runs - 1 ? "; use a larger N" : ""));
  }
  const std::size_t m = runs - 1;
  Eigen::MatrixXd full(static_cast<Eigen::Index>(runs), static_cast<Eigen::Index>(m));
  // Row r (0-based) is the generator shifted right r times: entry j = g[(j − r) mod m].
  for (std::size_t r = 0; r < m; ++r)
    for (std::size_t j = 0; j < m; ++j)
      full(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(j)) = g[(j + m - r % m) % m];
  full.row(static_cast<Eigen::Index>(m)).setConstant(-1.0);
  return detail::assemble("plackett_burman", std::move(factors), full.leftCols(static_cast<Eigen::Index>(k)),
                          centre_points,
                          {"Plackett-Burman N=" + std::to_string(runs) + ", first " + std::to_string(k) + " columns"});
}

}  // namespace ricecal::doe
