#pragma once
// Sphere pairs four at a time (rolling none or cdt), for any contact model
// whose law is written over the number type (models/lanes.hpp). A block of
// spheres is handled in three sweeps: (1) the distance test over their
// candidate pairs, collecting the touching ones in list order; (2) the
// contact laws on packs of four touching pairs (four independent chains of
// square roots and divisions instead of one), each pair's j side and history
// stored in the pair, its i side in the scratch slot, then the block's
// touching walls (geometry: contact_wall.hpp) in packs of four; (3) per
// sphere, the sum in list order, then its walls -- the same order as the
// one-at-a-time path (contact_single.hpp), and a pair's result does not
// depend on its lane.
#include <algorithm>
#include <cmath>

#include "../models/contact_law.hpp"
#include "../models/rolling_cdt.hpp"
#include "contact_wall.hpp"
#include "finish_sphere.hpp"
#include "state.hpp"

namespace ricecal::core::detail {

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
template <class Model, models::RollingKind Rolling>
[[gnu::always_inline]] inline void four_pairs(State& s, PairScratch& b, int m, int count) {
  const SphereStore& sp = s.sp;
  PairStore& p = s.pairs;
  int K[models::kPackWidth], I[models::kPackWidth], J[models::kPackWidth], M[models::kPackWidth];
  for (int l = 0; l < models::kPackWidth; ++l) {
    const int slot = m + (l < count ? l : 0);
    K[l] = b.pair[slot], I[l] = p.owner[K[l]], J[l] = p.partner[K[l]];
    M[l] = sp.material[I[l]] * s.materials + sp.material[J[l]];
  }
  const models::PairConstants* __restrict table = s.contact_pair.data();
  const MaterialPairConstants* __restrict rolling_table = s.pair_table.data();
  const double* __restrict radius = sp.r.data();
  models::PairConstantsOf<Pack> hm;
  Pack mu_r;
  if (M[0] == M[1] && M[1] == M[2] && M[2] == M[3]) {  // one pair of materials in all lanes (the usual case): broadcast
    const auto& c = table[M[0]];
    for (int q = 0; q < Model::kCount; ++q) hm.c[q] = c.c[q];
    mu_r = rolling_table[M[0]].rolling_friction;
  } else {
    for (int q = 0; q < Model::kCount; ++q) hm.c[q] = pack_of([&](int l) { return table[M[l]].c[q]; });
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
  const auto c = Model::template law<Pack>(hm, delta, n, v_rel, v_damp, s.dt, s.inv_dt, spring);
  const V3<Pack> n_x_ft = cross(n, c.tangential_force);
  const V3<Pack> force = c.normal_force + c.tangential_force;
  Pack power = c.dissipated_power;
  V3<Pack> roll{Pack(0.0), Pack(0.0), Pack(0.0)};
  if constexpr (Rolling == models::RollingKind::cdt) {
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
template <class Model, models::RollingKind Rolling>
[[gnu::always_inline]] inline void four_walls(State& s, WallScratch& ws, int m, int count) {
  const SphereStore& sp = s.sp;
  WallContactStore& wc = s.wc;
  int K[models::kPackWidth], I[models::kPackWidth], W[models::kPackWidth], S[models::kPackWidth], M[models::kPackWidth];
  for (int l = 0; l < models::kPackWidth; ++l) {
    S[l] = m + (l < count ? l : 0);
    K[l] = ws.entry[S[l]], I[l] = ws.sphere[S[l]], W[l] = ws.wall[S[l]];
    M[l] = sp.material[I[l]] * s.materials + s.walls[W[l]].material;
  }
  const models::PairConstants* __restrict table = s.contact_pair.data();
  const MaterialPairConstants* __restrict rolling_table = s.pair_table.data();
  models::PairConstantsOf<Pack> hm;
  for (int q = 0; q < Model::kCount; ++q) hm.c[q] = pack_of([&](int l) { return table[M[l]].c[q]; });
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
  const auto c = Model::template law<Pack>(hm, delta, n, v_rel, v_damp, s.dt, s.inv_dt, spring);
  const V3<Pack> force = c.normal_force + c.tangential_force;
  Pack power = c.dissipated_power;
  V3<Pack> roll{Pack(0.0), Pack(0.0), Pack(0.0)};
  if constexpr (Rolling == models::RollingKind::cdt) {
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

// Spheres whose reverse partners all lie at or after range_first (in this
// thread's range, so evaluated by now) are finished here (finish_sphere.hpp);
// the others are listed in `unfinished` for apply_body_forces.
template <class Model, models::RollingKind Rolling>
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
    four_pairs<Model, Rolling>(s, b, m, std::min(models::kPackWidth, slots - m));
  WallScratch& ws = b.walls;
  block_wall_geometry(s, active, a0, a1, ws);
  for (int m = 0, wall_slots = ws.first[a1 - a0]; m < wall_slots; m += models::kPackWidth)
    four_walls<Model, Rolling>(s, ws, m, std::min(models::kPackWidth, wall_slots - m));
  const int* __restrict first_rev_owner = p.first_rev_owner.data();
  for (int a = a0; a < a1; ++a) {  // (3) per sphere: own pairs in list order, then walls, then finished if it can be
    const int i = active[a];
    Vec3 f = sp.f_ext[i], t = sp.t_ext[i];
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
template <class Model, models::RollingKind Rolling>
__attribute__((target("avx2"))) void block_contacts_avx2(State& s, int a0, int a1, PairScratch& b, int range_first,
                                                         bool kick, std::vector<int>& unfinished) {
  block_contacts<Model, Rolling>(s, a0, a1, b, range_first, kick, unfinished);
}
#endif

// Blocks of spheres in order, one contiguous range of blocks per thread (so a
// sphere's lower partners in its own range are done before its block ends).
template <class Model, models::RollingKind Rolling>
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
      block_contacts_avx2<Model, Rolling>(s, c * kBlock, std::min(n_active, (c + 1) * kBlock), scratch,
                                          active[c0 * kBlock], kick, unfinished);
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

}  // namespace ricecal::core::detail
