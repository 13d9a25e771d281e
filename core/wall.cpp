#include "wall.hpp"

#include <algorithm>

namespace ricecal::core {

Vec3 WallMotion::velocity_at(double t) const {
  Vec3 v = Vec3::Zero();
  for (const auto& seg : segments)
    if (t >= seg.start_time_s) v = seg.velocity_m_s;
  return v;
}

Vec3 WallMotion::displacement_at(double t) const {
  Vec3 d = Vec3::Zero();
  for (std::size_t k = 0; k < segments.size(); ++k) {
    const double t0 = segments[k].start_time_s;
    if (t <= t0) break;
    const double t1 = k + 1 < segments.size() ? std::min(t, segments[k + 1].start_time_s) : t;
    d += segments[k].velocity_m_s * (t1 - t0);
  }
  return d;
}

}  // namespace ricecal::core
