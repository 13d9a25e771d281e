#pragma once
// The run-wide choices a contact model's pair constants depend on
// (from SimulationOptions; see core/README.md for which match EDEM and LIGGGHTS).
namespace ricecal::core::models {

struct ContactSettings {
  bool total_tangential_limit = true;  // the Coulomb limit caps spring + dashpot (false: the spring alone)
  bool clip_tensile_normal = true;     // the damped normal force is never tensile (LIGGGHTS limitForce on)
  double characteristic_speed = 1.0;   // [m/s] the hooke stiffness is set from it (LIGGGHTS characteristicVelocity)
};

}  // namespace ricecal::core::models
