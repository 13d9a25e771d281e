#include "sims/lab/pendulum.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ricecal::sims {

double free_swing_time_s(double L, double release, double contact, double g) {
  const double k = std::sin(0.5 * release);
  const double psi_c = std::asin(std::clamp(std::sin(0.5 * contact) / k, -1.0, 1.0));
  // Composite Simpson on a smooth integrand (k < 1 for release < 180 deg).
  const int n = 2000;
  const double h = (0.5 * std::numbers::pi - psi_c) / n;
  auto f = [k](double psi) { return 1.0 / std::sqrt(1.0 - k * k * std::sin(psi) * std::sin(psi)); };
  double sum = f(psi_c) + f(0.5 * std::numbers::pi);
  for (int i = 1; i < n; ++i) sum += (i % 2 ? 4.0 : 2.0) * f(psi_c + i * h);
  return std::sqrt(L / g) * sum * h / 3.0;
}

PendulumStart pendulum_start(double L, double release, double reach, double g) {
  PendulumStart s;
  s.angle_rad = std::asin(std::clamp(-reach / L, -1.0, 1.0));
  s.reaches = std::abs(s.angle_rad) < release;
  s.angular_velocity_rad_s = std::sqrt(std::max(0.0, 2 * g * (std::cos(s.angle_rad) - std::cos(release)) / L));
  if (s.reaches) s.free_swing_s = free_swing_time_s(L, release, std::abs(s.angle_rad), g);
  return s;
}

PendulumStart pendulum_start_with_losses(const PendulumStart& lossless, double L, double release, double m,
                                         const SwingLoss& loss, double g) {
  PendulumStart s = lossless;
  s.angular_velocity_rad_s = 0, s.free_swing_s = 0, s.reaches = false;
  const double contact = lossless.angle_rad;  // negative, above -release
  if (!(contact > -release)) return s;
  const double I = m * L * L;
  if (m * g * L * std::sin(release) <= loss(0.0)) return s;  // friction holds it at the release
  // From the release at rest the swing goes toward +theta: the loss then opposes +theta.
  auto accel = [&](double th, double w) { return (-m * g * L * std::sin(th) - loss(w) * (w >= 0 ? 1 : -1)) / I; };
  constexpr double dt = 1e-5;
  double th = -release, w = 0, t = 0;
  for (long k = 0; k < 100000000L; ++k) {
    const double k1t = w, k1w = accel(th, w);
    const double k2t = w + 0.5 * dt * k1w, k2w = accel(th + 0.5 * dt * k1t, k2t);
    const double k3t = w + 0.5 * dt * k2w, k3w = accel(th + 0.5 * dt * k2t, k3t);
    const double k4t = w + dt * k3w, k4w = accel(th + dt * k3t, k4t);
    const double th1 = th + dt / 6 * (k1t + 2 * k2t + 2 * k3t + k4t), w1 = w + dt / 6 * (k1w + 2 * k2w + 2 * k3w + k4w);
    if (!(w1 > 0)) return s;  // stopped before the plants
    if (th1 >= contact) {
      const double f = (contact - th) / (th1 - th);
      s.angular_velocity_rad_s = w + f * (w1 - w);
      s.free_swing_s = t + f * dt;
      s.reaches = true;
      return s;
    }
    th = th1, w = w1, t += dt;
  }
  return s;
}

double pendulum_energy_J(double m, double L, double w, double angle, double g) {
  return 0.5 * m * L * L * w * w + m * g * L * (1 - std::cos(angle));
}

}  // namespace ricecal::sims
