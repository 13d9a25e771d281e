#include "sims/lab/threshing_step.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <limits>
#include <numbers>

namespace ricecal::sims {

std::string BodyStepLimit::describe() const {
  char buf[200];
  std::snprintf(buf, sizeof buf, "%s body %d: %s %.3g s (translation %.3g s, rotation %.3g s)", name(part), body,
                rotation_s < translation_s ? "rotation" : "translation", limit_s, translation_s, rotation_s);
  return buf;
}

std::vector<BodyStepLimit> body_step_limits(const core::Scene& scene, const PlantGeometry& g,
                                            const PlacedGeometry& placed) {
  // The same sums as core::estimate_time_step, keyed by geometry body.
  const auto& spheres = scene.spheres();
  const auto& clumps = scene.clumps();
  const auto& mats = scene.materials();
  std::vector<int> body_of_scene_sphere(spheres.size(), -1);
  for (std::size_t s = 0; s < placed.sphere.size(); ++s)
    if (placed.sphere[s] >= 0) body_of_scene_sphere[placed.sphere[s]] = g.spheres[s].body;
  std::vector<double> k_sum(g.bodies.size(), 0.0), kr_sum(g.bodies.size(), 0.0);
  auto centre_of = [&](core::SphereId s) {
    return spheres[s].clump >= 0 ? clumps[spheres[s].clump].position : spheres[s].position;
  };
  for (const auto& b : scene.bonds()) {
    const auto& si = spheres[b.i];
    const auto& sj = spheres[b.j];
    const double rb = b.parameters.radius_m > 0.0 ? b.parameters.radius_m
                                                  : b.parameters.disk_scale * std::min(si.radius_m, sj.radius_m);
    const double area = std::numbers::pi * rb * rb, inertia = 0.25 * std::numbers::pi * std::pow(rb, 4),
                 polar = 2.0 * inertia;
    const double k = std::max(b.parameters.normal_stiffness_pa_per_m, b.parameters.shear_stiffness_pa_per_m) * area;
    const double kr =
        std::max(b.parameters.normal_stiffness_pa_per_m * inertia, b.parameters.shear_stiffness_pa_per_m * polar);
    const core::Vec3 d = sj.position - si.position;
    const double gap = d.norm() - si.radius_m - sj.radius_m;
    const core::Vec3 centre = si.position + (si.radius_m + 0.5 * gap) * d.normalized();
    for (core::SphereId s : {b.i, b.j}) {
      const int body = body_of_scene_sphere[s];
      if (spheres[s].fixed || body < 0) continue;
      const double arm = (centre - centre_of(s)).norm();
      k_sum[body] += k;
      kr_sum[body] += kr + k * arm * arm;
    }
  }
  std::vector<BodyStepLimit> out;
  for (int body = 0; body < static_cast<int>(g.bodies.size()); ++body) {
    if (k_sum[body] <= 0.0) continue;
    double m, inertia;
    if (placed.clump[body] >= 0) {
      const auto& c = clumps[placed.clump[body]];  // a fixed clump too, as in core's estimate
      m = c.shape.mass_kg;
      inertia = c.shape.principal_inertia.minCoeff();
    } else {
      const auto& s = spheres[placed.sphere[g.bodies[body].first_sphere]];
      m = mats[s.material].density_kg_m3 * 4.0 / 3.0 * std::numbers::pi * std::pow(s.radius_m, 3);
      inertia = 0.4 * m * s.radius_m * s.radius_m;
    }
    BodyStepLimit l;
    l.body = body;
    l.part = g.bodies[body].part;
    l.translation_s = std::sqrt(m / k_sum[body]);
    l.rotation_s = std::sqrt(inertia / kr_sum[body]);
    l.limit_s = std::min(l.translation_s, l.rotation_s);
    out.push_back(l);
  }
  std::sort(out.begin(), out.end(), [](const BodyStepLimit& a, const BodyStepLimit& b) {
    return a.limit_s < b.limit_s || (a.limit_s == b.limit_s && a.body < b.body);
  });
  return out;
}

}  // namespace ricecal::sims
