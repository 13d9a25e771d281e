#include "parallel_bond.hpp"

#include <cmath>
#include <numbers>

namespace ricecal::core::models {

ParallelBondSection make_parallel_bond_section(double radius, double s_n, double s_t, double sigma_c,
                                               double tau_c, bool unbreakable) {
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

namespace {
// Rotation that carries unit vector a onto unit vector b (shortest arc).
Quat carry(const Vec3& a, const Vec3& b) { return Quat::FromTwoVectors(a, b); }
}  // namespace

void parallel_bond_stresses(const ParallelBondSection& b, const ParallelBondState& s, double& sigma,
                            double& tau) {
  sigma = s.normal_force / b.area + s.bending_moment.norm() * b.radius / b.inertia;
  tau = s.shear_force.norm() / b.area + std::abs(s.twist_moment) * b.radius / b.polar;
}

ParallelBondResult parallel_bond(const ParallelBondSection& b, const Vec3& n, const Vec3& v_rel,
                                 const Vec3& w_rel, const Vec3& w_mean, double dt, ParallelBondState& s) {
  // 1. turn the stored vectors with the bond: axis change, then spin about the axis
  const Quat turn = Quat(Eigen::AngleAxisd(w_mean.dot(n) * dt, n)) * carry(s.axis, n);
  s.shear_force = turn * s.shear_force;
  s.bending_moment = turn * s.bending_moment;
  s.shear_force -= s.shear_force.dot(n) * n;        // remove round-off drift out of the plane
  s.bending_moment -= s.bending_moment.dot(n) * n;
  s.axis = n;

  // 2. increments (PC2004 eqs. 6-9)
  const double v_n = v_rel.dot(n);
  const Vec3 v_t = v_rel - v_n * n;
  const double w_n = w_rel.dot(n);
  const Vec3 w_t = w_rel - w_n * n;
  s.normal_force += b.s_n * b.area * v_n * dt;
  s.shear_force += b.s_t * b.area * dt * v_t;
  s.twist_moment += b.s_t * b.polar * w_n * dt;
  s.bending_moment += b.s_n * b.inertia * dt * w_t;

  // 3. result and failure (eq. 12)
  ParallelBondResult r;
  r.force_on_i = s.normal_force * n + s.shear_force;
  r.moment_on_i = s.twist_moment * n + s.bending_moment;
  parallel_bond_stresses(b, s, r.normal_stress, r.shear_stress);
  r.breaks = !b.unbreakable && (r.normal_stress >= b.sigma_c || r.shear_stress >= b.tau_c);
  r.elastic_energy = s.normal_force * s.normal_force / (2.0 * b.s_n * b.area) +
                     s.shear_force.squaredNorm() / (2.0 * b.s_t * b.area) +
                     s.twist_moment * s.twist_moment / (2.0 * b.s_t * b.polar) +
                     s.bending_moment.squaredNorm() / (2.0 * b.s_n * b.inertia);
  return r;
}

}  // namespace ricecal::core::models
