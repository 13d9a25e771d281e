#include "wall_geometry.hpp"

#include <algorithm>
#include <cmath>

namespace ricecal::core::detail {

namespace {

bool touch_plane(const Plane& p, const Vec3& x, double reach, WallTouch& t) {
  const double d = (x - p.point).dot(p.normal);
  if (d >= reach || d <= -reach) return false;  // far, or more than a radius behind the plane
  t = {d, p.normal, x - d * p.normal};
  return true;
}

bool touch_cylinder(const Cylinder& c, const Vec3& x, double reach, WallTouch& t) {
  const Vec3 rel = x - c.base;
  const double s = rel.dot(c.axis);
  const Vec3 radial = rel - s * c.axis;
  const double rho = radial.norm();
  if (c.inside) {  // tube: keep spheres inside the lateral surface, ends open
    if (s < 0.0 || s > c.length_m || rho <= 0.0) return false;
    const double d = c.radius_m - rho;
    if (d >= reach) return false;
    const Vec3 out = radial / rho;
    t = {d, -out, c.base + s * c.axis + c.radius_m * out};
    return true;
  }
  const double sc = std::clamp(s, 0.0, c.length_m);
  Vec3 q;
  if (s > 0.0 && s < c.length_m && rho < c.radius_m) {  // centre inside the solid: push out radially
    const Vec3 out = rho > 0.0 ? Vec3(radial / rho) : Vec3(c.axis.unitOrthogonal());
    q = c.base + s * c.axis + c.radius_m * out;
    t = {-(c.radius_m - rho), out, q};
    return true;
  }
  q = c.base + sc * c.axis + (rho > c.radius_m ? Vec3(radial * (c.radius_m / rho)) : radial);
  const Vec3 gap = x - q;
  const double d = gap.norm();
  if (d >= reach || d <= 0.0) return false;
  t = {d, gap / d, q};
  return true;
}

bool touch_box(const Box& b, int part, const Vec3& x, double reach, WallTouch& t) {
  const Vec3 u = b.axes.transpose() * (x - b.centre);
  const Vec3& h = b.half_extents_m;
  if (b.inside) {  // part k: face along axis k/2, side (k%2 ? + : -)
    const int k = part / 2;
    const double side = part % 2 ? 1.0 : -1.0;
    for (int o = 0; o < 3; ++o)
      if (o != k && std::abs(u[o]) > h[o] + reach) return false;
    const double d = h[k] - side * u[k];
    if (d >= reach || d <= -reach) return false;
    Vec3 n_local = Vec3::Zero();
    n_local[k] = -side;
    Vec3 q_local = u;
    q_local[k] = side * h[k];
    t = {d, b.axes * n_local, b.centre + b.axes * q_local};
    return true;
  }
  const Vec3 q_local = u.cwiseMax(-h).cwiseMin(h);
  const Vec3 gap = u - q_local;
  const double d = gap.norm();
  if (d > 0.0) {
    if (d >= reach) return false;
    t = {d, b.axes * (gap / d), b.centre + b.axes * q_local};
    return true;
  }
  // centre inside the block: push out through the nearest face
  int k = 0;
  double best = h[0] - std::abs(u[0]);
  for (int o = 1; o < 3; ++o)
    if (h[o] - std::abs(u[o]) < best) best = h[o] - std::abs(u[o]), k = o;
  Vec3 n_local = Vec3::Zero();
  n_local[k] = u[k] >= 0.0 ? 1.0 : -1.0;
  Vec3 q = u;
  q[k] = n_local[k] * h[k];
  t = {-best, b.axes * n_local, b.centre + b.axes * q};
  return true;
}

}  // namespace

int wall_part_count(const WallShape& shape) {
  if (const auto* b = std::get_if<Box>(&shape)) return b->inside ? 6 : 1;
  return 1;
}

bool wall_touch(const WallShape& shape, int part, const Vec3& x, double reach, WallTouch& touch) {
  if (const auto* p = std::get_if<Plane>(&shape)) return touch_plane(*p, x, reach, touch);
  if (const auto* c = std::get_if<Cylinder>(&shape)) return touch_cylinder(*c, x, reach, touch);
  return touch_box(std::get<Box>(shape), part, x, reach, touch);
}

Vec3 wall_reference_point(const WallShape& shape) {
  if (const auto* p = std::get_if<Plane>(&shape)) return p->point;
  if (const auto* c = std::get_if<Cylinder>(&shape)) return c->base;
  return std::get<Box>(shape).centre;
}

double wall_extent(const WallShape& shape, const Vec3& pivot) {
  if (const auto* c = std::get_if<Cylinder>(&shape))
    return std::max((c->base - pivot).norm(), (c->base + c->length_m * c->axis - pivot).norm()) + c->radius_m;
  if (const auto* b = std::get_if<Box>(&shape)) return (b->centre - pivot).norm() + b->half_extents_m.norm();
  return 1e30;  // planes do not rotate (HingedBody::validate)
}

WallShape normalised(const WallShape& shape) {
  WallShape s = shape;
  if (auto* p = std::get_if<Plane>(&s)) p->normal.normalize();
  if (auto* c = std::get_if<Cylinder>(&s)) c->axis.normalize();
  return s;
}

}  // namespace ricecal::core::detail
