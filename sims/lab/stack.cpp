#include "sims/lab/stack.hpp"

#include "sims/lab/detail/run_setup.hpp"
#include "sims/lab/particle_factory.hpp"
#include "sims/plant/plant_geometry.hpp"
#include "sims/plant/plant_scene.hpp"

#include "core/clump.hpp"
#include "core/output.hpp"
#include "core/simulation.hpp"

#include <algorithm>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>

namespace ricecal::sims {
namespace {}

double repose_angle_deg(const std::vector<SurfacePoint>& profile, double layer) {
  double zmax = 0;
  for (const auto& p : profile) zmax = std::max(zmax, p.z_m);
  if (zmax <= 1.5 * layer) return 0.0;  // a bed one layer thick is flat
  const double lo = layer + 0.1 * (zmax - layer), hi = layer + 0.9 * (zmax - layer);
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (const auto& p : profile)
    if (p.z_m >= lo && p.z_m <= hi) n += 1, sx += p.r_m, sy += p.z_m, sxx += p.r_m * p.r_m, sxy += p.r_m * p.z_m;
  const double d = n * sxx - sx * sx;
  // Too few points on the flank (a cliff: the heap stands as a column) is not a
  // 0 deg heap: report "not measurable" instead of a number.
  if (n < 2 || d <= 0) return std::numeric_limits<double>::quiet_NaN();
  const double slope = (n * sxy - sx * sy) / d;
  return std::atan(std::max(0.0, -slope)) * 180 / std::numbers::pi;
}

nlohmann::json StackResult::responses() const {
  nlohmann::json prof = nlohmann::json::array();
  for (const auto& p : profile) prof.push_back({p.r_m, p.z_m});
  const double ps = wall_time_s > 0 ? static_cast<double>(particles) * static_cast<double>(steps) / wall_time_s : 0.0;
  const double ss = wall_time_s > 0 ? static_cast<double>(spheres) * static_cast<double>(steps) / wall_time_s : 0.0;
  // A NaN angle is written as null, with a warning saying why.
  const bool measurable = std::isfinite(repose_angle_deg);
  nlohmann::json out = {
      {"repose_angle_deg", measurable ? nlohmann::json(repose_angle_deg) : nlohmann::json(nullptr)},
      {"particles", particles},
      {"spheres", spheres},
      {"steps", steps},
      {"time_step_s", time_step_s},
      {"fill_top_m", fill_top_m},
      {"surface_profile_r_z_m", prof},
      // The only fields that vary between identical runs: measured, not computed.
      {"timing", {{"wall_time_s", wall_time_s}, {"particle_steps_per_s", ps}, {"sphere_steps_per_s", ss}}}};
  if (!measurable)
    out["warning"] =
        "repose angle not measurable: fewer than 2 surface-profile points on the heap's flank (the heap stands as a "
        "cliff); lower the friction, widen the container or lift more slowly";
  return out;
}

namespace {

// Particle kinds of a stack test, with their scene template and material.
struct Kind {
  ParticleShape shape;
  core::ClumpTemplate clump;  // unused for a single sphere
  bool sphere = false;
  core::MaterialId material = -1;
  double thickness_m = 0;  // thinnest dimension: the bed layer of the profile fit
  int count = 0;
};

ParticleShape shape_of(const core::ClumpTemplate& t) {
  ParticleShape s;
  for (const auto& c : t.spheres) s.centres.push_back(c.centre), s.radii_m.push_back(c.radius_m);
  return s;
}

std::vector<Kind> particle_kinds(const StackOptions& o, const PlantOptions& plant, const MaterialSet& materials,
                                 const SceneMaterials& mats) {
  std::vector<Kind> kinds;
  const auto& gd = plant.grain.sphere_diameters_m;
  const int grains = o.grains;
  if (grains > 0) {
    Kind g;
    g.count = grains;
    g.material = mats.grain;
    if (o.particle == "sphere") {
      g.sphere = true;
      g.shape.centres = {Eigen::Vector3d::Zero()};
      g.shape.radii_m = {0.5 * o.sphere_diameter_m};
      g.thickness_m = o.sphere_diameter_m;
    } else {
      // The 5-sphere grain of Section 2.4 (plant.grain), as in the plant.
      std::vector<core::ClumpSphere> cs;
      for (std::size_t i = 0; i < gd.size(); ++i)
        cs.push_back({Eigen::Vector3d(0, 0, i * plant.grain.sphere_spacing_m()), 0.5 * gd[i]});
      g.clump = core::make_clump_template(cs, materials.materials.at("grain").density_kg_m3);
      g.shape = shape_of(g.clump);
      g.thickness_m = *std::min_element(gd.begin(), gd.end());
    }
    kinds.push_back(std::move(g));
  }
  if (o.kind != "grain-grain" && o.segments > 0) {
    // A stalk piece as the article models it (rings of spheres, Appendix A),
    // built by the plant's own segment builder and made one rigid body:
    // build_coarse_stalk_segment with rings_per_body = rings has no bonds.
    // Rigid, not bonded: the stack test probes contacts, and a 15 mm piece
    // of the bonded stalk would cut the step to the bond limit (~3e-8 s).
    const StalkOptions& st = plant.stalk(o.stalk);
    const int rings = static_cast<int>(std::lround(o.segment_length_m / st.pitch_m()));
    const PlantGeometry seg =
        build_coarse_stalk_segment(st, rings, rings, BondClass::secondary_stalks, Part::secondary_stalk);
    std::vector<core::ClumpSphere> cs;
    for (const auto& sp : seg.spheres) cs.push_back({sp.centre, sp.radius_m});
    core::MassIntegrationOptions mi;
    mi.cells_per_min_diameter =
        8;  // a 15 mm hollow piece: 40 cells per 0.5 mm sphere would be 7e7 cells; 8 gives mass within ~1 %
    Kind k;
    k.count = o.segments;
    k.material = mats.stalk;
    k.clump = core::make_clump_template(cs, materials.materials.at("stalk").density_kg_m3, mi);
    k.shape = shape_of(k.clump);
    k.thickness_m = st.outer_diameter_m();
    kinds.push_back(std::move(k));
  }
  return kinds;
}

core::Wall block(const std::string& name, const Eigen::Vector3d& centre, const Eigen::Vector3d& half,
                 core::MaterialId m) {
  core::Wall w;
  w.name = name;
  w.shape = core::Box{centre, half, core::Mat3::Identity(), false};
  w.material = m;
  return w;
}

constexpr double kFactoryFraction =
    0.25;  // first guess of the factory column's solid fraction; the column grows where it jams (rods)
constexpr double kWallThickness = 0.003;  // acrylic wall (the article's tube: 3 mm)

}  // namespace

StackResult run_stack(const StackOptions& o, const PlantOptions& plant, const MaterialSet& materials,
                      const RunOptions& run) {
  throw_if_any(o.validate(plant));
  throw_if_any(run.validate());
  const bool tube = o.kind == "grain-grain";
  core::Scene scene;
  const SceneMaterials mats = add_materials(scene, materials, run.density_scale);
  std::vector<Kind> kinds = particle_kinds(o, plant, materials, mats);
  std::vector<ParticleShape> shapes;
  std::vector<int> counts;
  double solid = 0, layer = 1e300;
  for (const auto& k : kinds) {
    shapes.push_back(k.shape), counts.push_back(k.count), layer = std::min(layer, k.thickness_m);
    solid += k.count * (k.sphere ? 4.0 / 3 * std::numbers::pi * std::pow(k.shape.radii_m[0], 3) : k.clump.volume_m3);
  }
  // The container's footprint (inner), then the fill region above its floor or factory.
  FillRegion region;
  const double R = 0.5 * o.tube_diameter_m, L = o.box_length_m, W = o.box_width_m;
  if (tube) {
    region.cylinder_radius_m = R * 0.98;
  } else {
    region.lo = Eigen::Vector3d(-0.5 * L, -0.5 * W, 0);
    region.hi = Eigen::Vector3d(0.5 * L, 0.5 * W, 0);
  }
  std::vector<Placement> placed;
  const std::uint64_t seed = static_cast<std::uint64_t>(run.seed);
  if (o.fill == "factory") {
    region.lo.z() = o.factory_height_m;
    const double area = tube ? std::numbers::pi * region.cylinder_radius_m * region.cylinder_radius_m : L * W;
    double rmax = 0;
    for (const auto& s : shapes) rmax = std::max(rmax, s.bounding_radius_m());
    region.hi.z() = o.factory_height_m + std::max(solid / (kFactoryFraction * area), 2.2 * rmax);
    FactoryOptions fo;
    fo.seed = seed;
    fo.path = "/stack/fill";
    fo.attempts_per_particle = 500;
    fo.grow_m = 2 * rmax;
    placed = factory_fill(shapes, counts, region, fo, &region);
  } else {
    placed = packed_fill(shapes, counts, region, seed, tube, tube ? "/stack/tube_diameter_m" : "/stack/box_length_m");
  }
  double top = 0;
  for (const auto& p : placed) {
    const Kind& k = kinds[static_cast<std::size_t>(p.shape)];
    top = std::max(top, p.position.z() + k.shape.bounding_radius_m());
    if (k.sphere)
      scene.add_sphere(p.position, k.shape.radii_m[0], k.material);
    else
      scene.add_clump(k.clump, p.position, p.orientation, k.material);
  }
  StackResult r;
  r.particles = static_cast<int>(placed.size());
  r.fill_top_m = o.fill == "factory" ? region.hi.z() : top;
  const double container_h = tube ? o.tube_height_m : o.box_height_m;
  if (o.fill == "packed" && top > container_h)
    r.warnings.push_back("the packed fill reaches " + std::to_string(top) + " m, above the container (" +
                         std::to_string(container_h) + " m); it settles before the lift");
  core::Wall floor;
  floor.name = "floor";
  floor.shape = core::Plane{core::Vec3::Zero(), core::Vec3::UnitZ()};
  floor.material = mats.acrylic;
  scene.add_wall(floor);
  // Walls reach above the fill (a hopper over the container), so nothing spills before the lift.
  const double wall_h = std::max(container_h, top + layer);
  const core::WallMotion lift{{{0.0, core::Vec3::Zero()}, {o.lift_start_s, core::Vec3(0, 0, o.lift_speed_m_s)}}};
  if (tube) {
    core::Wall w;
    w.name = "tube";
    w.shape = core::Cylinder{core::Vec3::Zero(), core::Vec3::UnitZ(), wall_h, R, true};
    w.material = mats.acrylic;
    w.motion = lift;
    scene.add_wall(w);
  } else {
    // The box of Section 2.7.2: back and side walls fixed, the end wall at
    // x = +L/2 lifted. Side walls stop at the box's end (the heap spreads
    // "fan-shaped" once it leaves them, Section 3.3).
    const double t = kWallThickness, hz = 0.5 * wall_h;
    scene.add_wall(block("back", {-0.5 * L - 0.5 * t, 0, hz}, {0.5 * t, 0.5 * W + t, hz}, mats.acrylic));
    scene.add_wall(block("side-", {0, -0.5 * W - 0.5 * t, hz}, {0.5 * L + t, 0.5 * t, hz}, mats.acrylic));
    scene.add_wall(block("side+", {0, 0.5 * W + 0.5 * t, hz}, {0.5 * L + t, 0.5 * t, hz}, mats.acrylic));
    core::Wall gate = block("gate", {0.5 * L + 0.5 * t, 0, hz}, {0.5 * t, 0.5 * W, hz}, mats.acrylic);
    gate.motion = lift;
    scene.add_wall(gate);
  }

  core::Simulation sim(std::move(scene), detail::core_options(run));
  r.time_step_s = sim.time_step();
  detail::check_article_step(r.warnings, o.article_time_step_s, sim, run.density_scale);
  const long total = static_cast<long>(std::ceil(o.duration_s / sim.time_step()));
  detail::check_budget(sim, total, run, "use fewer particles or a shorter duration");
  const int frames = run.vtk_frames;
  int frame = 0;
  const auto t0 = std::chrono::steady_clock::now();
  while (sim.step_count() < total) {
    sim.run_steps(frames > 0 ? std::min(std::max(1L, total / frames), total - sim.step_count()) : total);
    if (frames > 0 && !run.vtk_prefix.empty()) core::write_vtk(sim, run.vtk_prefix, frame++);
  }
  r.wall_time_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  r.spheres = sim.sphere_count();
  // Surface profile, as the side-view image: the highest sphere top per bin
  // of one layer's width, over the distance from the tube axis (tube) or from
  // the box's back wall along the run-out direction +x (box).
  std::map<long, double> bins;
  for (int i = 0; i < sim.sphere_count(); ++i) {
    const Eigen::Vector3d x = sim.position(i);
    if (!x.allFinite()) throw Error("sims.run.302", "/run/time_step_s", "the run diverged; use a smaller step");
    const double d = tube ? std::hypot(x.x(), x.y()) : x.x() + 0.5 * L;
    if (d < 0) continue;
    const long b = static_cast<long>(std::floor(d / layer));
    bins[b] = std::max(bins[b], x.z() + sim.radius(i));
  }
  for (const auto& [b, z] : bins) r.profile.push_back({(b + 0.5) * layer, z});
  r.repose_angle_deg = repose_angle_deg(r.profile, layer);
  r.steps = sim.step_count();
  return r;
}

}  // namespace ricecal::sims
