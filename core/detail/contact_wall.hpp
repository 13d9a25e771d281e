#pragma once
// Where a sphere touches the wall of a sphere-wall candidate, in the world
// frame: one geometry for the one-at-a-time pass (contact_single.hpp) and the
// four-at-a-time kernel (contact_packed.hpp), which lists a block's touching
// candidates first and evaluates the law on them in packs.
#include <vector>

#include "state.hpp"
#include "wall_geometry.hpp"

namespace ricecal::core::detail {

struct WallContactGeometry {
  double delta = 0.0, lever = 0.0;  // overlap; centre-to-surface distance (the moment arm)
  Vec3 normal, point, wall_velocity;
};

// False (and the entry's history and stored result cleared if it was
// touching) if sphere i does not touch the wall of candidate k.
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

// Touching sphere-wall candidates of a block: geometry found one at a time
// (the shapes differ), the law then four at a time like the pairs.
struct WallScratch {
  std::vector<int> entry, sphere, wall, first;     // per slot; per sphere of the block: first slot
  std::vector<double> delta, lever;                // overlap; centre-to-surface distance (the moment arm)
  std::vector<Vec3> normal, point, wall_velocity;  // world frame
  std::vector<Vec3> force, torque;                 // i side per slot
  std::vector<double> power;
};

// The wall candidates of the block's spheres active[a0, a1): geometry one at
// a time, the touching ones listed for the law.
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

}  // namespace ricecal::core::detail
