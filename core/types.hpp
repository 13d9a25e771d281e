#pragma once
// Basic vocabulary of core/: vectors, quaternions and the ids of scene objects.
// All quantities are SI (m, kg, s, N, Pa, rad).
#include <Eigen/Core>
#include <Eigen/Geometry>

namespace ricecal::core {

using Vec3 = Eigen::Vector3d;
using Mat3 = Eigen::Matrix3d;
using Quat = Eigen::Quaterniond;  // body-to-world rotation, kept normalised

// Ids are indices in the order objects were added to the Scene (0, 1, 2, ...).
using MaterialId = int;
using SphereId = int;
using ClumpId = int;  // -1: a free sphere that belongs to no clump
using BondId = int;
using WallId = int;
using HingedBodyId = int;

}  // namespace ricecal::core
