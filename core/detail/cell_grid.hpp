#pragma once
// Linked cells: spheres binned on a regular grid of cubes of side `cell`
// (>= largest contact reach), stored cell by cell in increasing sphere id.
#include <algorithm>
#include <utility>
#include <vector>

#include "../types.hpp"

namespace ricecal::core::detail {

struct CellGrid {
  Vec3 origin = Vec3::Zero();
  double cell = 1.0;
  Eigen::Vector3i dims = Eigen::Vector3i::Ones();
  std::vector<int> cell_start;  // size cells + 1
  std::vector<int> sorted;      // sphere ids, cell by cell
  std::vector<int> cell_of;     // per sphere

  // False (and the grid left empty) when the positions' extent is not finite.
  bool build(const std::vector<Vec3>& x, double cell_size);
  Eigen::Vector3i coords(const Vec3& p) const {
    Eigen::Vector3i c = ((p - origin) / cell).array().floor().cast<int>();
    return c.cwiseMax(0).cwiseMin(dims - Eigen::Vector3i::Ones());
  }
  // Calls f(j) for every sphere j in the 27 cells around the cell of p.
  template <typename F>
  void for_each_near(const Vec3& p, F&& f) const {
    const Eigen::Vector3i c = coords(p);
    for (int dz = -1; dz <= 1; ++dz) {
      const int z = c.z() + dz;
      if (z < 0 || z >= dims.z()) continue;
      for (int dy = -1; dy <= 1; ++dy) {
        const int y = c.y() + dy;
        if (y < 0 || y >= dims.y()) continue;
        for (int dx = -1; dx <= 1; ++dx) {
          const int xx = c.x() + dx;
          if (xx < 0 || xx >= dims.x()) continue;
          const int id = (z * dims.y() + y) * dims.x() + xx;
          for (int k = cell_start[id]; k < cell_start[id + 1]; ++k) f(sorted[k]);
        }
      }
    }
  }
};

// All pairs (a < b) with |x_a - x_b| < r_a + r_b + reach, sorted.
std::vector<std::pair<int, int>> pairs_within(const std::vector<Vec3>& x, const std::vector<double>& r, double reach);

}  // namespace ricecal::core::detail
