#include "sims/lab/particle_factory.hpp"

#include "sims/error.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>
#include <random>
#include <unordered_map>

namespace ricecal::sims {
namespace {

// Uniform hash grid of placed spheres (cell = largest sphere diameter), for
// the overlap test of a candidate: O(1) per sphere instead of O(placed).
class SphereGrid {
 public:
  explicit SphereGrid(double cell) : cell_(cell) {}
  bool overlaps(const Eigen::Vector3d& x, double r, double tol) const {
    const auto c = key(x);
    for (long i = -1; i <= 1; ++i)
      for (long j = -1; j <= 1; ++j)
        for (long k = -1; k <= 1; ++k) {
          const auto it = cells_.find(hash(c[0] + i, c[1] + j, c[2] + k));
          if (it == cells_.end()) continue;
          for (const int s : it->second)
            if ((x - x_[s]).norm() < r + r_[s] - tol) return true;
        }
    return false;
  }
  void add(const Eigen::Vector3d& x, double r) {
    const auto c = key(x);
    cells_[hash(c[0], c[1], c[2])].push_back(static_cast<int>(x_.size()));
    x_.push_back(x);
    r_.push_back(r);
  }

 private:
  std::array<long, 3> key(const Eigen::Vector3d& x) const {
    return {static_cast<long>(std::floor(x.x() / cell_)), static_cast<long>(std::floor(x.y() / cell_)),
            static_cast<long>(std::floor(x.z() / cell_))};
  }
  static std::uint64_t hash(long i, long j, long k) {
    return (static_cast<std::uint64_t>(i) * 73856093u) ^ (static_cast<std::uint64_t>(j) * 19349663u) ^
           (static_cast<std::uint64_t>(k) * 83492791u);
  }
  double cell_;
  std::unordered_map<std::uint64_t, std::vector<int>> cells_;  // hash collisions only add candidates
  std::vector<Eigen::Vector3d> x_;
  std::vector<double> r_;
};

double largest_radius(const std::vector<ParticleShape>& shapes) {
  double r = 0;
  for (const auto& s : shapes)
    for (const double ri : s.radii_m) r = std::max(r, ri);
  return r;
}

// Kinds in a seeded random order: counts[k] copies of k, shuffled.
std::vector<int> kind_order(const std::vector<int>& counts, std::mt19937_64& rng) {
  std::vector<int> order;
  for (std::size_t k = 0; k < counts.size(); ++k)
    order.insert(order.end(), std::max(0, counts[k]), static_cast<int>(k));
  std::shuffle(order.begin(), order.end(), rng);
  return order;
}

Eigen::Quaterniond random_orientation(std::mt19937_64& rng) {
  std::normal_distribution<double> n(0, 1);  // a normalised 4D Gaussian is uniform on SO(3)
  Eigen::Vector4d q(n(rng), n(rng), n(rng), n(rng));
  return Eigen::Quaterniond(q.normalized());
}

}  // namespace

double ParticleShape::bounding_radius_m() const {
  double r = 0;
  for (std::size_t i = 0; i < centres.size(); ++i) r = std::max(r, centres[i].norm() + radii_m[i]);
  return r;
}

bool FillRegion::contains(const Eigen::Vector3d& x, double r) const {
  if (x.z() - r < lo.z() || x.z() + r > hi.z()) return false;
  if (cylinder_radius_m > 0) return std::hypot(x.x(), x.y()) + r <= cylinder_radius_m;
  return x.x() - r >= lo.x() && x.x() + r <= hi.x() && x.y() - r >= lo.y() && x.y() + r <= hi.y();
}

double FillRegion::volume_m3() const {
  const double h = hi.z() - lo.z();
  return cylinder_radius_m > 0 ? std::numbers::pi * cylinder_radius_m * cylinder_radius_m * h
                               : (hi.x() - lo.x()) * (hi.y() - lo.y()) * h;
}

std::vector<Placement> factory_fill(const std::vector<ParticleShape>& shapes, const std::vector<int>& counts,
                                    FillRegion region, const FactoryOptions& o, FillRegion* used) {
  std::mt19937_64 rng(o.seed);
  std::uniform_real_distribution<double> u(0, 1);
  const double rmax = largest_radius(shapes);
  SphereGrid grid(std::max(2 * rmax, 1e-9));
  // Candidate centres are drawn where the reference point can be: the region
  // shrunk by nothing (containment is checked sphere by sphere).
  const Eigen::Vector3d lo = region.cylinder_radius_m > 0
                                 ? Eigen::Vector3d(-region.cylinder_radius_m, -region.cylinder_radius_m, region.lo.z())
                                 : region.lo;
  Eigen::Vector3d hi = region.cylinder_radius_m > 0
                           ? Eigen::Vector3d(region.cylinder_radius_m, region.cylinder_radius_m, region.hi.z())
                           : region.hi;
  int grown = 0;
  std::vector<Placement> out;
  const std::vector<int> order = kind_order(counts, rng);
  std::vector<Eigen::Vector3d> world;
  // Up to attempts_per_particle candidates with centres in [lo, hi] (z from z_lo).
  auto try_place = [&](int k, double z_lo) {
    const ParticleShape& s = shapes[static_cast<std::size_t>(k)];
    for (int a = 0; a < o.attempts_per_particle; ++a) {
      Placement p;
      p.shape = k;
      p.position = lo + (hi - lo).cwiseProduct(Eigen::Vector3d(u(rng), u(rng), 0));
      p.position.z() = z_lo + (hi.z() - z_lo) * u(rng);
      p.orientation = random_orientation(rng);
      const Eigen::Matrix3d R = p.orientation.toRotationMatrix();
      world.clear();
      bool ok = true;
      for (std::size_t i = 0; i < s.centres.size() && ok; ++i) {
        world.push_back(p.position + R * s.centres[i]);
        ok = region.contains(world.back(), s.radii_m[i]) && !grid.overlaps(world.back(), s.radii_m[i], 0.0);
      }
      if (!ok) continue;
      for (std::size_t i = 0; i < s.centres.size(); ++i) grid.add(world[i], s.radii_m[i]);
      out.push_back(p);
      return true;
    }
    return false;
  };
  for (const int k : order) {
    bool placed = try_place(k, lo.z());
    // A column: raise its top and draw in the new slab (still a function of the seed alone).
    while (!placed && o.grow_m > 0 && grown < 200) {
      region.hi.z() += o.grow_m, hi.z() += o.grow_m, ++grown;
      placed = try_place(k, std::max(lo.z(), hi.z() - 2 * o.grow_m));
    }
    if (!placed)
      throw Error("sims.run.392", o.path,
                  "the factory could not place particle " + std::to_string(out.size() + 1) + " of " +
                      std::to_string(order.size()) + " after " + std::to_string(o.attempts_per_particle) +
                      " attempts: the factory region is too small or too full; use fewer particles or a larger region");
  }
  if (used) *used = region;
  return out;
}

std::vector<Placement> packed_fill(const std::vector<ParticleShape>& shapes, const std::vector<int>& counts,
                                   const FillRegion& region, std::uint64_t seed, bool random_orient,
                                   const std::string& path, double spacing) {
  std::mt19937_64 rng(seed);
  std::uniform_real_distribution<double> u(-1, 1);
  struct Cell {
    Eigen::Quaterniond q = Eigen::Quaterniond::Identity();
    Eigen::Vector3d size = Eigen::Vector3d::Zero();    // cell edge lengths
    Eigen::Vector3d offset = Eigen::Vector3d::Zero();  // reference point from the cell centre
    std::vector<Eigen::Vector2d> sites;                // cell centres in the footprint
  };
  std::vector<Cell> cells(shapes.size());
  for (std::size_t k = 0; k < shapes.size(); ++k) {
    const ParticleShape& s = shapes[k];
    Cell& c = cells[k];
    if (random_orient) {
      c.size = Eigen::Vector3d::Constant(2 * s.bounding_radius_m() * spacing);
    } else {
      // Long axis of the body-frame extent along world y (elongated particles lie flat).
      Eigen::Vector3d blo = Eigen::Vector3d::Constant(1e300), bhi = -blo;
      for (std::size_t i = 0; i < s.centres.size(); ++i)
        blo = blo.cwiseMin(s.centres[i] - Eigen::Vector3d::Constant(s.radii_m[i])),
        bhi = bhi.cwiseMax(s.centres[i] + Eigen::Vector3d::Constant(s.radii_m[i]));
      Eigen::Index a = 0;
      (bhi - blo).maxCoeff(&a);
      c.q = Eigen::Quaterniond::FromTwoVectors(Eigen::Vector3d::Unit(a), Eigen::Vector3d::UnitY());
      Eigen::Vector3d wlo = Eigen::Vector3d::Constant(1e300), whi = -wlo;
      for (std::size_t i = 0; i < s.centres.size(); ++i) {
        const Eigen::Vector3d x = c.q * s.centres[i];
        wlo = wlo.cwiseMin(x - Eigen::Vector3d::Constant(s.radii_m[i])),
        whi = whi.cwiseMax(x + Eigen::Vector3d::Constant(s.radii_m[i]));
      }
      c.size = (whi - wlo) * spacing;
      c.offset = -0.5 * (whi + wlo);
    }
    const Eigen::Vector3d lo = region.cylinder_radius_m > 0
                                   ? Eigen::Vector3d(-region.cylinder_radius_m, -region.cylinder_radius_m, 0)
                                   : region.lo;
    const Eigen::Vector3d hi = region.cylinder_radius_m > 0
                                   ? Eigen::Vector3d(region.cylinder_radius_m, region.cylinder_radius_m, 0)
                                   : region.hi;
    for (double x = lo.x() + 0.5 * c.size.x(); x + 0.5 * c.size.x() <= hi.x() * (1 + 1e-12) + 1e-15; x += c.size.x())
      for (double y = lo.y() + 0.5 * c.size.y(); y + 0.5 * c.size.y() <= hi.y() * (1 + 1e-12) + 1e-15; y += c.size.y())
        if (region.cylinder_radius_m <= 0 ||
            (random_orient ? std::hypot(x, y) + s.bounding_radius_m()
                           : std::hypot(std::abs(x) + 0.5 * c.size.x(), std::abs(y) + 0.5 * c.size.y())) <=
                region.cylinder_radius_m)
          c.sites.emplace_back(x, y);
    if (c.sites.empty() && counts[k] > 0)
      throw Error("sims.run.393", path,
                  "not one particle of kind " + std::to_string(k) +
                      " fits the container's floor; make the container larger than a particle");
  }
  std::vector<Placement> out;
  std::vector<int> left(counts.begin(), counts.end());
  double z = region.lo.z();
  std::size_t turn = 0;
  for (;;) {
    int k = -1;
    for (std::size_t t = 0; t < shapes.size() && k < 0; ++t)
      if (left[(turn + t) % shapes.size()] > 0) k = static_cast<int>((turn + t) % shapes.size());
    if (k < 0) break;
    const Cell& c = cells[static_cast<std::size_t>(k)];
    for (const auto& s : c.sites) {
      if (left[static_cast<std::size_t>(k)] == 0) break;
      Placement p;
      p.shape = k;
      p.orientation =
          random_orient ? Eigen::Quaterniond(Eigen::Vector4d(u(rng), u(rng), u(rng), u(rng)).normalized()) : c.q;
      // Shift within the spare room of the cell (80 % of it, so neighbours never touch).
      const Eigen::Vector3d jitter =
          0.4 * (spacing - 1) / spacing * c.size.cwiseProduct(Eigen::Vector3d(u(rng), u(rng), 0));
      p.position = Eigen::Vector3d(s.x(), s.y(), z + 0.5 * c.size.z()) + c.offset + jitter;
      out.push_back(p);
      --left[static_cast<std::size_t>(k)];
    }
    z += c.size.z();
    turn = static_cast<std::size_t>(k) + 1;
  }
  return out;
}

bool placements_overlap(const std::vector<ParticleShape>& shapes, const std::vector<Placement>& placements,
                        double tol) {
  std::vector<Eigen::Vector3d> x;
  std::vector<double> r;
  std::vector<int> owner;
  for (std::size_t p = 0; p < placements.size(); ++p) {
    const ParticleShape& s = shapes[static_cast<std::size_t>(placements[p].shape)];
    for (std::size_t i = 0; i < s.centres.size(); ++i) {
      x.push_back(placements[p].position + placements[p].orientation * s.centres[i]);
      r.push_back(s.radii_m[i]);
      owner.push_back(static_cast<int>(p));
    }
  }
  for (std::size_t i = 0; i < x.size(); ++i)
    for (std::size_t j = i + 1; j < x.size(); ++j)
      if (owner[i] != owner[j] && (x[i] - x[j]).norm() < r[i] + r[j] - tol) return true;
  return false;
}

}  // namespace ricecal::sims
