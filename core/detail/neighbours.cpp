// Neighbour search: linked cells with a Verlet skin. The candidate lists are
// rebuilt only when some sphere (or wall) has moved far enough that a pair
// outside the list could touch: 2 max|dx| > skin for sphere pairs,
// max|dx| + max wall motion > skin for walls; and after a bond breaks (its
// pair becomes a contact pair). Spheres of one clump, intact bonded pairs and
// pairs of two fixed spheres are never contact pairs. Contact history is
// carried from the old list to the new one by merging the sorted partner lists.
#include <algorithm>
#include <cmath>
#include <sstream>

#include "parallel.hpp"
#include "state.hpp"
#include "wall_geometry.hpp"

namespace ricecal::core::detail {

namespace {

bool bonded(const State& s, int i, int j) {
  const auto& b = s.bonds;
  if (b.sphere_offsets.empty()) return false;
  for (int k = b.sphere_offsets[i]; k < b.sphere_offsets[i + 1]; ++k) {
    const int bond = b.sphere_entry[k] / 2;
    if (b.intact[bond] && (b.i[bond] == j || b.j[bond] == j)) return true;
  }
  return false;
}

bool excluded(const State& s, int i, int j) {
  const auto& sp = s.sp;
  if (sp.fixed[i] && sp.fixed[j]) return true;
  if (sp.clump[i] >= 0 && sp.clump[i] == sp.clump[j]) return true;
  return bonded(s, i, j);
}

template <typename Visit>
void candidates(const State& s, int i, Visit&& visit) {
  const auto& sp = s.sp;
  const Vec3& xi = sp.x[i];
  const int ci = sp.clump[i];
  s.grid.for_each_near(xi, [&](int j) {
    if (j <= i) return;
    if (ci >= 0 && sp.clump[j] == ci) return;  // a clump-mate (excluded below too): skip its distance test
    const double cut = sp.r[i] + sp.r[j] + s.skin;
    if ((xi - sp.x[j]).squaredNorm() < cut * cut && !excluded(s, i, j)) visit(j);
  });
}

Vec3 to_shape_frame(const WallState& w, const Vec3& x) {
  return w.rot.transpose() * (x - w.pivot - w.displacement) + w.pivot;
}

template <typename Visit>
void wall_candidates(const State& s, int i, Visit&& visit) {
  if (s.sp.fixed[i]) return;
  for (int w = 0; w < static_cast<int>(s.walls.size()); ++w) {
    const auto& wall = s.walls[w];
    const Vec3 x0 = to_shape_frame(wall, s.sp.x[i]);
    WallTouch touch;
    for (int p = 0; p < wall.parts; ++p)
      if (wall_touch(wall.shape, p, x0, s.sp.r[i] + s.skin, touch)) visit(w * 8 + p);
  }
}

// Builds a CSR list per sphere with a count pass and a fill pass (deterministic for any thread count).
template <typename Candidates>
void build_lists(const State& s, Candidates&& cand, std::vector<int>& offsets, std::vector<int>& items) {
  const int n = s.sp.size();
  offsets.assign(n + 1, 0);
  if (s.threads <= 1 || n < kMinParallelRange) {  // one thread: one search per sphere, the same lists as two passes
    items.clear();
    for (int i = 0; i < n; ++i) {
      cand(i, [&items](int j) { items.push_back(j); });
      offsets[i + 1] = static_cast<int>(items.size());
      std::sort(items.begin() + offsets[i], items.end());
    }
    return;
  }
  for_each_index_dynamic(s.threads, n, [&](int i) {
    int c = 0;
    cand(i, [&c](int) { ++c; });
    offsets[i + 1] = c;
  });
  for (int i = 0; i < n; ++i) offsets[i + 1] += offsets[i];
  items.resize(offsets[n]);
  for_each_index_dynamic(s.threads, n, [&](int i) {
    int k = offsets[i];
    cand(i, [&](int j) { items[k++] = j; });
    std::sort(items.begin() + offsets[i], items.begin() + offsets[i + 1]);
  });
}

// Moves history from (old_off, old_items) to (off, items): both sorted per sphere.
template <typename T>
void carry_history(const State& s, const std::vector<int>& old_off, const std::vector<int>& old_items,
                   const std::vector<T>& old_hist, const std::vector<int>& off, const std::vector<int>& items,
                   std::vector<T>& hist, const T& none) {
  const int n = s.sp.size();
  hist.assign(items.size(), none);
  if (old_hist.empty() || old_off.size() != off.size()) return;
  for_each_index(s.threads, n, [&](int i) {
    int a = old_off[i];
    for (int k = off[i]; k < off[i + 1]; ++k) {
      while (a < old_off[i + 1] && old_items[a] < items[k]) ++a;
      if (a < old_off[i + 1] && old_items[a] == items[k]) hist[k] = old_hist[a];
    }
  });
}

// Which spheres the per-step passes visit until the next rebuild (state.hpp):
// all but the clump spheres with nothing to touch, no bond and no load.
// The ones left out get zero force, so the clump sums need not visit them.
void mark_active(State& s) {
  auto& sp = s.sp;
  auto& cl = s.cl;
  const auto& p = s.pairs;
  const auto& w = s.wc;
  const auto& b = s.bonds;
  const int n = sp.size();
  sp.is_active.assign(n, 1);
  sp.active.clear();
  for (int i = 0; i < n; ++i) {
    const int c = sp.clump[i];
    if (c >= 0 && !cl.fixed[c]) {
      const bool has_bond = !b.sphere_offsets.empty() && b.sphere_offsets[i + 1] > b.sphere_offsets[i];
      const bool has_pair = p.offsets[i + 1] > p.offsets[i] || p.rev_offsets[i + 1] > p.rev_offsets[i];
      const bool has_wall = w.offsets[i + 1] > w.offsets[i];
      if (!has_bond && !has_pair && !has_wall && sp.f_ext[i].isZero(0.0) && sp.t_ext[i].isZero(0.0)) {
        sp.is_active[i] = 0;
        sp.f[i].setZero(), sp.t[i].setZero(), sp.power[i] = 0.0;
        continue;
      }
    }
    sp.active.push_back(i);
  }
  cl.live_offsets.assign(cl.size() + 1, 0);
  cl.live_sphere.clear();
  for (int c = 0; c < cl.size(); ++c) {
    for (int k = cl.first[c]; k < cl.first[c] + cl.count[c]; ++k)
      if (sp.is_active[k]) cl.live_sphere.push_back(k);
    cl.live_offsets[c + 1] = static_cast<int>(cl.live_sphere.size());
  }
  cl.x_at_build = cl.x;
  cl.q_at_build = cl.q;
  cl.extent.assign(cl.size(), 0.0);
  for (int c = 0; c < cl.size(); ++c)
    for (int k = cl.first[c]; k < cl.first[c] + cl.count[c]; ++k)
      cl.extent[c] = std::max(cl.extent[c], sp.body_offset[k].norm());
}

// The largest distance any sphere of a moving clump can have moved since the
// rebuild: |dx_c| + |R - R_0| max|offset|, with |R - R_0| = 2 sin(theta/2) for
// the rotation theta between the two orientations (cos(theta/2) = |q . q0|).
double max_clump_sphere_move(const State& s) {
  const auto& cl = s.cl;
  double m = 0.0;
  for (int c = 0; c < cl.size(); ++c) {
    if (cl.fixed[c]) continue;
    const double dot = std::min(1.0, std::abs(cl.q[c].dot(cl.q_at_build[c])));
    m = std::max(m,
                 (cl.x[c] - cl.x_at_build[c]).norm() + 2.0 * std::sqrt(std::max(0.0, 1.0 - dot * dot)) * cl.extent[c]);
  }
  return m;
}

// A sphere outside the domain (or not finite) stops the run before the grid is built over it.
void check_domain(const State& s) {
  const auto& sp = s.sp;
  for (int i = 0; i < sp.size(); ++i) {
    const Vec3& x = sp.x[i];
    if (!x.allFinite()) check_state(s);
    if ((x.array() < s.domain_lo.array()).any() || (x.array() > s.domain_hi.array()).any()) {
      std::ostringstream m;
      m << "sphere " << i << " at (" << x.x() << ", " << x.y() << ", " << x.z() << ") m left the domain ("
        << s.domain_lo.transpose() << ") .. (" << s.domain_hi.transpose() << ") m (domain_margin_m sets it)";
      blow_up(s, m.str());
    }
  }
}

void rebuild(State& s) {
  refresh_clump_spheres(s);
  check_domain(s);
  auto& sp = s.sp;
  const int n = sp.size();
  double r_max = 0.0;
  for (double r : sp.r) r_max = std::max(r_max, r);
  if (!s.grid.build(sp.x, 2.0 * r_max + s.skin))
    blow_up(s, "the neighbour grid over the spheres' bounding box cannot be built (non-finite extent)");

  // sphere pairs
  auto& p = s.pairs;
  std::vector<int> off, items;
  build_lists(
      s, [&s](int i, auto&& visit) { candidates(s, i, visit); }, off, items);
  // history and the touching flags: a pair that separates in this step is then
  // seen to separate (and its history cleared), as without a rebuild
  std::vector<Vec3> shear, rolling;
  std::vector<unsigned char> touching;
  const Vec3 zero = Vec3::Zero();
  carry_history(s, p.offsets, p.partner, p.shear, off, items, shear, zero);
  if (s.rolling == models::RollingKind::epsd)
    carry_history(s, p.offsets, p.partner, p.rolling, off, items, rolling, zero);
  carry_history(s, p.offsets, p.partner, p.touching, off, items, touching, static_cast<unsigned char>(0));
  p.offsets = std::move(off);
  p.partner = std::move(items);
  p.shear = std::move(shear);
  p.rolling = std::move(rolling);
  const std::size_t m = p.partner.size();
  p.force.assign(m, Vec3::Zero());
  p.torque_j.assign(m, Vec3::Zero());
  p.touching = std::move(touching);
  // radius and mass parts of the pair constants: fixed while the list lives
  p.r_star.resize(m);
  p.m_star.resize(m);
  p.owner.resize(m);
  for_each_index(s.threads, n, [&](int i) {
    for (int k = p.offsets[i]; k < p.offsets[i + 1]; ++k) {
      const int j = p.partner[k];
      p.owner[k] = i;
      p.r_star[k] = sp.r[i] * sp.r[j] / (sp.r[i] + sp.r[j]);
      p.m_star[k] = reduced(sp.contact_mass[i], sp.contact_mass[j]);
    }
  });
  // reverse list: for each j the entries naming it, ascending
  p.rev_offsets.assign(n + 1, 0);
  for (int j : p.partner) ++p.rev_offsets[j + 1];
  for (int i = 0; i < n; ++i) p.rev_offsets[i + 1] += p.rev_offsets[i];
  // each entry's slot among the entries naming its j (ascending k within a j)
  std::vector<int> fill(p.rev_offsets.begin(), p.rev_offsets.end() - 1);
  p.rev_slot.resize(m);
  p.first_rev_owner.assign(n, INT_MAX);
  for (int i = 0; i < n; ++i)
    for (int k = p.offsets[i]; k < p.offsets[i + 1]; ++k) {
      const int j = p.partner[k];
      p.rev_slot[k] = fill[j]++;
      p.first_rev_owner[j] = std::min(p.first_rev_owner[j], i);
    }

  // sphere-wall pairs
  auto& w = s.wc;
  std::vector<int> woff, witems;
  build_lists(
      s, [&s](int i, auto&& visit) { wall_candidates(s, i, visit); }, woff, witems);
  std::vector<Vec3> wshear, wrolling;
  std::vector<unsigned char> wtouching;
  carry_history(s, w.offsets, w.wall_part, w.shear, woff, witems, wshear, zero);
  if (s.rolling == models::RollingKind::epsd)
    carry_history(s, w.offsets, w.wall_part, w.rolling, woff, witems, wrolling, zero);
  carry_history(s, w.offsets, w.wall_part, w.touching, woff, witems, wtouching, static_cast<unsigned char>(0));
  w.offsets = std::move(woff);
  w.wall_part = std::move(witems);
  w.shear = std::move(wshear);
  w.rolling = std::move(wrolling);
  const std::size_t mw = w.wall_part.size();
  w.force.assign(mw, Vec3::Zero());
  w.wall_torque.assign(mw, Vec3::Zero());
  w.touching = std::move(wtouching);

  sp.x_at_build = sp.x;
  mark_active(s);
  for (auto& wall : s.walls) {
    wall.displacement_at_build = wall.displacement;
    wall.angle_at_build = wall.owner >= 0 ? s.hinged[wall.owner].theta : 0.0;
  }
  s.rebuild_needed = false;
  ++s.rebuilds;
}

}  // namespace

void update_neighbours(State& s, bool force) {
  const auto& sp = s.sp;
  const int n = sp.size();
  if (n == 0 && !s.pairs.offsets.empty() && !force) return;  // nothing can touch anything
  double max_move2 = 0.0;
  double clump_move = 0.0;
  if (!force && !s.rebuild_needed && static_cast<int>(sp.x_at_build.size()) == n) {
    max_move2 = s.max_sphere_move2;  // found by the drift (integrate_first_half); positions change nowhere else
    if (s.cl.size() > 0) clump_move = max_clump_sphere_move(s);
  } else {
    force = true;
  }
  if (!std::isfinite(max_move2) || !std::isfinite(clump_move)) check_state(s);  // names the body, then stops
  const double max_move = std::max(std::sqrt(max_move2), clump_move);
  double wall_move = 0.0;
  for (const auto& w : s.walls) {
    double d = (w.displacement - w.displacement_at_build).norm();
    if (w.owner >= 0) d += w.extent * std::abs(s.hinged[w.owner].theta - w.angle_at_build);
    wall_move = std::max(wall_move, d);
  }
  if (force || 2.0 * max_move > s.skin || max_move + wall_move > s.skin) rebuild(s);
}

}  // namespace ricecal::core::detail
