// What the contact passes share that is not a template: the CPU check, the
// dispatch through the chosen model's registry row, and the elastic energy
// of contacts and bonds from the stored state (each model's own formula).
#include <cmath>

#include "state.hpp"
#include "wall_geometry.hpp"

namespace ricecal::core::detail {

bool cpu_has_avx2() {
#if defined(__x86_64__) && defined(__GNUC__)
  static const bool has = __builtin_cpu_supports("avx2");
  return has;
#else
  return false;
#endif
}

void compute_contacts(State& s, bool kick_free_spheres) { s.contact_ops->kernel(s, kick_free_spheres); }

double elastic_energy(const State& s) {
  const auto& sp = s.sp;
  const auto& p = s.pairs;
  const int nm = s.materials;
  const auto energy = s.contact_ops->elastic_energy;
  double e = 0.0;
  for (int i = 0; i < sp.size(); ++i)
    for (int k = p.offsets[i]; k < p.offsets[i + 1]; ++k) {
      if (!p.touching[k]) continue;
      const int j = p.partner[k];
      const double delta = sp.r[i] + sp.r[j] - (sp.x[i] - sp.x[j]).norm();
      if (delta <= 0.0) continue;
      models::PairConstants pc = s.contact_pair[sp.material[i] * nm + sp.material[j]];
      pc.r_star = p.r_star[k];
      pc.m_star = p.m_star[k];
      e += energy(pc, delta, p.shear[k].squaredNorm());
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
      models::PairConstants pc = s.contact_pair[sp.material[i] * nm + wall.material];
      pc.r_star = sp.r[i];
      pc.m_star = sp.contact_mass[i];
      e += energy(pc, delta, w.shear[k].squaredNorm());
    }
  const auto& b = s.bonds;
  for (int k = 0; k < b.size(); ++k)
    if (b.intact[k]) e += s.bond_ops->elastic_energy(b.section[k], b.state[k]);
  return e;
}

}  // namespace ricecal::core::detail
