#include "time_step.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>
#include <sstream>

#include "scene.hpp"

namespace ricecal::core {

std::string TimeStepEstimate::brief_report() const {
  std::ostringstream s;
  s << "stable time step " << stable_s << " s (limited by " << limited_by << "; Rayleigh " << rayleigh_s
    << " s, contact limit " << contact_limit_s << " s, bond limit " << bond_limit_s << " s)";
  return s.str();
}

TimeStepEstimate estimate_time_step(const Scene& scene, double max_rayleigh_fraction) {
  constexpr double kInf = std::numeric_limits<double>::infinity();
  const double pi = std::numbers::pi;
  TimeStepEstimate e;
  e.rayleigh_s = kInf;
  e.contact_limit_s = kInf;
  e.bond_limit_s = kInf;
  const auto& spheres = scene.spheres();
  const auto& clumps = scene.clumps();
  const auto& mats = scene.materials();
  auto own_mass = [&](const SphereSpec& s) {
    return mats[s.material].density_kg_m3 * 4.0 / 3.0 * pi * std::pow(s.radius_m, 3);
  };
  for (const auto& s : spheres) {
    const Material& m = mats[s.material];
    const double rayleigh =
        pi * s.radius_m * std::sqrt(m.density_kg_m3 / m.shear_modulus_pa()) / (0.1631 * m.poisson_ratio + 0.8766);
    double scale = 1.0;
    if (s.clump >= 0) {  // effective mass of the rigid clump at this sphere's surface
      const auto& c = clumps[s.clump];
      const double arm = (s.position - c.position).norm() + s.radius_m;
      const double m_eff = 1.0 / (1.0 / c.shape.mass_kg + arm * arm / c.shape.principal_inertia.minCoeff());
      scale = std::min(1.0, std::sqrt(m_eff / own_mass(s)));
    }
    e.rayleigh_s = std::min(e.rayleigh_s, rayleigh);
    e.contact_limit_s = std::min(e.contact_limit_s, max_rayleigh_fraction * rayleigh * scale);
  }
  // bonds: sum the stiffnesses acting on each body (free sphere or clump)
  const int bodies = static_cast<int>(spheres.size() + clumps.size());
  std::vector<double> k_sum(bodies, 0.0), kr_sum(bodies, 0.0);
  auto body_of = [&](SphereId s) {
    return spheres[s].clump >= 0 ? static_cast<int>(spheres.size()) + spheres[s].clump : s;
  };
  auto centre_of = [&](SphereId s) {
    return spheres[s].clump >= 0 ? clumps[spheres[s].clump].position : spheres[s].position;
  };
  for (const auto& b : scene.bonds()) {
    const auto& si = spheres[b.i];
    const auto& sj = spheres[b.j];
    const double rb = b.parameters.radius_m > 0.0 ? b.parameters.radius_m
                                                  : b.parameters.disk_scale * std::min(si.radius_m, sj.radius_m);
    const double area = pi * rb * rb, inertia = 0.25 * pi * std::pow(rb, 4), polar = 2.0 * inertia;
    const double k = std::max(b.parameters.normal_stiffness_pa_per_m, b.parameters.shear_stiffness_pa_per_m) * area;
    const double kr =
        std::max(b.parameters.normal_stiffness_pa_per_m * inertia, b.parameters.shear_stiffness_pa_per_m * polar);
    const Vec3 d = sj.position - si.position;
    const double gap = d.norm() - si.radius_m - sj.radius_m;
    const Vec3 centre = si.position + (si.radius_m + 0.5 * gap) * d.normalized();
    for (SphereId s : {b.i, b.j}) {
      if (spheres[s].fixed) continue;
      const double arm = (centre - centre_of(s)).norm();
      k_sum[body_of(s)] += k;
      kr_sum[body_of(s)] += kr + k * arm * arm;
    }
  }
  for (int body = 0; body < bodies; ++body) {
    if (k_sum[body] <= 0.0) continue;
    double m, inertia;
    if (body < static_cast<int>(spheres.size())) {
      m = own_mass(spheres[body]);
      inertia = 0.4 * m * spheres[body].radius_m * spheres[body].radius_m;
    } else {
      const auto& c = clumps[body - spheres.size()];
      m = c.shape.mass_kg;
      inertia = c.shape.principal_inertia.minCoeff();
    }
    e.bond_limit_s = std::min({e.bond_limit_s, std::sqrt(m / k_sum[body]), std::sqrt(inertia / kr_sum[body])});
  }
  e.stable_s = std::min(e.contact_limit_s, e.bond_limit_s);
  e.limited_by = !std::isfinite(e.stable_s)           ? "none"
                 : e.bond_limit_s < e.contact_limit_s ? "bonds (sqrt(m/k))"
                                                      : "contacts (Rayleigh)";
  return e;
}

}  // namespace ricecal::core
