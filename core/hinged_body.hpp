#pragma once
// A dynamic rigid body on a hinge under gravity (e.g. an impact pendulum):
// one rotational degree of freedom theta about a fixed axis, driven by gravity
// acting at its centre of mass and by the contact torques its walls receive.
//
//   I theta'' = (r_cm(theta) x m g) . axis + sum of contact torques . axis
//
// Its contact surfaces are walls (shapes given at theta = 0) that rotate with it.
#include <string>
#include <vector>

#include "types.hpp"
#include "wall.hpp"

namespace ricecal::core {

struct HingedBody {
  std::string name = "pendulum";
  Vec3 hinge_point = Vec3::Zero();
  Vec3 axis = Vec3::UnitY();               // rotation axis (normalised at setup); theta positive about it
  double mass_kg = 0.3;                    // total mass
  Vec3 centre_of_mass = Vec3(0, 0, -0.3);  // world position at theta = 0
  double moment_of_inertia_kg_m2 = 0.0;    // about the hinge axis; 0 = point mass m |arm|^2
  double initial_angle_rad = 0.0;          // theta at t = 0 (the shapes are given at theta = 0)
  double initial_angular_velocity_rad_s = 0.0;
  double release_time_s = 0.0;         // held at initial_angle until this time
  MaterialId material = 0;             // material of its surfaces
  std::vector<WallShape> shapes = {};  // contact surfaces at theta = 0
  std::vector<std::string> validate() const;
};

}  // namespace ricecal::core
