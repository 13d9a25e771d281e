#pragma once
// The pendulum of the impact test (Section 2.6.1) before it touches the
// plants: a point mass on a massless arm released at rest, no drag or pivot
// friction (as the article assumes). Its swing to just before contact is
// exact, so the simulation starts there. With a torque that opposes the swing
// (the effects pivot_friction and air_drag) the swing is integrated instead.
#include <functional>

namespace ricecal::sims {

// Time a point-mass pendulum of arm L released at rest at -release_rad takes
// to swing to -contact_rad (0 <= contact_rad < release_rad), without drag:
//   t = sqrt(L / g) * integral_{psi_c}^{pi/2} dpsi / sqrt(1 - k^2 sin^2 psi),
// k = sin(release / 2), sin(psi_c) = sin(contact / 2) / k (the substitution
// sin(theta / 2) = k sin(psi) of the exact pendulum; K(k) for contact = 0).
double free_swing_time_s(double arm_length_m, double release_rad, double contact_rad, double g = 9.81);

// Where the simulation starts: the head `reach_m` (horizontal distance from
// the vertical below the hinge to the head's centre at contact, on the
// approach side) away, with the angular velocity of energy conservation,
//   omega = sqrt(2 g (cos theta_c - cos theta_0) / L).
struct PendulumStart {
  double angle_rad = 0;  // negative: on the approach side
  double angular_velocity_rad_s = 0;
  double free_swing_s = 0;  // release to this start
  bool reaches = false;     // false: released too low to reach the plants
};
PendulumStart pendulum_start(double arm_length_m, double release_rad, double reach_m, double g = 9.81);

// The same swing to the same contact angle with a torque loss(omega) >= 0
// opposing the motion (N m):
//   m L^2 theta'' = -m g L sin(theta) - loss(theta') sgn(theta'),
// integrated from the release at rest by classical Runge-Kutta (step 1e-5 s,
// the crossing of the contact angle interpolated); reaches = false if the
// pendulum stops first (or static friction holds it at the release).
using SwingLoss = std::function<double(double angular_velocity_rad_s)>;
PendulumStart pendulum_start_with_losses(const PendulumStart& lossless, double arm_length_m, double release_rad,
                                         double mass_kg, const SwingLoss& loss, double g = 9.81);

// Mechanical energy of the point-mass pendulum, 1/2 m L^2 w^2 + m g L (1 - cos theta).
double pendulum_energy_J(double mass_kg, double arm_length_m, double angular_velocity_rad_s, double angle_rad,
                         double g = 9.81);

}  // namespace ricecal::sims
