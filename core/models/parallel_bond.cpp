#include "parallel_bond.hpp"

#include <cmath>
#include <numbers>

namespace ricecal::core::models {

ParallelBondSection make_parallel_bond_section(double radius, double s_n, double s_t, double sigma_c, double tau_c,
                                               bool unbreakable) {
  ParallelBondSection b;
  const double pi = std::numbers::pi;
  b.radius = radius;
  b.area = pi * radius * radius;
  b.inertia = 0.25 * pi * std::pow(radius, 4);
  b.polar = 0.5 * pi * std::pow(radius, 4);
  b.s_n = s_n;
  b.s_t = s_t;
  b.sigma_c = sigma_c;
  b.tau_c = tau_c;
  b.unbreakable = unbreakable;
  return b;
}

}  // namespace ricecal::core::models
