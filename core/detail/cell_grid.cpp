#include "cell_grid.hpp"

#include <cmath>
#include <limits>

namespace ricecal::core::detail {

bool CellGrid::build(const std::vector<Vec3>& x, double cell_size) {
  const int n = static_cast<int>(x.size());
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::max()), hi = -lo;
  for (const auto& p : x) {
    lo = lo.cwiseMin(p);
    hi = hi.cwiseMax(p);
  }
  if (n == 0) lo = hi = Vec3::Zero();
  cell = cell_size > 0.0 ? cell_size : 1.0;
  if (!lo.allFinite() || !hi.allFinite() || !std::isfinite(cell)) {
    dims = Eigen::Vector3i::Ones();
    cell_start.assign(2, 0), sorted.clear(), cell_of.clear();
    return false;
  }
  // keep the grid at most ~2 cells per sphere (sparse scenes: fewer, larger cells); counted in doubles so a
  // huge extent cannot overflow the integer cell counts
  const double limit = std::max(8.0, 2.0 * n);
  for (;;) {
    const Eigen::Array3d d = ((hi - lo) / cell).array().floor() + 1.0;
    if (d.prod() <= limit) {
      dims = d.cast<int>();
      break;
    }
    cell *= d.maxCoeff() > 1e6 ? d.maxCoeff() / 1e3 : 1.26;
  }
  origin = lo;
  const int cells = dims.x() * dims.y() * dims.z();
  cell_of.resize(n);
  cell_start.assign(cells + 1, 0);
  for (int i = 0; i < n; ++i) {
    const Eigen::Vector3i c = coords(x[i]);
    cell_of[i] = (c.z() * dims.y() + c.y()) * dims.x() + c.x();
    ++cell_start[cell_of[i] + 1];
  }
  for (int c = 0; c < cells; ++c) cell_start[c + 1] += cell_start[c];
  sorted.resize(n);
  std::vector<int> fill(cell_start.begin(), cell_start.end() - 1);
  for (int i = 0; i < n; ++i) sorted[fill[cell_of[i]]++] = i;
  return true;
}

std::vector<std::pair<int, int>> pairs_within(const std::vector<Vec3>& x, const std::vector<double>& r, double reach) {
  std::vector<std::pair<int, int>> out;
  if (x.empty()) return out;
  const double r_max = *std::max_element(r.begin(), r.end());
  CellGrid grid;
  grid.build(x, 2.0 * r_max + reach);
  for (int a = 0; a < static_cast<int>(x.size()); ++a)
    grid.for_each_near(x[a], [&](int b) {
      if (b <= a) return;
      const double cut = r[a] + r[b] + reach;
      if ((x[a] - x[b]).squaredNorm() < cut * cut) out.emplace_back(a, b);
    });
  std::sort(out.begin(), out.end());
  return out;
}

}  // namespace ricecal::core::detail
