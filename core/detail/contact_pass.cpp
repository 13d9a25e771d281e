// Contacts: geometry -> pair constants -> force law -> stored result, for
// every candidate sphere pair and sphere-wall pair. Sphere i's own pairs
// (i < j) and walls are summed into i in list order; the j side is stored at
// the pair's reverse slot and summed by j in a fixed order (finish_sphere.hpp:
// here, once all of j's pairs are done, else in body_forces.cpp), so no entry
// is written by two threads. Two paths with the
// same results: pairs four at a time (AVX2 kernel, rolling none or cdt) and
// one at a time (other CPUs, epsd). The rolling model is a template parameter,
// so the pair loop has no virtual calls or per-pair branching on the model.
#include <cmath>

#include "../models/rolling_cdt.hpp"
#include "../models/rolling_epsd.hpp"
#include "finish_sphere.hpp"
#include "parallel.hpp"
#include "state.hpp"
#include "wall_geometry.hpp"

namespace ricecal::core::detail {

namespace {

using models::RollingKind;

template <RollingKind Rolling>
inline void rolling_torque(const State& s, double mu_r, double r_star, const models::HertzMindlinForce& hm,
                           const Vec3& n, const Vec3& w_rel, double inertia_r, Vec3& spring, Vec3& torque_i,
                           double& power) {
  if constexpr (Rolling == RollingKind::cdt) {
    const auto r = models::rolling_cdt(mu_r, r_star, hm.elastic_normal_force, n, w_rel);
    torque_i = r.torque_on_i;
    power += r.dissipated_power;
  } else if constexpr (Rolling == RollingKind::epsd) {
    const auto r = models::rolling_epsd(mu_r, r_star, hm.elastic_normal_force, hm.tangential_stiffness, inertia_r,
                                        s.opt.epsd_viscous_damping, n, w_rel, s.dt, spring);
    torque_i = r.torque_on_i;
    power += r.dissipated_power;
  } else {
    (void)s, (void)mu_r, (void)r_star, (void)hm, (void)n, (void)w_rel, (void)inertia_r, (void)spring, (void)power;
    torque_i.setZero();
  }
}

// The sphere-sphere pairs sphere i owns (i < j, ascending j): force law,
// sums into (f, t, power) in list order, the j side stored for the reduction.
template <RollingKind Rolling>
inline void own_pairs(State& s, int i, Vec3& f_sum, Vec3& t_sum, double& power_sum) {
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
  const models::HertzMindlinPair* hm_row = s.hm_pair.data() + material[i] * s.materials;
  const MaterialPairConstants* table_row = s.pair_table.data() + material[i] * s.materials;
  const double dt = s.dt;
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
    models::HertzMindlinPair hm = hm_row[material[j]];
    hm.r_star = r_star[k];
    hm.m_star = m_star[k];
    Vec3 spring = shear[k];
    const auto c = models::hertz_mindlin(hm, delta, n, v_rel, v_damp, dt, spring);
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
      rolling_torque<Rolling>(s, mu_r, hm.r_star, c, n, wi - w[j], inertia_r,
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

// Where sphere i touches the wall of candidate k, in the world frame; false
// (and the entry's history and stored result cleared if it was touching) if it
// does not. One geometry for both paths.
struct WallContactGeometry {
  double delta = 0.0, lever = 0.0;  // overlap; centre-to-surface distance (the moment arm)
  Vec3 normal, point, wall_velocity;
};
inline bool wall_contact_geometry(State& s, int i, int k, WallContactGeometry& g) {
  const auto& sp = s.sp;
  auto& w = s.wc;
  const WallState& wall = s.walls[w.wall_part[k] / 8];
  const Vec3& origin = wall.origin;
  // a wall that only translates needs no rotation (most walls; the pendulum head rotates)
  const Vec3 x0 =
      wall.rotates ? Vec3(wall.rot.transpose() * (sp.x[i] - origin) + wall.pivot) : Vec3(sp.x[i] - wall.displacement);
  WallTouch touch;
  if (!wall_touch(wall.shape, w.wall_part[k] % 8, x0, sp.r[i], touch)) {
    if (w.touching[k]) {
      w.touching[k] = 0;
      w.shear[k].setZero();
      if (!w.rolling.empty()) w.rolling[k].setZero();
      w.force[k].setZero();
      w.wall_torque[k].setZero();
    }
    return false;
  }
  w.touching[k] = 1;
  g.delta = sp.r[i] - touch.distance;
  g.lever = touch.distance;
  g.normal = wall.rotates ? Vec3(wall.rot * touch.normal) : touch.normal;
  g.point = wall.rotates ? Vec3(wall.rot * (touch.point - wall.pivot) + origin) : Vec3(touch.point + wall.displacement);
  g.wall_velocity = wall.rotates ? Vec3(wall.velocity + wall.omega.cross(g.point - origin)) : wall.velocity;
  return true;
}

// The wall candidates of sphere i, in entry order; the wall side stored for the wall totals.
template <RollingKind Rolling>
void wall_pairs(State& s, int i, Vec3& f_sum, Vec3& t_sum, double& power_sum) {
  auto& sp = s.sp;
  auto& w = s.wc;
  const int nm = s.materials;
  const double dt = s.dt;
  for (int k = w.offsets[i]; k < w.offsets[i + 1]; ++k) {
    WallContactGeometry g;
    if (!wall_contact_geometry(s, i, k, g)) continue;
    const WallState& wall = s.walls[w.wall_part[k] / 8];
    const double delta = g.delta, cr = g.lever;
    const Vec3 &n = g.normal, &cp = g.point, &v_wall = g.wall_velocity;
    const Vec3 v_rel = sp.v[i] - cr * sp.w[i].cross(n) - v_wall;
    const Vec3 v_end = sp.v_end[i] - cr * sp.w_end[i].cross(n) - v_wall;
    models::HertzMindlinPair hm = s.hm_pair[sp.material[i] * nm + wall.material];
    hm.r_star = sp.r[i];
    hm.m_star = sp.contact_mass[i];
    const auto f = models::hertz_mindlin(hm, delta, n, v_rel, v_end, dt, w.shear[k]);
    const Vec3 force = f.normal_force + f.tangential_force;
    double power = f.dissipated_power;
    Vec3 roll = Vec3::Zero();
    if constexpr (Rolling != RollingKind::none) {
      const double mu_r = s.pair_table[sp.material[i] * nm + wall.material].rolling_friction;
      Vec3 dummy;
      rolling_torque<Rolling>(s, mu_r, hm.r_star, f, n, sp.w[i] - wall.omega,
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

// ---- Sphere pairs four at a time (rolling none or cdt) ----
// A block of spheres is handled in three sweeps: (1) the distance test over
// their candidate pairs, collecting the touching ones in list order; (2) the
// contact laws on packs of four touching pairs (lanes.hpp: four independent
// chains of square roots and divisions instead of one), each pair's j side
// and history stored in the pair, its i side in the scratch slot; (3) per
// sphere, the sum in list order, then its walls -- the same order as the
// one-at-a-time path, and a pair's result does not depend on its lane.

// Touching sphere-wall candidates of a block: geometry found one at a time
// (the shapes differ), the law then four at a time like the pairs.
struct WallScratch {
  std::vector<int> entry, sphere, wall, first;     // per slot; per sphere of the block: first slot
  std::vector<double> delta, lever;                // overlap; centre-to-surface distance (the moment arm)
  std::vector<Vec3> normal, point, wall_velocity;  // world frame
  std::vector<Vec3> force, torque;                 // i side per slot
  std::vector<double> power;
};

struct PairScratch {
  std::vector<int> pair, first;     // touching pair entries of the block; per sphere of the block: first slot
  std::vector<int> slot_at;         // per candidate entry of the block: touching pairs before it
  std::vector<Vec3> force, torque;  // i side per slot
  std::vector<double> power;
  WallScratch walls;
};

using models::Pack;
using models::V3;

// Packs built from four lanes in registers (two-lane halves from two scalars):
// writing single lanes through memory would stall on store forwarding.
template <typename Lane>
[[gnu::always_inline]] inline Pack pack_of(Lane&& lane) {
  return Pack(models::Double4{lane(0), lane(1), lane(2), lane(3)});
}
[[gnu::always_inline]] inline V3<Pack> pack_of(const Vec3* __restrict a, const int* idx) {
  return {pack_of([&](int l) { return a[idx[l]].x(); }), pack_of([&](int l) { return a[idx[l]].y(); }),
          pack_of([&](int l) { return a[idx[l]].z(); })};
}
[[gnu::always_inline]] inline Vec3 get(const V3<Pack>& v, int l) { return {v.x.lane(l), v.y.lane(l), v.z.lane(l)}; }

// The laws for the touching pairs in slots [m, m + count), count <= 4; unused lanes repeat slot m.
template <RollingKind Rolling>
[[gnu::always_inline]] inline void four_pairs(State& s, PairScratch& b, int m, int count) {
  const SphereStore& sp = s.sp;
  PairStore& p = s.pairs;
  int K[models::kPackWidth], I[models::kPackWidth], J[models::kPackWidth], M[models::kPackWidth];
  for (int l = 0; l < models::kPackWidth; ++l) {
    const int slot = m + (l < count ? l : 0);
    K[l] = b.pair[slot], I[l] = p.owner[K[l]], J[l] = p.partner[K[l]];
    M[l] = sp.material[I[l]] * s.materials + sp.material[J[l]];
  }
  const models::HertzMindlinPair* __restrict table = s.hm_pair.data();
  const MaterialPairConstants* __restrict rolling_table = s.pair_table.data();
  const double* __restrict radius = sp.r.data();
  models::HertzMindlinPairOf<Pack> hm;
  Pack mu_r;
  if (M[0] == M[1] && M[1] == M[2] && M[2] == M[3]) {  // one pair of materials in all lanes (the usual case): broadcast
    const auto& c = table[M[0]];
    hm.e_star = c.e_star, hm.g_star = c.g_star, hm.beta = c.beta, hm.friction = c.friction;
    hm.damping_ratio_t = c.damping_ratio_t, mu_r = rolling_table[M[0]].rolling_friction;
  } else {
    hm.e_star = pack_of([&](int l) { return table[M[l]].e_star; });
    hm.g_star = pack_of([&](int l) { return table[M[l]].g_star; });
    hm.beta = pack_of([&](int l) { return table[M[l]].beta; });
    hm.friction = pack_of([&](int l) { return table[M[l]].friction; });
    hm.damping_ratio_t = pack_of([&](int l) { return table[M[l]].damping_ratio_t; });
    mu_r = pack_of([&](int l) { return rolling_table[M[l]].rolling_friction; });
  }
  hm.r_star = pack_of([&](int l) { return p.r_star[K[l]]; });
  hm.m_star = pack_of([&](int l) { return p.m_star[K[l]]; });
  const Pack ri = pack_of([&](int l) { return radius[I[l]]; });
  const Pack rj = pack_of([&](int l) { return radius[J[l]]; });
  const V3<Pack> d = pack_of(sp.x.data(), I) - pack_of(sp.x.data(), J);
  const V3<Pack> wi = pack_of(sp.w.data(), I), wj = pack_of(sp.w.data(), J);
  V3<Pack> spring = pack_of(p.shear.data(), K);

  const Pack dist = models::sqrt_of(dot(d, d));
  const V3<Pack> n = (1.0 / dist) * d;  // one division, not three
  const Pack delta = (ri + rj) - dist;
  const Pack cri = ri - 0.5 * delta, crj = rj - 0.5 * delta;
  const V3<Pack> v_rel =
      (pack_of(sp.v.data(), I) - cri * cross(wi, n)) - (pack_of(sp.v.data(), J) + crj * cross(wj, n));
  const V3<Pack> v_damp = (pack_of(sp.v_end.data(), I) - cri * cross(pack_of(sp.w_end.data(), I), n)) -
                          (pack_of(sp.v_end.data(), J) + crj * cross(pack_of(sp.w_end.data(), J), n));
  const auto c = models::hertz_mindlin_law<Pack>(hm, delta, n, v_rel, v_damp, s.dt, spring);
  const V3<Pack> n_x_ft = cross(n, c.tangential_force);
  const V3<Pack> force = c.normal_force + c.tangential_force;
  Pack power = c.dissipated_power;
  V3<Pack> roll{Pack(0.0), Pack(0.0), Pack(0.0)};
  if constexpr (Rolling == RollingKind::cdt) {
    Pack rolling_power;
    roll = models::rolling_cdt_law<Pack>(mu_r, hm.r_star, c.elastic_normal_force, n, wi - wj, rolling_power);
    power = power + rolling_power;
  }
  const V3<Pack> torque_i = (-cri) * n_x_ft + roll;
  const V3<Pack> torque_j = (-crj) * n_x_ft - roll;
  for (int l = 0; l < count; ++l) {
    const int slot = m + l, k = K[l];
    p.shear[k] = get(spring, l);
    const Vec3 f = get(force, l);
    p.force[p.rev_slot[k]] = f;
    p.torque_j[p.rev_slot[k]] = get(torque_j, l);
    p.touching[k] = 1;
    b.force[slot] = f;
    b.torque[slot] = get(torque_i, l);
    b.power[slot] = power.lane(l);
  }
}

// The wall law for touching slots [m, m + count) of the block, count <= 4 (unused lanes repeat slot m).
template <RollingKind Rolling>
[[gnu::always_inline]] inline void four_walls(State& s, WallScratch& ws, int m, int count) {
  const SphereStore& sp = s.sp;
  WallContactStore& wc = s.wc;
  int K[models::kPackWidth], I[models::kPackWidth], W[models::kPackWidth], S[models::kPackWidth], M[models::kPackWidth];
  for (int l = 0; l < models::kPackWidth; ++l) {
    S[l] = m + (l < count ? l : 0);
    K[l] = ws.entry[S[l]], I[l] = ws.sphere[S[l]], W[l] = ws.wall[S[l]];
    M[l] = sp.material[I[l]] * s.materials + s.walls[W[l]].material;
  }
  const models::HertzMindlinPair* __restrict table = s.hm_pair.data();
  const MaterialPairConstants* __restrict rolling_table = s.pair_table.data();
  models::HertzMindlinPairOf<Pack> hm;
  hm.e_star = pack_of([&](int l) { return table[M[l]].e_star; });
  hm.g_star = pack_of([&](int l) { return table[M[l]].g_star; });
  hm.beta = pack_of([&](int l) { return table[M[l]].beta; });
  hm.friction = pack_of([&](int l) { return table[M[l]].friction; });
  hm.damping_ratio_t = pack_of([&](int l) { return table[M[l]].damping_ratio_t; });
  const Pack mu_r = pack_of([&](int l) { return rolling_table[M[l]].rolling_friction; });
  hm.r_star = pack_of([&](int l) { return sp.r[I[l]]; });
  hm.m_star = pack_of([&](int l) { return sp.contact_mass[I[l]]; });
  const Pack delta = pack_of([&](int l) { return ws.delta[S[l]]; });
  const Pack cr = pack_of([&](int l) { return ws.lever[S[l]]; });
  const V3<Pack> n = pack_of(ws.normal.data(), S), cp = pack_of(ws.point.data(), S);
  const V3<Pack> v_wall = pack_of(ws.wall_velocity.data(), S);
  const V3<Pack> wi = pack_of(sp.w.data(), I);
  V3<Pack> spring = pack_of(wc.shear.data(), K);
  const V3<Pack> v_rel = (pack_of(sp.v.data(), I) - cr * cross(wi, n)) - v_wall;
  const V3<Pack> v_damp = (pack_of(sp.v_end.data(), I) - cr * cross(pack_of(sp.w_end.data(), I), n)) - v_wall;
  const auto c = models::hertz_mindlin_law<Pack>(hm, delta, n, v_rel, v_damp, s.dt, spring);
  const V3<Pack> force = c.normal_force + c.tangential_force;
  Pack power = c.dissipated_power;
  V3<Pack> roll{Pack(0.0), Pack(0.0), Pack(0.0)};
  if constexpr (Rolling == RollingKind::cdt) {
    V3<Pack> omega_wall;
    omega_wall.x = pack_of([&](int l) { return s.walls[W[l]].omega.x(); });
    omega_wall.y = pack_of([&](int l) { return s.walls[W[l]].omega.y(); });
    omega_wall.z = pack_of([&](int l) { return s.walls[W[l]].omega.z(); });
    Pack rolling_power;
    roll = models::rolling_cdt_law<Pack>(mu_r, hm.r_star, c.elastic_normal_force, n, wi - omega_wall, rolling_power);
    power = power + rolling_power;
  }
  V3<Pack> ref;
  ref.x = pack_of([&](int l) { return s.walls[W[l]].reference_world.x(); });
  ref.y = pack_of([&](int l) { return s.walls[W[l]].reference_world.y(); });
  ref.z = pack_of([&](int l) { return s.walls[W[l]].reference_world.z(); });
  const V3<Pack> torque_i = (-cr) * cross(n, c.tangential_force) + roll;
  const V3<Pack> wall_torque = cross(cp - ref, -force) - roll;
  for (int l = 0; l < count; ++l) {
    const int slot = m + l, k = K[l];
    wc.shear[k] = get(spring, l);
    wc.force[k] = get(force, l);
    wc.wall_torque[k] = get(wall_torque, l);
    ws.force[slot] = wc.force[k];
    ws.torque[slot] = get(torque_i, l);
    ws.power[slot] = power.lane(l);
  }
}

// The wall candidates of the block's spheres: geometry one at a time (as
// wall_pairs), the touching ones listed for the law.
inline void block_wall_geometry(State& s, const int* active, int a0, int a1, WallScratch& ws) {
  auto& wc = s.wc;
  const int n_entries = wc.offsets[active[a1 - 1] + 1] - wc.offsets[active[a0]];
  for (auto* v : {&ws.entry, &ws.sphere, &ws.wall}) v->resize(n_entries);
  for (auto* v : {&ws.delta, &ws.lever}) v->resize(n_entries);
  for (auto* v : {&ws.normal, &ws.point, &ws.wall_velocity}) v->resize(n_entries);
  ws.first.resize(a1 - a0 + 1);
  int slots = 0;
  for (int a = a0; a < a1; ++a) {
    const int i = active[a];
    ws.first[a - a0] = slots;
    for (int k = wc.offsets[i]; k < wc.offsets[i + 1]; ++k) {
      WallContactGeometry g;
      if (!wall_contact_geometry(s, i, k, g)) continue;
      ws.entry[slots] = k, ws.sphere[slots] = i, ws.wall[slots] = wc.wall_part[k] / 8;
      ws.delta[slots] = g.delta, ws.lever[slots] = g.lever;
      ws.normal[slots] = g.normal, ws.point[slots] = g.point, ws.wall_velocity[slots] = g.wall_velocity;
      ++slots;
    }
  }
  ws.first[a1 - a0] = slots;
  ws.force.resize(slots), ws.torque.resize(slots), ws.power.resize(slots);
}

// Spheres whose reverse partners all lie at or after range_first (in this
// thread's range, so evaluated by now) are finished here (finish_sphere.hpp);
// the others are listed in `unfinished` for apply_body_forces.
template <RollingKind Rolling>
[[gnu::always_inline]] inline void block_contacts(State& s, int a0, int a1, PairScratch& b, int range_first, bool kick,
                                                  std::vector<int>& unfinished) {
  auto& sp = s.sp;
  auto& p = s.pairs;
  const int* __restrict active = sp.active.data();
  const int* __restrict offsets = p.offsets.data();
  // the block's candidates are one run of entries: spheres left out of `active` have none
  const int k0 = offsets[active[a0]], k1 = offsets[active[a1 - 1] + 1];
  b.pair.resize(k1 - k0), b.slot_at.resize(k1 - k0 + 1);
  b.first.resize(a1 - a0 + 1);
  {  // (1) distance test, one flat loop over the run (a loop per sphere would mispredict its
     // exit at every sphere): touching pairs compacted without a branch on the outcome
    const Vec3* __restrict x = sp.x.data();
    const double* __restrict radius = sp.r.data();
    const int* __restrict partner = p.partner.data();
    const int* __restrict pair_owner = p.owner.data();
    unsigned char* __restrict touching = p.touching.data();
    int* __restrict pair = b.pair.data();
    int* __restrict slot_at = b.slot_at.data() - k0;
    int slots = 0;
    for (int k = k0; k < k1; ++k) {
      const int i = pair_owner[k], j = partner[k];
      const double sum = radius[i] + radius[j];
      const int was = touching[k];
      const int now = (x[i] - x[j]).squaredNorm() < sum * sum;
      pair[slots] = k, slot_at[k] = slots;
      slots += now;
      // separated (rare, so a predictable branch -- one comparison: `was && !now`
      // would branch on the unpredictable `now` first): history and stored result cleared
      if (was > now) {
        touching[k] = 0;
        p.shear[k].setZero();
        p.force[p.rev_slot[k]].setZero();
        p.torque_j[p.rev_slot[k]].setZero();
      }
    }
    slot_at[k1] = slots;
    for (int a = a0; a < a1; ++a) b.first[a - a0] = slot_at[offsets[active[a]]];
    b.first[a1 - a0] = slots;
  }
  const int slots = b.first[a1 - a0];
  b.force.resize(slots), b.torque.resize(slots), b.power.resize(slots);
  for (int m = 0; m < slots; m += models::kPackWidth)  // (2) the laws
    four_pairs<Rolling>(s, b, m, std::min(models::kPackWidth, slots - m));
  WallScratch& ws = b.walls;
  block_wall_geometry(s, active, a0, a1, ws);
  for (int m = 0, wall_slots = ws.first[a1 - a0]; m < wall_slots; m += models::kPackWidth)
    four_walls<Rolling>(s, ws, m, std::min(models::kPackWidth, wall_slots - m));
  const int* __restrict first_rev_owner = p.first_rev_owner.data();
  for (int a = a0; a < a1; ++a) {  // (3) per sphere: own pairs in list order, then walls, then finished if it can be
    const int i = active[a];
    Vec3 f = sp.f_ext[i], t = Vec3::Zero();
    double power = 0.0;
    for (int slot = b.first[a - a0]; slot < b.first[a - a0 + 1]; ++slot) {
      f += b.force[slot];
      t += b.torque[slot];
      power += b.power[slot];
    }
    for (int slot = ws.first[a - a0]; slot < ws.first[a - a0 + 1]; ++slot) {
      f += ws.force[slot];
      t += ws.torque[slot];
      power += ws.power[slot];
    }
    if (first_rev_owner[i] >= range_first) {
      finish_sphere(s, i, f, t, power, kick);
    } else {
      sp.f[i] = f;
      sp.t[i] = t;
      sp.power[i] = power;
      unfinished.push_back(i);
    }
  }
}

// The block kernel compiled for AVX2 (everything it calls from lanes.hpp and
// the laws is always_inline, so it is generated here with 4-wide registers;
// no FMA: results equal the one-at-a-time path's). Chosen at run time.
#if defined(__x86_64__) && defined(__GNUC__)
#define RICECAL_PACKED_CONTACTS 1
template <RollingKind Rolling>
__attribute__((target("avx2"))) void block_contacts_avx2(State& s, int a0, int a1, PairScratch& b, int range_first,
                                                         bool kick, std::vector<int>& unfinished) {
  block_contacts<Rolling>(s, a0, a1, b, range_first, kick, unfinished);
}
#endif

bool cpu_has_avx2() {
#ifdef RICECAL_PACKED_CONTACTS
  static const bool has = __builtin_cpu_supports("avx2");
  return has;
#else
  return false;
#endif
}

// Blocks of spheres in order, one contiguous range of blocks per thread (so a
// sphere's lower partners in its own range are done before its block ends).
template <RollingKind Rolling>
void all_contacts_in_packs(State& s, bool kick) {
#ifdef RICECAL_PACKED_CONTACTS
  constexpr int kBlock = 64;  // spheres per block: ~140 touching pairs, scratch stays in L1
  const int* active = s.sp.active.data();
  const int n_active = static_cast<int>(s.sp.active.size());
  const int blocks = (n_active + kBlock - 1) / kBlock;
  const int ranges = s.threads <= 1 || blocks < 2 * s.threads ? 1 : s.threads;
  s.unfinished_by_range.resize(ranges);
  auto range = [&](int r) {
    std::vector<int>& unfinished = s.unfinished_by_range[r];
    unfinished.clear();
    const int c0 = static_cast<int>(static_cast<long>(blocks) * r / ranges);
    const int c1 = static_cast<int>(static_cast<long>(blocks) * (r + 1) / ranges);
    if (c0 == c1) return;
    thread_local PairScratch scratch;
    for (int c = c0; c < c1; ++c)
      block_contacts_avx2<Rolling>(s, c * kBlock, std::min(n_active, (c + 1) * kBlock), scratch, active[c0 * kBlock],
                                   kick, unfinished);
  };
  if (ranges == 1) {
    range(0);
  } else {
#pragma omp parallel for num_threads(ranges) schedule(static, 1)
    for (int r = 0; r < ranges; ++r) range(r);
  }
  s.unfinished.clear();
  for (const auto& u : s.unfinished_by_range) s.unfinished.insert(s.unfinished.end(), u.begin(), u.end());
  s.all_unfinished = false;
#else
  (void)s, (void)kick;
#endif
}

// One pass over the spheres: each sphere's own pairs, then its walls. The
// per-sphere sums start from the user load and are finished in
// apply_body_forces (pairs naming the sphere, then bonds), always in that order.
template <RollingKind Rolling>
void all_contacts(State& s) {
  auto& sp = s.sp;
  const int* active = sp.active.data();
  for_each_index(s.threads, static_cast<int>(sp.active.size()), [&](int a) {
    const int i = active[a];
    Vec3 f = sp.f_ext[i], t = Vec3::Zero();
    double power = 0.0;
    own_pairs<Rolling>(s, i, f, t, power);
    wall_pairs<Rolling>(s, i, f, t, power);
    sp.f[i] = f;
    sp.t[i] = t;
    sp.power[i] = power;
  });
}

}  // namespace

void compute_contacts(State& s, bool kick_free_spheres) {
  const bool packed = s.opt.packed_contacts && cpu_has_avx2();
  s.all_unfinished = true;  // the one-at-a-time path leaves every sphere to apply_body_forces
  switch (s.rolling) {
    case RollingKind::none:
      if (packed)
        all_contacts_in_packs<RollingKind::none>(s, kick_free_spheres);
      else
        all_contacts<RollingKind::none>(s);
      break;
    case RollingKind::cdt:
      if (packed)
        all_contacts_in_packs<RollingKind::cdt>(s, kick_free_spheres);
      else
        all_contacts<RollingKind::cdt>(s);
      break;
    case RollingKind::epsd: all_contacts<RollingKind::epsd>(s); break;
  }
}

double elastic_energy(const State& s) {
  const auto& sp = s.sp;
  const auto& p = s.pairs;
  const int nm = s.materials;
  double e = 0.0;
  for (int i = 0; i < sp.size(); ++i)
    for (int k = p.offsets[i]; k < p.offsets[i + 1]; ++k) {
      if (!p.touching[k]) continue;
      const int j = p.partner[k];
      const double delta = sp.r[i] + sp.r[j] - (sp.x[i] - sp.x[j]).norm();
      if (delta <= 0.0) continue;
      const auto& hm = s.hm_pair[sp.material[i] * nm + sp.material[j]];
      const double r_star = sp.r[i] * sp.r[j] / (sp.r[i] + sp.r[j]);
      e += 8.0 / 15.0 * hm.e_star * std::sqrt(r_star) * std::pow(delta, 2.5) +
           4.0 * hm.g_star * std::sqrt(r_star * delta) * p.shear[k].squaredNorm();
    }
  const auto& w = s.wc;
  for (int i = 0; i < sp.size(); ++i)
    for (int k = w.offsets[i]; k < w.offsets[i + 1]; ++k) {
      if (!w.touching[k]) continue;
      const WallState& wall = s.walls[w.wall_part[k] / 8];
      const Vec3 x0 = wall.rot.transpose() * (sp.x[i] - wall.pivot - wall.displacement) + wall.pivot;
      WallTouch touch;
      if (!wall_touch(wall.shape, w.wall_part[k] % 8, x0, sp.r[i], touch)) continue;
      const double delta = sp.r[i] - touch.distance;
      const auto& hm = s.hm_pair[sp.material[i] * nm + wall.material];
      e += 8.0 / 15.0 * hm.e_star * std::sqrt(sp.r[i]) * std::pow(delta, 2.5) +
           4.0 * hm.g_star * std::sqrt(sp.r[i] * delta) * w.shear[k].squaredNorm();
    }
  const auto& b = s.bonds;
  for (int k = 0; k < b.size(); ++k) {
    if (!b.intact[k]) continue;
    const auto& sec = b.section[k];
    const auto& st = b.state[k];
    e += st.normal_force * st.normal_force / (2.0 * sec.s_n * sec.area) +
         st.shear_force.squaredNorm() / (2.0 * sec.s_t * sec.area) +
         st.twist_moment * st.twist_moment / (2.0 * sec.s_t * sec.polar) +
         st.bending_moment.squaredNorm() / (2.0 * sec.s_n * sec.inertia);
  }
  return e;
}

}  // namespace ricecal::core::detail
