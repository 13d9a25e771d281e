#include "stack_test.hpp"

#include "detail/run_setup.hpp"
#include "plant_geometry.hpp"
#include "plant_scene.hpp"

#include <core/clump.hpp>
#include <core/output.hpp>
#include <core/simulation.hpp>

#include <algorithm>
#include <cmath>
#include <map>
#include <random>

namespace ricecal::sims {
namespace {
constexpr double kPi = 3.14159265358979323846;
}

double repose_angle_deg(const std::vector<SurfacePoint>& profile, double layer) {
  double zmax = 0;
  for (const auto& p : profile) zmax = std::max(zmax, p.z_m);
  if (zmax <= 1.5 * layer) return 0.0;  // a bed one layer thick is flat
  const double lo = layer + 0.1 * (zmax - layer), hi = layer + 0.9 * (zmax - layer);
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (const auto& p : profile)
    if (p.z_m >= lo && p.z_m <= hi) n += 1, sx += p.r_m, sy += p.z_m, sxx += p.r_m * p.r_m, sxy += p.r_m * p.z_m;
  const double d = n * sxx - sx * sx;
  if (n < 2 || d <= 0) return 0.0;
  const double slope = (n * sxy - sx * sy) / d;
  return std::atan(std::max(0.0, -slope)) * 180 / kPi;
}

nlohmann::json StackResult::responses() const {
  nlohmann::json prof = nlohmann::json::array();
  for (const auto& p : profile) prof.push_back({p.r_m, p.z_m});
  return {{"repose_angle_deg", repose_angle_deg}, {"particles", particles}, {"steps", steps}, {"time_step_s", time_step_s}, {"surface_profile_r_z_m", prof}};
}

StackResult run_stack(const StackOptions& o, const PlantOptions& plant, const MaterialSet& materials, const RunOptions& run) {
  throw_if_any(o.validate(plant));
  throw_if_any(run.validate());
  if (o.kind != "grain-grain")
    throw SimsError("sims.run.390", "/stack/kind", "the " + o.kind + " box test is not implemented yet; only grain-grain (the tube) runs");
  if (o.fill != "packed") throw SimsError("sims.run.391", "/stack/fill", "the factory fill is not implemented yet; use \"packed\"");
  const bool spheres = o.particle == "sphere";
  const auto& gd = plant.grain.sphere_diameters_m;
  const double size = spheres ? o.sphere_diameter_m : plant.grain.length_m;  // bounding length of a particle
  const double layer = spheres ? o.sphere_diameter_m : *std::min_element(gd.begin(), gd.end());

  core::Scene scene;
  const SceneMaterials mats = add_materials(scene, materials, run.density_scale);
  // Packed fill: a jittered square lattice inside the tube, layer over layer.
  std::mt19937_64 rng(static_cast<std::uint64_t>(run.seed));
  std::uniform_real_distribution<double> u(-1, 1);
  const double R = 0.5 * o.tube_diameter_m, pitch = 1.1 * size;
  std::vector<Eigen::Vector2d> sites;
  for (double x = -R; x <= R; x += pitch)
    for (double y = -R; y <= R; y += pitch)
      if (std::hypot(x, y) + 0.5 * size <= R * 0.98) sites.emplace_back(x, y);
  if (sites.empty()) throw SimsError("sims.settings.236", "/stack/tube_diameter_m", "the tube is narrower than one particle");
  core::ClumpTemplate grain;
  if (!spheres) {
    std::vector<core::ClumpSphere> cs;
    for (std::size_t i = 0; i < gd.size(); ++i) cs.push_back({Eigen::Vector3d(0, 0, i * plant.grain.sphere_spacing_m()), 0.5 * gd[i]});
    grain = core::make_clump_template(cs, materials.materials.at("grain").density_kg_m3);
  }
  double top = 0;
  for (int k = 0; k < o.grains; ++k) {
    const int level = k / static_cast<int>(sites.size());
    const auto& s = sites[k % sites.size()];
    const Eigen::Vector3d x(s.x() + 0.04 * pitch * u(rng), s.y() + 0.04 * pitch * u(rng), 0.5 * pitch + level * pitch);
    top = std::max(top, x.z() + 0.5 * size);
    if (spheres) {
      scene.add_sphere(x, 0.5 * o.sphere_diameter_m, mats.grain);
    } else {
      const Eigen::Quaterniond q = Eigen::Quaterniond(Eigen::Vector4d(u(rng), u(rng), u(rng), u(rng)).normalized());
      scene.add_clump(grain, x, q, mats.grain);
    }
  }
  StackResult r;
  r.particles = o.grains;
  if (top > o.tube_height_m)
    r.warnings.push_back("the packed fill reaches " + std::to_string(top) + " m, above the tube (" + std::to_string(o.tube_height_m) +
                         " m); it settles before the lift");
  core::Wall floor;
  floor.name = "floor";
  floor.shape = core::Plane{core::Vec3::Zero(), core::Vec3::UnitZ()};
  floor.material = mats.acrylic;
  scene.add_wall(floor);
  core::Wall tube;
  tube.name = "tube";
  tube.shape = core::Cylinder{core::Vec3::Zero(), core::Vec3::UnitZ(), std::max(o.tube_height_m, top + pitch), R, true};
  tube.material = mats.acrylic;
  tube.motion.segments = {{0.0, core::Vec3::Zero()}, {o.lift_start_s, core::Vec3(0, 0, o.lift_speed_m_s)}};
  scene.add_wall(tube);

  core::Simulation sim(std::move(scene), detail::core_options(run));
  r.time_step_s = sim.time_step();
  detail::check_article_step(r.warnings, o.article_time_step_s, sim, run.density_scale);
  const long total = static_cast<long>(std::ceil(o.duration_s / sim.time_step()));
  detail::check_budget(sim, total, run, "use fewer grains or a shorter duration");
  const int frames = run.vtk_frames;
  int frame = 0;
  while (sim.step_count() < total) {
    sim.run_steps(frames > 0 ? std::min(std::max(1L, total / frames), total - sim.step_count()) : total);
    if (frames > 0 && !run.vtk_prefix.empty()) core::write_vtk(sim, run.vtk_prefix, frame++);
  }
  // Surface profile: highest sphere top per radial bin of one layer's width.
  std::map<long, double> bins;
  for (int i = 0; i < sim.sphere_count(); ++i) {
    const Eigen::Vector3d x = sim.position(i);
    if (!x.allFinite()) throw SimsError("sims.run.302", "/run/time_step_s", "the run diverged; use a smaller step");
    const long b = static_cast<long>(std::floor(std::hypot(x.x(), x.y()) / layer));
    bins[b] = std::max(bins[b], x.z() + sim.radius(i));
  }
  for (const auto& [b, z] : bins) r.profile.push_back({(b + 0.5) * layer, z});
  r.repose_angle_deg = repose_angle_deg(r.profile, layer);
  r.steps = sim.step_count();
  return r;
}

}  // namespace ricecal::sims
