#include "hinged_body.hpp"

#include <cmath>
#include <sstream>

namespace ricecal::core {

std::vector<std::string> HingedBody::validate() const {
  std::vector<std::string> m;
  const std::string who = "hinged body '" + name + "': ";
  auto say = [&](const std::string& what, double v) {
    std::ostringstream s;
    s << who << what << " (got " << v << ")";
    m.push_back(s.str());
  };
  if (!(mass_kg > 0.0) || !std::isfinite(mass_kg)) say("mass_kg must be positive", mass_kg);
  if (!(axis.norm() > 0.0)) say("axis must be non-zero", axis.norm());
  if (moment_of_inertia_kg_m2 < 0.0)
    say("moment_of_inertia_kg_m2 must be >= 0 (0 = point mass)", moment_of_inertia_kg_m2);
  const Vec3 arm = centre_of_mass - hinge_point;
  const Vec3 a = axis.normalized();
  const double d = (arm - arm.dot(a) * a).norm();
  if (moment_of_inertia_kg_m2 == 0.0 && !(d > 0.0))
    say("centre_of_mass lies on the axis; give moment_of_inertia_kg_m2", d);
  for (const auto& shape : shapes)
    if (std::holds_alternative<Plane>(shape))
      m.push_back(who + "an infinite Plane cannot rotate with a body; use a Box");
  return m;
}

}  // namespace ricecal::core
