#pragma once
// Contacts one at a time: for each active sphere its own pairs (i < j,
// ascending j), then its walls, summed into it in list order; the j side
// stored at the pair's reverse slot for finish_sphere.hpp. The path of CPUs
// without AVX2, of the epsd rolling model and of `packed_contacts = false`;
// the four-at-a-time kernel (contact_packed.hpp) gives the same bits.
#include <cmath>

#include "../models/contact_law.hpp"
#include "../models/rolling_cdt.hpp"
#include "../models/rolling_epsd.hpp"
#include "contact_wall.hpp"
#include "parallel.hpp"
#include "state.hpp"

namespace ricecal::core::detail {

template <models::RollingKind Rolling>
inline void rolling_torque(const State& s, double mu_r, double r_star, const models::ContactForce& c, const Vec3& n,
                           const Vec3& w_rel, double inertia_r, Vec3& spring, Vec3& torque_i, double& power) {
  using models::RollingKind;
  if constexpr (Rolling == RollingKind::cdt) {
    const auto r = models::rolling_cdt(mu_r, r_star, c.elastic_normal_force, n, w_rel);
    torque_i = r.torque_on_i;
    power += r.dissipated_power;
  } else if constexpr (Rolling == RollingKind::epsd) {
    const auto r = models::rolling_epsd(mu_r, r_star, c.elastic_normal_force, c.tangential_stiffness, inertia_r,
                                        s.opt.epsd_viscous_damping, n, w_rel, s.dt, spring);
    torque_i = r.torque_on_i;
    power += r.dissipated_power;
  } else {
    (void)s, (void)mu_r, (void)r_star, (void)c, (void)n, (void)w_rel, (void)inertia_r, (void)spring, (void)power;
    torque_i.setZero();
  }
}

// The sphere-sphere pairs sphere i owns (i < j, ascending j): force law,
// sums into (f, t, power) in list order, the j side stored for the reduction.
template <class Model, models::RollingKind Rolling>
inline void own_pairs(State& s, int i, Vec3& f_sum, Vec3& t_sum, double& power_sum) {
  using models::RollingKind;
  // Raw pointers held in locals: the byte store to `touching` may alias anything,
  // so through the vectors every field pointer would be reloaded after it.
  const SphereStore& sp = s.sp;
  PairStore& p = s.pairs;
  const Vec3* __restrict x = sp.x.data();
  const Vec3* __restrict v = sp.v.data();
  const Vec3* __restrict w = sp.w.data();
  const Vec3* __restrict v_end = sp.v_end.data();
  const Vec3* __restrict w_end = sp.w_end.data();
  const double* __restrict radius = sp.r.data();
  const int* __restrict material = sp.material.data();
  const int* __restrict partner = p.partner.data();
  const double* __restrict r_star = p.r_star.data();
  const double* __restrict m_star = p.m_star.data();
  Vec3* __restrict shear = p.shear.data();
  Vec3* __restrict force_j = p.force.data();
  Vec3* __restrict torque_j = p.torque_j.data();
  unsigned char* __restrict touching = p.touching.data();
  const models::PairConstants* constants_row = s.contact_pair.data() + material[i] * s.materials;
  const MaterialPairConstants* table_row = s.pair_table.data() + material[i] * s.materials;
  const double dt = s.dt, inv_dt = s.inv_dt;
  const Vec3 xi = x[i], vi = v[i], wi = w[i], vi_end = v_end[i], wi_end = w_end[i];
  const double ri = radius[i];
  const int k_end = p.offsets[i + 1];
  for (int k = p.offsets[i]; k < k_end; ++k) {
    const int j = partner[k];
    const Vec3 d = xi - x[j];
    const double rj = radius[j];
    const double sum = ri + rj;
    const double dist2 = d.squaredNorm();
    if (dist2 >= sum * sum) {  // beyond contact: squared distances only
      if (touching[k]) {
        touching[k] = 0;
        shear[k].setZero();
        if constexpr (Rolling == RollingKind::epsd) p.rolling[k].setZero();
        force_j[p.rev_slot[k]].setZero();
        torque_j[p.rev_slot[k]].setZero();
      }
      continue;
    }
    const double dist = std::sqrt(dist2);
    const Vec3 n = d * (1.0 / dist);  // one division, not three
    const double delta = sum - dist;
    const double cri = ri - 0.5 * delta, crj = rj - 0.5 * delta;
    const Vec3 v_rel = (vi - cri * wi.cross(n)) - (v[j] + crj * w[j].cross(n));
    const Vec3 v_damp = (vi_end - cri * wi_end.cross(n)) - (v_end[j] + crj * w_end[j].cross(n));
    models::PairConstants pc = constants_row[material[j]];
    pc.r_star = r_star[k];
    pc.m_star = m_star[k];
    Vec3 spring = shear[k];
    const auto c = models::contact_force<Model>(pc, delta, n, v_rel, v_damp, dt, inv_dt, spring);
    const Vec3 n_x_ft = n.cross(c.tangential_force);
    const Vec3 force = c.normal_force + c.tangential_force;
    double power = c.dissipated_power;
    Vec3 roll = Vec3::Zero();
    if constexpr (Rolling != RollingKind::none) {
      const double mu_r = table_row[material[j]].rolling_friction;
      const double inertia_r = Rolling == RollingKind::epsd
                                   ? reduced(1.4 * sp.contact_mass[i] * ri * ri, 1.4 * sp.contact_mass[j] * rj * rj)
                                   : 0.0;
      Vec3 dummy;
      rolling_torque<Rolling>(s, mu_r, pc.r_star, c, n, wi - w[j], inertia_r,
                              Rolling == RollingKind::epsd ? p.rolling[k] : dummy, roll, power);
    }
    f_sum += force;
    t_sum += -cri * n_x_ft + roll;
    power_sum += power;
    shear[k] = spring;
    force_j[p.rev_slot[k]] = force;
    torque_j[p.rev_slot[k]] = -crj * n_x_ft - roll;
    touching[k] = 1;
  }
}

// The wall candidates of sphere i, in entry order; the wall side stored for the wall totals.
template <class Model, models::RollingKind Rolling>
void wall_pairs(State& s, int i, Vec3& f_sum, Vec3& t_sum, double& power_sum) {
  using models::RollingKind;
  auto& sp = s.sp;
  auto& w = s.wc;
  const int nm = s.materials;
  const double dt = s.dt, inv_dt = s.inv_dt;
  for (int k = w.offsets[i]; k < w.offsets[i + 1]; ++k) {
    WallContactGeometry g;
    if (!wall_contact_geometry(s, i, k, g)) continue;
    const WallState& wall = s.walls[w.wall_part[k] / 8];
    const double delta = g.delta, cr = g.lever;
    const Vec3 &n = g.normal, &cp = g.point, &v_wall = g.wall_velocity;
    const Vec3 v_rel = sp.v[i] - cr * sp.w[i].cross(n) - v_wall;
    const Vec3 v_end = sp.v_end[i] - cr * sp.w_end[i].cross(n) - v_wall;
    models::PairConstants pc = s.contact_pair[sp.material[i] * nm + wall.material];
    pc.r_star = sp.r[i];
    pc.m_star = sp.contact_mass[i];
    const auto f = models::contact_force<Model>(pc, delta, n, v_rel, v_end, dt, inv_dt, w.shear[k]);
    const Vec3 force = f.normal_force + f.tangential_force;
    double power = f.dissipated_power;
    Vec3 roll = Vec3::Zero();
    if constexpr (Rolling != RollingKind::none) {
      const double mu_r = s.pair_table[sp.material[i] * nm + wall.material].rolling_friction;
      Vec3 dummy;
      rolling_torque<Rolling>(s, mu_r, pc.r_star, f, n, sp.w[i] - wall.omega,
                              1.4 * sp.contact_mass[i] * sp.r[i] * sp.r[i],
                              Rolling == RollingKind::epsd ? w.rolling[k] : dummy, roll, power);
    }
    const Vec3& ref = wall.reference_world;
    f_sum += force;
    t_sum += -cr * n.cross(f.tangential_force) + roll;
    power_sum += power;
    w.force[k] = force;
    w.wall_torque[k] = (cp - ref).cross(-force) - roll;
  }
}

// One pass over the spheres: each sphere's own pairs, then its walls. The
// per-sphere sums start from the user loads and are finished in
// apply_body_forces (pairs naming the sphere, then bonds), always in that order.
template <class Model, models::RollingKind Rolling>
void all_contacts(State& s) {
  auto& sp = s.sp;
  const int* active = sp.active.data();
  for_each_index(s.threads, static_cast<int>(sp.active.size()), [&](int a) {
    const int i = active[a];
    Vec3 f = sp.f_ext[i], t = sp.t_ext[i];
    double power = 0.0;
    own_pairs<Model, Rolling>(s, i, f, t, power);
    wall_pairs<Model, Rolling>(s, i, f, t, power);
    sp.f[i] = f;
    sp.t[i] = t;
    sp.power[i] = power;
  });
}

}  // namespace ricecal::core::detail
