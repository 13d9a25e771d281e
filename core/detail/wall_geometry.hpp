#pragma once
// Where a sphere touches a wall shape (in the shape's own frame, time 0).
#include "../wall.hpp"

namespace ricecal::core::detail {

struct WallTouch {
  double distance = 0.0;        // from the surface to the sphere centre (overlap = radius - distance)
  Vec3 normal = Vec3::UnitZ();  // unit, from the surface toward the sphere centre
  Vec3 point = Vec3::Zero();    // closest surface point
};

// Number of independent contact parts of a shape (6 for a box container, else 1).
int wall_part_count(const WallShape& shape);
// True if the centre x is within `reach` of part `part` of the shape; fills touch.
bool wall_touch(const WallShape& shape, int part, const Vec3& x, double reach, WallTouch& touch);
// The point wall torques are taken about (plane point, cylinder base, box centre).
Vec3 wall_reference_point(const WallShape& shape);
// Largest distance of the shape's points from `pivot` (for the motion bound of rotating walls).
double wall_extent(const WallShape& shape, const Vec3& pivot);
// Unit axes and normals.
WallShape normalised(const WallShape& shape);

}  // namespace ricecal::core::detail
