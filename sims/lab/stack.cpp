#include "sims/lab/stack.hpp"

#include "sims/article_data.hpp"
#include "sims/field_table.hpp"
#include "sims/lab/detail/run_setup.hpp"
#include "sims/lab/lab_settings.hpp"
#include "sims/lab/particle_factory.hpp"
#include "sims/plant/plant_geometry.hpp"
#include "sims/plant/plant_scene.hpp"
#include "sims/plant/stalk_names.hpp"

#include "core/clump.hpp"
#include "core/output.hpp"
#include "core/simulation.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <limits>
#include <map>
#include <numbers>

namespace ricecal::sims {
namespace {
// The article's tube (30 x 100 mm, 2000 grains) and box (80 x 30 x 60 mm, 200
// pieces + 1000 grains); the bounds keep a fill and a 5 s run affordable.
const std::array<Field<StackOptions>, 19> kStackFields{{
    {"kind", &StackOptions::kind, "", one_of("grain-grain|stalk-stalk|grain-stalk"), "the stack test"},
    {"tube_diameter_m", &StackOptions::tube_diameter_m, "m", closed(0, 1), "grain-grain: tube inner diameter"},
    {"tube_height_m", &StackOptions::tube_height_m, "m", closed(0, 2), "grain-grain: tube height"},
    {"box_length_m", &StackOptions::box_length_m, "m", closed(0, 2), "box: inner length (the lifted wall's direction)"},
    {"box_width_m", &StackOptions::box_width_m, "m", closed(0, 2), "box: inner width"},
    {"box_height_m", &StackOptions::box_height_m, "m", closed(0, 2), "box: inner height"},
    {"grains", &StackOptions::grains, "", closed(0, 1000000), "grains to fill in"},
    {"particle", &StackOptions::particle, "", one_of("grain|sphere"), "the grains: 5-sphere clumps or single spheres"},
    {"sphere_diameter_m", &StackOptions::sphere_diameter_m, "m", above(0, 0.1), "particle sphere: diameter"},
    {"segments", &StackOptions::segments, "", closed(0, 100000), "stalk pieces to fill in (box tests)"},
    {"segment_length_m", &StackOptions::segment_length_m, "m", closed(0, 0.5), "stalk piece length"},
    {"stalk", &StackOptions::stalk, "", any_text(),
     "stalk of the pieces (box tests): primary_stalk | secondary_stalk | tertiary_stalk"},
    {"lift_speed_m_s", &StackOptions::lift_speed_m_s, "m/s", above(0, 10), "tube or wall lifting speed"},
    {"fill", &StackOptions::fill, "", one_of("packed|factory"),
     "lattice start (settled) or seeded random insertion above factory_height_m, all at t = 0"},
    {"factory_height_m", &StackOptions::factory_height_m, "m", closed(0, 2), "factory release height"},
    {"factory_rate_per_s", &StackOptions::factory_rate_per_s, "1/s", closed(0, 1e7),
     "the article's factory rate; recorded, not reproduced"},
    {"lift_start_s", &StackOptions::lift_start_s, "s", closed(0, 100), "lifting starts at"},
    {"duration_s", &StackOptions::duration_s, "s", above(0, 100), "total simulated time"},
    {"article_time_step_s", &StackOptions::article_time_step_s, "s", closed(0, 1e-3), "the article's time step"},
}};

// A setting the kind needs positive (its range allows 0 for the kinds that do not use it).
void require_positive(std::vector<Problem>& out, const std::string& path, double v, const char* why) {
  if (!(v > 0)) out.push_back({"sims.settings.111", path, format_number(v) + " must be greater than 0 " + why});
}
void require_count(std::vector<Problem>& out, const std::string& path, int v, int lo, const char* what) {
  if (v < lo)
    out.push_back({"sims.settings.114", path,
                   std::string(what) + " " + std::to_string(v) + " must be at least " + std::to_string(lo)});
}
}  // namespace

StackOptions StackOptions::article(const std::string& kind) {
  const char* key = kind == "grain-grain"   ? "stack_grain_grain"
                    : kind == "stalk-stalk" ? "stack_stalk_stalk"
                    : kind == "grain-stalk" ? "stack_grain_stalk"
                                            : nullptr;
  if (!key)
    throw Error("sims.settings.230", "/stack/kind",
                "'" + kind + "' is not a stack test; use grain-grain, stalk-stalk or grain-stalk");
  StackOptions base;
  base.kind = kind;
  return stack_options_from_json(article_data().at("tests").at(key), "/stack", base);
}

std::vector<Problem> StackOptions::validate(const PlantOptions& plant, const std::string& path) const {
  std::vector<Problem> out = validate_fields<StackOptions>(*this, path, kStackFields);
  if (!out.empty()) return out;
  if (kind == "grain-grain") {
    require_positive(out, path + "/tube_diameter_m", tube_diameter_m, "for the tube test");
    require_positive(out, path + "/tube_height_m", tube_height_m, "for the tube test");
    require_count(out, path + "/grains", grains, 1, "grain count");
    const double size = particle == "sphere" ? sphere_diameter_m : plant.grain.length_m;
    if (tube_diameter_m > 0 && size > tube_diameter_m)
      out.push_back({"sims.settings.236", path + "/tube_diameter_m",
                     format_number(tube_diameter_m) + " m is narrower than a particle (" + format_number(size) +
                         " m); make the tube wider than the particles"});
  } else {
    require_positive(out, path + "/box_length_m", box_length_m, "for the box tests");
    require_positive(out, path + "/box_width_m", box_width_m, "for the box tests");
    require_positive(out, path + "/box_height_m", box_height_m, "for the box tests");
    require_positive(out, path + "/segment_length_m", segment_length_m, "for the box tests");
    require_count(out, path + "/segments", segments, kind == "stalk-stalk" ? 1 : 0, "segment count");
    if (kind == "grain-stalk" && segments == 0 && grains == 0)
      out.push_back(
          {"sims.settings.237", path + "/grains", "the box holds no particles; set grains or segments above 0"});
    // The box must hold a particle: its longest extent below the box's smallest dimension.
    const double smallest = std::min({box_length_m, box_width_m, box_height_m});
    const char* which = smallest == box_length_m  ? "/box_length_m"
                        : smallest == box_width_m ? "/box_width_m"
                                                  : "/box_height_m";
    const double grain_size = particle == "sphere" ? sphere_diameter_m : plant.grain.length_m;
    const double largest = std::max(segments > 0 ? segment_length_m : 0.0, grains > 0 ? grain_size : 0.0);
    if (smallest > 0 && largest > smallest)
      out.push_back({"sims.settings.238", path + which,
                     format_number(smallest) + " m is smaller than a particle (" + format_number(largest) +
                         " m long); make the box larger than the particles"});
    if (!detail::is_stalk(stalk))
      out.push_back({"sims.settings.231", path + "/stalk",
                     "'" + stalk + "' is not a stalk; use primary_stalk, secondary_stalk or tertiary_stalk"});
    else if (segment_length_m > 0) {
      const double pitch = plant.stalk(stalk).pitch_m();
      const long n = std::lround(segment_length_m / pitch);
      if (std::abs(n * pitch - segment_length_m) > 1e-3 * pitch)
        out.push_back({"sims.settings.232", path + "/segment_length_m",
                       format_number(segment_length_m) + " m is not a whole number of ring pitches (" +
                           format_number(pitch) + " m); use " + format_number(n * pitch) + " m"});
    }
  }
  if (fill == "factory") {
    require_positive(out, path + "/factory_height_m", factory_height_m, "for the factory fill");
    require_positive(out, path + "/factory_rate_per_s", factory_rate_per_s, "for the factory fill");
  }
  if (out.empty() && duration_s <= lift_start_s)
    out.push_back({"sims.settings.234", path + "/duration_s",
                   format_number(duration_s) + " s ends before lifting starts at " + format_number(lift_start_s) +
                       " s; lengthen it"});
  return out;
}

StackOptions stack_options_from_json(const nlohmann::json& j, const std::string& path, StackOptions b) {
  read_fields<StackOptions>(j, path, kStackFields, b);
  return b;
}
nlohmann::json to_json(const StackOptions& o) { return write_fields<StackOptions>(o, kStackFields); }

nlohmann::json StackResult::responses() const {
  nlohmann::json prof = nlohmann::json::array();
  for (const auto& p : profile) prof.push_back({p.r_m, p.z_m});
  const double ps = wall_time_s > 0 ? static_cast<double>(particles) * static_cast<double>(steps) / wall_time_s : 0.0;
  const double ss = wall_time_s > 0 ? static_cast<double>(spheres) * static_cast<double>(steps) / wall_time_s : 0.0;
  // A NaN angle is written as null, with a warning saying why.
  const bool measurable = heap.measurable;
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
        "repose angle not measurable: " + heap.reason + "; lower the friction, widen the container or lift more slowly";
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
                      const RunOptions& run, const ProgressObserver& progress) {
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
  detail::check_article_step(r.warnings, o.article_time_step_s, detail::physical_stable_step(sim, run.density_scale),
                             sim.time_step_estimate().limited_by, r.time_step_s, run.density_scale != 1,
                             "this model at physical densities");
  const long total = static_cast<long>(std::ceil(o.duration_s / sim.time_step()));
  detail::check_budget(sim, total, run, "use fewer particles or a shorter duration");
  // Steps in chunks of a frame (VTK) or 1/200 of the run (progress); chunks do not change the result.
  const int frames = run.vtk_frames;
  const long chunk = frames > 0 ? std::max(1L, total / frames) : std::max(1L, total / 200);
  int frame = 0;
  const auto t0 = std::chrono::steady_clock::now();
  while (sim.step_count() < total) {
    sim.run_steps(std::min(chunk, total - sim.step_count()));
    if (frames > 0 && !run.vtk_prefix.empty()) core::write_vtk(sim, run.vtk_prefix, frame++);
    if (progress) progress({static_cast<double>(sim.step_count()), static_cast<double>(total), "stack"});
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
  r.heap = fit_heap(r.profile, layer);
  r.repose_angle_deg = r.heap.measurable ? r.heap.angle_deg : std::numeric_limits<double>::quiet_NaN();
  r.steps = sim.step_count();
  return r;
}

std::vector<std::string> stack_fields() { return describe_fields<StackOptions>(kStackFields); }

nlohmann::json stack_defaults(const std::string& kind) {
  nlohmann::json d = lab_defaults("stack-" + kind);
  d["stack"] = to_json(StackOptions::article(kind));
  return d;
}

nlohmann::json run_stack_settings(const std::string& kind, const nlohmann::json& s, const ProgressObserver& progress) {
  const std::string test = "stack-" + kind;
  const LabSettings c = read_lab_settings(s, test, "stack");
  StackOptions o = StackOptions::article(kind);
  if (s.contains("stack")) o = stack_options_from_json(s["stack"], "/stack", o);
  const StackResult r = run_stack(o, c.plant, c.materials, c.run, progress);
  return lab_result(test, r.responses(), c, r.warnings);
}

}  // namespace ricecal::sims
