#include "bond.hpp"

#include <cmath>
#include <sstream>
#include <string>

namespace ricecal::core {

std::vector<std::string> BondParameters::validate() const {
  std::vector<std::string> m;
  auto positive = [&m](double v, const char* field) {
    if (!(v > 0.0) || !std::isfinite(v)) {
      std::ostringstream s;
      s << field << " = " << v << " must be positive and finite";
      m.push_back(s.str());
    }
  };
  positive(normal_stiffness_pa_per_m, "normal_stiffness_pa_per_m");
  positive(shear_stiffness_pa_per_m, "shear_stiffness_pa_per_m");
  positive(critical_normal_stress_pa, "critical_normal_stress_pa");
  positive(critical_shear_stress_pa, "critical_shear_stress_pa");
  if (!(yield_fraction > 0.0 && yield_fraction <= 1.0))
    m.push_back("yield_fraction = " + std::to_string(yield_fraction) + " must be in (0, 1]");
  if (!(hardening_ratio > 0.0 && hardening_ratio <= 1.0))
    m.push_back("hardening_ratio = " + std::to_string(hardening_ratio) + " must be in (0, 1]");
  if (radius_m > 0.0) {
    if (!std::isfinite(radius_m)) m.push_back("radius_m must be finite");
  } else {
    positive(disk_scale, "disk_scale");
    if (radius_m < 0.0) m.push_back("radius_m must be >= 0 (0 = use disk_scale)");
  }
  return m;
}

}  // namespace ricecal::core
