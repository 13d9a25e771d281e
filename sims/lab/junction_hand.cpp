#include "sims/lab/junction_hand.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ricecal::sims {
namespace {
struct BondCurve {
  double area, sn, st, sigma_c, tau_c, L, c, s;
  // Force against the motion, sigma and tau at travel d (header formulas).
  void at(double d, double& f, double& sigma, double& tau) const {
    const double r = std::sqrt(L * L + 2 * L * c * d + d * d);
    const double fn = sn * area * (r - L);
    const double ft = s > 0 ? st * area * L * s * (std::asinh((d + L * c) / (L * s)) - std::asinh(c / s)) : 0.0;
    f = (fn * (L * c + d) + ft * L * s) / r;
    sigma = fn / area, tau = std::abs(ft) / area;
  }
  bool breaks(double d) const {
    double f, sigma, tau;
    at(d, f, sigma, tau);
    return sigma >= sigma_c || tau >= tau_c;
  }
  bool tension_at(double d) const {
    double f, sigma, tau;
    at(d, f, sigma, tau);
    return sigma / sigma_c >= tau / tau_c;
  }
};
constexpr int kScan = 4000;  // travel points searched for each bond's break, then bisection
}  // namespace

JunctionHand junction_hand(const std::vector<JunctionBondLine>& bonds, const Eigen::Vector3d& u, double max_travel,
                           double lo, double hi) {
  JunctionHand h;
  std::vector<BondCurve> curve;
  std::vector<double> breaks_at;  // travel at which each bond breaks (> max_travel: never)
  for (const JunctionBondLine& l : bonds) {
    const BondParameters& p = l.parameters;
    const double c = std::clamp(u.dot(l.axis), -1.0, 1.0);
    const BondCurve b{std::numbers::pi * p.radius_m * p.radius_m,
                      p.normal_stiffness_pa_per_m,
                      p.shear_stiffness_pa_per_m,
                      p.critical_normal_stress_pa,
                      p.critical_shear_stress_pa,
                      l.length_m,
                      c,
                      std::sqrt(std::max(0.0, 1 - c * c))};
    h.initial_stiffness_N_m += b.area * (b.sn * c * c + b.st * b.s * b.s);
    double a = 0, z = 2 * max_travel;
    for (int i = 1; i <= kScan; ++i)
      if (b.breaks(max_travel * i / kScan)) {
        a = max_travel * (i - 1) / kScan, z = max_travel * i / kScan;
        break;
      }
    if (z <= max_travel)
      for (int it = 0; it < 60; ++it) {
        const double m = 0.5 * (a + z);
        (b.breaks(m) ? z : a) = m;
      }
    curve.push_back(b);
    breaks_at.push_back(z);
  }
  // The junction's force at travel d, the bonds breaking at d still counted.
  const auto force = [&](double d) {
    double sum = 0, f, sigma, tau;
    for (std::size_t k = 0; k < curve.size(); ++k)
      if (breaks_at[k] >= d) curve[k].at(d, f, sigma, tau), sum += f;
    return sum;
  };
  // The peak: just before a bond breaks, or between breaks where the bonds' turn makes the sum fall again (the
  // scan's travels), or at the end of the travel.
  std::vector<double> candidates = breaks_at;
  for (int i = 1; i <= kScan; ++i) candidates.push_back(max_travel * i / kScan);
  for (const double d : candidates) {
    if (d > max_travel) continue;
    const double f = force(d);
    if (f > h.failure_N) h.failure_N = f, h.peak_travel_m = d;
  }
  h.limited_by = "none";
  for (std::size_t k = 0; k < curve.size(); ++k) {
    if (breaks_at[k] <= max_travel) h.last_failure_travel_m = std::max(h.last_failure_travel_m, breaks_at[k]);
    if (breaks_at[k] >= h.peak_travel_m) ++h.bonds_at_peak;
    if (breaks_at[k] == h.peak_travel_m) h.limited_by = curve[k].tension_at(breaks_at[k]) ? "tension" : "shear";
    const BondCurve& b = curve[k];
    h.turn_at_peak_deg = std::max(h.turn_at_peak_deg, std::atan2(b.s * h.peak_travel_m, b.L + b.c * h.peak_travel_m) *
                                                          180 / std::numbers::pi);
  }
  // Stiffness: least-squares slope of the hand curve between lo and hi of the peak, before it.
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (int i = 1; i <= kScan; ++i) {
    const double d = h.peak_travel_m * i / kScan, f = force(d);
    if (f < lo * h.failure_N || f > hi * h.failure_N) continue;
    n += 1, sx += d, sy += f, sxx += d * d, sxy += d * f;
  }
  const double det = n * sxx - sx * sx;
  h.stiffness_N_m = n >= 2 && det > 0 ? (n * sxy - sx * sy) / det : 0;
  return h;
}

}  // namespace ricecal::sims
