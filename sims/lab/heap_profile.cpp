#include "sims/lab/heap_profile.hpp"

#include "sims/field_table.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace ricecal::sims {

HeapFit fit_heap(const std::vector<SurfacePoint>& profile, double layer) {
  HeapFit f;
  double zmax = 0;
  for (const auto& p : profile) zmax = std::max(zmax, p.z_m);
  if (zmax <= 1.5 * layer) {  // a bed one layer thick is flat
    f.measurable = true;
    return f;
  }
  f.flank_low_m = layer + 0.1 * (zmax - layer), f.flank_high_m = layer + 0.9 * (zmax - layer);
  const auto mm = [](double x) { return format_number(1e3 * x) + " mm"; };
  const std::string band = "between " + mm(f.flank_low_m) + " and " + mm(f.flank_high_m);
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0, zlo = 1e300, zhi = -1e300;
  for (const auto& p : profile)
    if (p.z_m >= f.flank_low_m && p.z_m <= f.flank_high_m) {
      n += 1, sx += p.r_m, sy += p.z_m, sxx += p.r_m * p.r_m, sxy += p.r_m * p.z_m;
      zlo = std::min(zlo, p.z_m), zhi = std::max(zhi, p.z_m);
    }
  f.flank_points = static_cast<int>(n);
  const double d = n * sxx - sx * sx;
  if (n < 3 || d <= 0) {
    f.reason = std::to_string(f.flank_points) + " surface-profile points " + band +
               " (the heap's flank): the heap stands as a column or a cliff";
    return f;
  }
  if (zhi - zlo < (f.flank_high_m - f.flank_low_m) / 3) {
    f.reason = "the flank's " + std::to_string(f.flank_points) + " points " + band + " lie between " + mm(zlo) +
               " and " + mm(zhi) + ", less than a third of those heights: a plateau ending in a cliff, not a slope";
    return f;
  }
  const double slope = (n * sxy - sx * sy) / d;
  if (!(slope < 0)) {
    f.reason = "the surface " + band + " does not fall away from the container (slope " + format_number(slope) + ")";
    return f;
  }
  f.measurable = true;
  f.angle_deg = std::atan(-slope) * 180 / std::numbers::pi;
  return f;
}

double repose_angle_deg(const std::vector<SurfacePoint>& profile, double layer) {
  const HeapFit f = fit_heap(profile, layer);
  return f.measurable ? f.angle_deg : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace ricecal::sims
