#include "material.hpp"

#include <cmath>
#include <sstream>

namespace ricecal::core {

namespace {
std::string num(double x) {
  std::ostringstream s;
  s << x;
  return s.str();
}
}  // namespace

std::vector<std::string> Material::validate() const {
  std::vector<std::string> m;
  const std::string who = "material '" + name + "': ";
  if (!(youngs_modulus_pa > 0.0) || !std::isfinite(youngs_modulus_pa))
    m.push_back(who + "youngs_modulus_pa = " + num(youngs_modulus_pa) + " must be positive and finite");
  if (!(poisson_ratio > -1.0 && poisson_ratio < 0.5))
    m.push_back(who + "poisson_ratio = " + num(poisson_ratio) + " must be in (-1, 0.5)");
  if (!(density_kg_m3 > 0.0) || !std::isfinite(density_kg_m3))
    m.push_back(who + "density_kg_m3 = " + num(density_kg_m3) + " must be positive and finite");
  return m;
}

std::vector<std::string> PairProperties::validate() const {
  std::vector<std::string> m;
  if (!(restitution > 0.0 && restitution <= 1.0))
    m.push_back("restitution = " + num(restitution) + " must be in (0, 1]");
  if (!(friction >= 0.0) || !std::isfinite(friction)) m.push_back("friction = " + num(friction) + " must be >= 0");
  if (!(rolling_friction >= 0.0) || !std::isfinite(rolling_friction))
    m.push_back("rolling_friction = " + num(rolling_friction) + " must be >= 0");
  return m;
}

}  // namespace ricecal::core
