#pragma once
// Walls: planes, finite cylinders and boxes, kinematic (prescribed motion)
// or carried by a hinged body (see hinged_body.hpp).
//
// Shapes are given in world coordinates at time 0. A kinematic wall moves by
// translation only, with a piecewise-constant velocity schedule (a probe that
// descends then retracts; a tube or box wall that lifts).
#include <string>
#include <variant>
#include <vector>

#include "types.hpp"

namespace ricecal::core {

// An infinite plane; spheres live on the side the normal points to.
struct Plane {
  Vec3 point = Vec3::Zero();
  Vec3 normal = Vec3::UnitZ();  // normalised at setup
};

// A finite solid cylinder (probe, support): axis from `base` along `axis` for
// `length`. With inside = true it is a tube instead: spheres are kept inside
// the lateral surface (the two ends are open).
struct Cylinder {
  Vec3 base = Vec3::Zero();
  Vec3 axis = Vec3::UnitY();  // normalised at setup
  double length_m = 0.01;
  double radius_m = 0.001;
  bool inside = false;
};

// A box with edges along the columns of `axes` (a rotation matrix).
// inside = false: a solid block (spheres outside); inside = true: a closed
// container (spheres inside, all six faces act).
struct Box {
  Vec3 centre = Vec3::Zero();
  Vec3 half_extents_m = Vec3::Constant(0.01);
  Mat3 axes = Mat3::Identity();
  bool inside = false;
};

using WallShape = std::variant<Plane, Cylinder, Box>;

// Velocity schedule: from start_time_s on, the wall moves at velocity_m_s,
// until the next segment starts. Before the first segment it rests.
struct VelocitySegment {
  double start_time_s = 0.0;
  Vec3 velocity_m_s = Vec3::Zero();
};
struct WallMotion {
  std::vector<VelocitySegment> segments = {};  // sorted by start_time_s
  Vec3 velocity_at(double t) const;
  Vec3 displacement_at(double t) const;  // integral of velocity_at from 0 to t
};

struct Wall {
  std::string name = "wall";
  WallShape shape = Plane{};
  MaterialId material = 0;
  WallMotion motion = {};  // ignored for walls of a hinged body
};

}  // namespace ricecal::core
