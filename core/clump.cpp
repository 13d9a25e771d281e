// Mass properties of a union of spheres.
//
// Overlapping spheres must not be counted twice, so the union is integrated
// on a regular grid: a cell belongs to the body if its centre lies inside any
// sphere (midpoint rule). The grid is fixed by the geometry alone, so the
// result is deterministic. Cells of size h = d_min / cells_per_min_diameter;
// with the default 40, clump_test.cpp checks the volume of a single sphere
// and of a two-sphere lens union to 0.2 % and the inertia to 0.5 %.
// Cells deep inside one sphere are not special-cased: simple and exact enough.
#include "clump.hpp"

#include <Eigen/Eigenvalues>
#include <algorithm>
#include <cmath>
#include <limits>
#include <sstream>
#include <vector>

#include "error.hpp"

namespace ricecal::core {

std::vector<std::string> MassIntegrationOptions::validate() const {
  std::vector<std::string> m;
  if (cells_per_min_diameter < 4 || cells_per_min_diameter > 400) {
    std::ostringstream s;
    s << "cells_per_min_diameter = " << cells_per_min_diameter << " must be in [4, 400]";
    m.push_back(s.str());
  }
  return m;
}

MassProperties union_mass_properties(const std::vector<ClumpSphere>& spheres, double density,
                                     const MassIntegrationOptions& options) {
  if (spheres.empty()) throw Error("core.clump.110", "a clump needs at least one sphere");
  for (const auto& msg : options.validate()) throw Error("core.clump.111", msg);
  if (!(density > 0.0)) throw Error("core.clump.112", "clump density must be positive");
  Vec3 lo = Vec3::Constant(std::numeric_limits<double>::max());
  Vec3 hi = -lo;
  double r_min = std::numeric_limits<double>::max();
  for (std::size_t k = 0; k < spheres.size(); ++k) {
    const auto& s = spheres[k];
    if (!(s.radius_m > 0.0))
      throw Error("core.clump.113", "clump sphere " + std::to_string(k) + ": radius must be positive");
    lo = lo.cwiseMin(s.centre - Vec3::Constant(s.radius_m));
    hi = hi.cwiseMax(s.centre + Vec3::Constant(s.radius_m));
    r_min = std::min(r_min, s.radius_m);
  }
  const double h = 2.0 * r_min / options.cells_per_min_diameter;
  const Eigen::Vector3i n = ((hi - lo) / h).array().ceil().cast<int>().cwiseMax(1);
  const double cell_volume = h * h * h;
  // Moments: count, first moments, second moments (accumulated per x-slab in a fixed order)
  double count = 0.0;
  Vec3 first = Vec3::Zero();
  Mat3 second = Mat3::Zero();
  // Per row of cells along z, each sphere is tested only on the cells its chord could reach (its exact
  // half-width plus two cells of slack); the test itself and the cells' order of summation are those of
  // testing every sphere on every cell, so the result is the same bit for bit, and a ring of many spheres
  // costs its cells, not cells x spheres.
  std::vector<unsigned char> inside(n.z());
  for (int ix = 0; ix < n.x(); ++ix) {
    const double x = lo.x() + (ix + 0.5) * h;
    double c_slab = 0.0;
    Vec3 f_slab = Vec3::Zero();
    Mat3 s_slab = Mat3::Zero();
    for (int iy = 0; iy < n.y(); ++iy) {
      const double y = lo.y() + (iy + 0.5) * h;
      std::fill(inside.begin(), inside.end(), 0);
      int first = n.z(), last = -1;
      for (const auto& s : spheres) {
        const double dx = x - s.centre.x(), dy = y - s.centre.y(), r2 = s.radius_m * s.radius_m;
        const double chord2 = r2 - (dx * dx + dy * dy);
        if (chord2 < -4.0 * h * h) continue;  // the row passes well outside this sphere
        const double half = std::sqrt(std::max(chord2, 0.0));
        const double z0 = (s.centre.z() - half - lo.z()) / h - 0.5, z1 = (s.centre.z() + half - lo.z()) / h - 0.5;
        const int k0 = std::max(0, static_cast<int>(std::floor(z0)) - 2);
        const int k1 = std::min(n.z() - 1, static_cast<int>(std::ceil(z1)) + 2);
        for (int iz = k0; iz <= k1; ++iz) {
          if (inside[iz]) continue;
          const Vec3 p(x, y, lo.z() + (iz + 0.5) * h);
          if ((p - s.centre).squaredNorm() <= r2) inside[iz] = 1, first = std::min(first, iz), last = std::max(last, iz);
        }
      }
      for (int iz = first; iz <= last; ++iz) {
        if (!inside[iz]) continue;
        const Vec3 p(x, y, lo.z() + (iz + 0.5) * h);
        c_slab += 1.0;
        f_slab += p;
        s_slab += p * p.transpose();
      }
    }
    count += c_slab;
    first += f_slab;
    second += s_slab;
  }
  MassProperties mp;
  mp.volume_m3 = count * cell_volume;
  mp.mass_kg = density * mp.volume_m3;
  mp.centre_of_mass = first / count;
  // second moment about the centre, plus each cell's own h^2/12 spread
  const Mat3 cov =
      second / count - mp.centre_of_mass * mp.centre_of_mass.transpose() + Mat3::Identity() * (h * h / 12.0);
  const Mat3 inertia = mp.mass_kg * (cov.trace() * Mat3::Identity() - cov);
  Eigen::SelfAdjointEigenSolver<Mat3> eig(inertia);
  mp.principal_inertia = eig.eigenvalues();
  mp.principal_axes = eig.eigenvectors();
  if (mp.principal_axes.determinant() < 0.0) mp.principal_axes.col(2) *= -1.0;
  return mp;
}

ClumpTemplate make_clump_template(const std::vector<ClumpSphere>& spheres, double density,
                                  const MassIntegrationOptions& options, Quat* design_to_body) {
  const MassProperties mp = union_mass_properties(spheres, density, options);
  ClumpTemplate t;
  t.volume_m3 = mp.volume_m3;
  t.mass_kg = mp.mass_kg;
  t.principal_inertia = mp.principal_inertia;
  const Mat3 to_body = mp.principal_axes.transpose();
  for (const auto& s : spheres) t.spheres.push_back({to_body * (s.centre - mp.centre_of_mass), s.radius_m});
  if (design_to_body) *design_to_body = Quat(to_body);
  return t;
}

}  // namespace ricecal::core
