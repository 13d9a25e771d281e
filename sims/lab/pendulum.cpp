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

double pendulum_energy_J(double m, double L, double w, double angle, double g) {
  return 0.5 * m * L * L * w * w + m * g * L * (1 - std::cos(angle));
}

}  // namespace ricecal::sims
