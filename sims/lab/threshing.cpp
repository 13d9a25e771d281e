#include "sims/lab/threshing.hpp"

#include "sims/article_data.hpp"
#include "sims/effects/stalk_site.hpp"
#include "sims/field_table.hpp"
#include "sims/lab/detail/run_setup.hpp"
#include "sims/lab/impact_settle.hpp"
#include "sims/lab/lab_settings.hpp"
#include "sims/lab/threshing_step.hpp"
#include "sims/plant/coarse_spike.hpp"
#include "sims/plant/coarse_stalk.hpp"
#include "sims/plant/plant_geometry.hpp"
#include "sims/plant/plant_scene.hpp"

#include "core/hinged_body.hpp"
#include "core/output.hpp"
#include "core/simulation.hpp"
#include "core/time_step.hpp"

#include <algorithm>
#include <array>
#include <chrono>
#include <cmath>
#include <numbers>
#include <random>

namespace ricecal::sims {
namespace {
constexpr double kG = 9.81;

// The article's pendulum: 0.3 kg, 0.25 m, 45 deg, 0.3 s; the bounds keep one impact affordable.
const std::array<Field<ThreshingOptions>, 27> kThreshingFields{{
    {"pendulum_mass_kg", &ThreshingOptions::pendulum_mass_kg, "kg", above(0, 100),
     "pendulum mass (arm + head as a point mass at arm length)"},
    {"arm_length_m", &ThreshingOptions::arm_length_m, "m", above(0, 5), "hinge to head centre"},
    {"release_angle_deg", &ThreshingOptions::release_angle_deg, "deg", above(0, 90), "release angle from the vertical"},
    {"head_radius_m", &ThreshingOptions::head_radius_m, "m", above(0, 0.1), "striking head radius"},
    {"strike_height_m", &ThreshingOptions::strike_height_m, "m", closed(0, 2),
     "strike height above the plants' base; 0 = spike middle"},
    {"plants", &ThreshingOptions::plants, "", closed(1, 2), "plants per run, side by side along the hinge axis"},
    {"plant_spacing_m", &ThreshingOptions::plant_spacing_m, "m", closed(0, 0.5), "distance between two plants"},
    {"duration_s", &ThreshingOptions::duration_s, "s", above(0, 10),
     "time after release; the free swing to contact is exact (not integrated), the rest simulated"},
    {"contact_phase_s", &ThreshingOptions::contact_phase_s, "s", closed(0, 10),
     "> 0: simulate this long from just before contact instead of up to duration_s"},
    {"placement_jitter_m", &ThreshingOptions::placement_jitter_m, "m", closed(0, 0.01),
     "seed-driven random shift of each plant"},
    {"article_time_step_s", &ThreshingOptions::article_time_step_s, "s", closed(0, 1e-3),
     "the article's time step, checked against the ring-resolved stable step"},
    {"rings_per_body", &ThreshingOptions::rings_per_body, "", closed(1, 1000),
     "coarse stalk: rings per rigid body (1 = ring-resolved)"},
    {"stalk_contact_bonded_rings_only", &ThreshingOptions::stalk_contact_bonded_rings_only, "", yes_no(),
     "coarse stalk: only the bonded boundary rings touch"},
    {"grain_stalk_density_scale", &ThreshingOptions::grain_stalk_density_scale, "", closed(1, 1e6),
     "grain-stalk density x this (acceleration; check at two values)"},
    {"neighbour_skin_m", &ThreshingOptions::neighbour_skin_m, "m", closed(0, 0.01),
     "Verlet skin of the neighbour lists; 0 = core default (0.1 x smallest sphere diameter)"},
    {"stress_sample_interval_s", &ThreshingOptions::stress_sample_interval_s, "s", above(0, 1),
     "grain-bond stresses sampled this often for their peaks"},
    {"branch_spheres_per_body", &ThreshingOptions::branch_spheres_per_body, "", closed(1, 1000),
     "coarse spike: branch spheres per rigid segment (1 = resolved)"},
    {"rachis_spheres_per_body", &ThreshingOptions::rachis_spheres_per_body, "", closed(1, 1000),
     "coarse spike: rachis spheres per rigid segment (1 = resolved)"},
    {"grain_stalk_on_branch", &ThreshingOptions::grain_stalk_on_branch, "", yes_no(),
     "coarse spike: grain stalk rigid on its branch; grain-stalk - grain bond (S/2) kept"},
    {"twist_inertia_scale", &ThreshingOptions::twist_inertia_scale, "", closed(1, 1e6),
     "smallest principal moment of elongated bodies x this, capped at the middle one (acceleration)"},
    {"stalk_rotation_inertia_scale", &ThreshingOptions::stalk_rotation_inertia_scale, "", closed(1, 1e4),
     "coarse stalk bodies: all three principal moments x this after the twist cap (acceleration; mass unchanged)"},
    {"spike_rotation_inertia_scale", &ThreshingOptions::spike_rotation_inertia_scale, "", closed(1, 1e4),
     "rachis and branch segments: all three principal moments x this after the twist cap (acceleration)"},
    {"seeds", &ThreshingOptions::seeds, "", closed(1, 100),
     "impacts at run.seed, run.seed + 1, ...: mean, standard deviation and each seed's rate"},
    {"stop_when_settled", &ThreshingOptions::stop_when_settled, "", yes_no(),
     "end the run when the impact has settled (pendulum receding, no failure, grain bonds below "
     "settle_stress_ratio, detached grains gone or at rest)"},
    {"settle_window_s", &ThreshingOptions::settle_window_s, "s", above(0, 1),
     "simulated time over which the settling criteria must hold"},
    {"settle_stress_ratio", &ThreshingOptions::settle_stress_ratio, "", above(0, 1),
     "settled: every intact grain bond below this share of sigma_c and tau_c over the window"},
    {"settle_rest_speed_m_s", &ThreshingOptions::settle_rest_speed_m_s, "m/s", closed(0, 10),
     "settled: a detached grain slower than this is at rest"},
}};

// The rig: the plants (coarse or fine) with their held bases in the scene, and the pendulum's start.
struct Rig {
  CoarsePlant coarse;
  std::vector<char> held;     // per body: part of a held base
  std::vector<int> roots;     // the held bodies
  std::vector<int> plant_of;  // per body: its plant
  PlantGeometry fine;         // the ring-resolved plants with the fine spike (the article's model)
  int held_rings = 0;
  PendulumStart start;
  double z_strike = 0;
};

Rig build_plants(const ThreshingOptions& o, const PlantOptions& plant, const RunOptions& run, int held_rings) {
  Rig rig;
  rig.held_rings = held_rings;
  throw_if_any(plant.validate());  // the counts below read valid settings
  const PlantSize size = plant_size(plant);
  detail::check_scene_size(o.plants * size.spheres, o.plants * size.bonds, run, std::to_string(o.plants) + " plants",
                           "reduce threshing.plants or " + size.largest);
  const PlantGeometry one = build_plant(plant);
  if (o.plants > 1) {  // two plants must not stand in each other: their extent along the hinge axis (x) plus the jitter
    double lo = 1e300, hi = -1e300;
    for (const auto& s : one.spheres)
      lo = std::min(lo, s.centre.x() - s.radius_m), hi = std::max(hi, s.centre.x() + s.radius_m);
    const double need = hi - lo + 2 * o.placement_jitter_m;
    if (o.plant_spacing_m < need)
      throw Error("sims.settings.229", "/threshing/plant_spacing_m",
                  format_number(o.plant_spacing_m) + " m puts the plants into each other: one plant spans " +
                      format_number(hi - lo) +
                      " m along the hinge axis (its side branches), plus the placement jitter; "
                      "give at least " +
                      format_number(need) + " m");
  }
  // Plants side by side along the hinge axis (x), each shifted by a seeded jitter.
  std::mt19937_64 rng(static_cast<std::uint64_t>(run.seed));
  std::uniform_real_distribution<double> jitter(-o.placement_jitter_m, o.placement_jitter_m);
  for (int k = 0; k < o.plants; ++k) {
    const double x = (k - 0.5 * (o.plants - 1)) * o.plant_spacing_m;
    rig.fine.append(one, Eigen::Vector3d(x + jitter(rng), jitter(rng), 0));
  }
  // Coarse stalk (identity for rings_per_body = 1 and all spheres touching):
  // the held rings form one body of their own, the clamp.
  CoarseStalkOptions co;
  co.rings_per_body = o.rings_per_body;
  co.base_rings = o.rings_per_body > 1 ? held_rings : 0;
  co.bonded_rings_only = o.stalk_contact_bonded_rings_only;
  CoarseSpikeOptions so;
  so.branch_spheres_per_body = o.branch_spheres_per_body;
  so.rachis_spheres_per_body = o.rachis_spheres_per_body;
  so.grain_stalk_on_branch = o.grain_stalk_on_branch;
  so.twist_inertia_scale = o.twist_inertia_scale;
  rig.coarse = coarsen_spike(coarsen_stalks(rig.fine, co), so);
  const PlantGeometry& g = rig.coarse.geometry;
  // Rotational inertia of the stalk's bodies and the spike's segments (threshing_step.hpp).
  scale_body_rotation(rig.coarse, o.stalk_rotation_inertia_scale, o.spike_rotation_inertia_scale);
  // Held: the bodies holding the lowest `held_rings` rings of each plant's tertiary stalk.
  rig.held.assign(g.bodies.size(), 0);
  for (int b = 0; b < static_cast<int>(g.bodies.size()); ++b)
    if (g.bodies[b].part == Part::tertiary_stalk && g.bodies[b].index_in_part < held_rings)
      rig.held[b] = 1, rig.roots.push_back(b);
  rig.plant_of.assign(g.bodies.size(), 0);
  const std::size_t per_plant = one.bodies.size();
  for (std::size_t f = 0; f < rig.coarse.body_of_fine_body.size(); ++f)
    rig.plant_of[rig.coarse.body_of_fine_body[f]] = static_cast<int>(f / per_plant);
  // Strike height: middle of the spike unless given; the head starts 0.1 mm before touching its reach.
  double spike_lo = 1e300, spike_hi = -1e300, reach = 0;
  for (const auto& s : g.spheres) {
    const Part p = g.bodies[s.body].part;
    if (p == Part::rachis || p == Part::primary_branch || p == Part::grain || p == Part::grain_stalk) {
      spike_lo = std::min(spike_lo, s.centre.z());
      spike_hi = std::max(spike_hi, s.centre.z());
      reach = std::max(reach, -s.centre.y() + s.radius_m);  // extent toward the pendulum (-y)
    }
  }
  rig.z_strike = o.strike_height_m > 0 ? o.strike_height_m : 0.5 * (spike_lo + spike_hi);
  rig.start =
      pendulum_start(o.arm_length_m, o.release_angle_deg * std::numbers::pi / 180, reach + o.head_radius_m + 1e-4, kG);
  return rig;
}

core::HingedBody pendulum(const ThreshingOptions& o, const Rig& rig, core::MaterialId steel) {
  const double L = o.arm_length_m, rh = o.head_radius_m, z = rig.z_strike;
  // The head spans 70 mm around each plant's axis (a spike spans 73 mm across its side branches); the
  // one-plant length is written as the sum it was first computed as, so one-plant runs stay bit-identical.
  const double head_len = (o.plants - 1) * o.plant_spacing_m + (0.01 + 0.06);
  core::HingedBody h;
  h.name = "pendulum";
  h.hinge_point = core::Vec3(0, 0, z + L);
  h.axis = core::Vec3::UnitX();
  h.mass_kg = o.pendulum_mass_kg;
  h.centre_of_mass = core::Vec3(0, 0, z);
  h.material = steel;
  h.shapes = {core::Cylinder{core::Vec3(-0.5 * head_len, 0, z), core::Vec3::UnitX(), head_len, rh, false}};
  h.initial_angle_rad = rig.start.angle_rad;
  h.initial_angular_velocity_rad_s = rig.start.angular_velocity_rad_s;
  return h;
}

// The stable step of a geometry's scene at physical densities (held bodies fixed).
core::TimeStepEstimate physical_step(const PlantGeometry* fine, const CoarsePlant* coarse, const Rig& rig,
                                     const BondTable& bonds, const MaterialSet& materials, const RunOptions& run) {
  core::Scene scene;
  const SceneMaterials mats = add_materials(scene, materials, 1.0, 1.0);
  if (coarse) {
    add_geometry(scene, *coarse, bonds, mats, [&](int b) -> std::optional<Eigen::Vector3d> {
      if (rig.held[b]) return Eigen::Vector3d::Zero();
      return std::nullopt;
    });
  } else {
    const PlantGeometry& f = *fine;  // held: the lowest rings of each tertiary stalk, as in the coarse plant
    add_geometry(scene, f, bonds, mats, [&](int b) -> std::optional<Eigen::Vector3d> {
      if (f.bodies[b].part == Part::tertiary_stalk && f.bodies[b].index_in_part < rig.held_rings)
        return Eigen::Vector3d::Zero();
      return std::nullopt;
    });
  }
  return core::estimate_time_step(scene, detail::core_options(run).time_step_settings());
}
}  // namespace

ThreshingOptions ThreshingOptions::article() {
  static const ThreshingOptions o =
      threshing_options_from_json(article_data().at("tests").at("threshing"), "/threshing", ThreshingOptions{});
  return o;
}

std::vector<Problem> ThreshingOptions::validate(const std::string& path) const {
  std::vector<Problem> out = validate_fields<ThreshingOptions>(*this, path, kThreshingFields);
  if (grain_stalk_on_branch && grain_stalk_density_scale != 1)
    out.push_back(
        {"sims.settings.227", path + "/grain_stalk_density_scale",
         "with grain_stalk_on_branch the grain stalks are part of their branch (no grain-stalk body to scale); use 1"});
  if (stalk_rotation_inertia_scale != 1 && rings_per_body == 1)
    out.push_back({"sims.settings.226", path + "/stalk_rotation_inertia_scale",
                   "scales the coarse stalk's bodies, and rings_per_body 1 makes none; use 1 or rings_per_body > 1"});
  if (spike_rotation_inertia_scale != 1 && branch_spheres_per_body == 1 && rachis_spheres_per_body == 1)
    out.push_back({"sims.settings.225", path + "/spike_rotation_inertia_scale",
                   "scales the spike's rigid segments, and branch_spheres_per_body = rachis_spheres_per_body = 1 make "
                   "none; use 1 or segments of several spheres"});
  return out;
}

ThreshingOptions threshing_options_from_json(const nlohmann::json& j, const std::string& path, ThreshingOptions b) {
  read_fields<ThreshingOptions>(j, path, kThreshingFields, b);
  return b;
}
nlohmann::json to_json(const ThreshingOptions& o) { return write_fields<ThreshingOptions>(o, kThreshingFields); }

ThreshingResult run_threshing(const ThreshingOptions& o, const PlantOptions& plant, const BondTable& bonds,
                              const MaterialSet& materials, const RunOptions& run, int held_rings,
                              const ProgressObserver& progress, const ActiveEffects& effects) {
  throw_if_any(o.validate());
  throw_if_any(run.validate());
  if (run.density_scale != 1)
    throw Error("sims.settings.250", "/run/density_scale",
                "density scaling changes an impact's dynamics; use 1 for threshing");
  if (run.damping != "none")
    throw Error("sims.settings.251", "/run/damping", "local damping must be off for the impact test; use \"none\"");
  // --- the rig --------------------------------------------------------------
  Rig rig = build_plants(o, plant, run, held_rings);
  auto loss = [&](double w) { return effects.pivot_torque({w, o.arm_length_m, o.pendulum_mass_kg}); };
  if (effects.has_pivot_hook())
    rig.start = pendulum_start_with_losses(rig.start, o.arm_length_m, o.release_angle_deg * std::numbers::pi / 180,
                                           o.pendulum_mass_kg, loss, kG);
  const PlantGeometry& g = rig.coarse.geometry;
  core::Scene scene;
  const SceneMaterials mats = add_materials(scene, materials, 1.0, o.grain_stalk_density_scale);
  const BondHook scatter = grain_stalk_bond_hook(effects, g, static_cast<std::uint64_t>(run.seed));  // per grain bond
  const PlacedGeometry placed =
      add_geometry(scene, rig.coarse, bonds, mats, [&](int b) -> std::optional<Eigen::Vector3d> {
        if (rig.held[b]) return Eigen::Vector3d::Zero();
        return std::nullopt;
      }, scatter);
  ThreshingResult r;
  if (!rig.start.reaches)
    r.warnings.push_back("the pendulum released at " + std::to_string(o.release_angle_deg) +
                         " deg does not reach the spike");
  r.free_swing_s = rig.start.free_swing_s;
  r.simulated_s = o.contact_phase_s > 0 ? o.contact_phase_s : o.duration_s - r.free_swing_s;
  if (!(r.simulated_s > 0))
    throw Error("sims.settings.228", "/threshing/duration_s",
                std::to_string(o.duration_s) +
                    " s after release ends before the pendulum reaches the spike (free swing " +
                    std::to_string(r.free_swing_s) +
                    " s); give a longer duration_s, or contact_phase_s > 0 to simulate a fixed time from contact");
  scene.add_hinged_body(pendulum(o, rig, mats.steel));
  const core::WallId head = scene.hinged_walls()[0][0];
  r.impact_speed_m_s = rig.start.angular_velocity_rad_s * o.arm_length_m;
  r.pendulum_angle_start_deg = rig.start.angle_rad * 180 / std::numbers::pi;
  r.rings_per_body = o.rings_per_body;
  r.branch_spheres_per_body = o.branch_spheres_per_body;
  r.rachis_spheres_per_body = o.rachis_spheres_per_body;
  r.grain_stalk_on_branch = o.grain_stalk_on_branch;
  r.twist_inertia_scale = o.twist_inertia_scale;
  core::SimulationOptions sim_options = detail::core_options(run);
  sim_options.skin_m = o.neighbour_skin_m;  // 0 = core's default; only the rebuild count changes, not the contacts
  const std::vector<BodyStepLimit> limits = body_step_limits(scene, g, placed, sim_options.time_step_settings());
  for (std::size_t k = 0; k < std::min<std::size_t>(3, limits.size()); ++k)
    r.step_limiting_bodies.push_back(limits[k].describe());
  r.grain_stalk_density_scale = o.grain_stalk_density_scale;
  r.bodies = static_cast<int>(g.bodies.size());
  r.spheres_in_scene = scene.sphere_count();
  r.bond_count = scene.bond_count();
  core::Simulation sim(std::move(scene), sim_options);
  r.time_step_s = sim.time_step();
  r.step_limited_by = sim.time_step_estimate().limited_by;
  r.step_limits = step_limits_json(sim, g, placed);
  r.physical_stable_step_s = detail::physical_stable_step(sim, 1.0);
  const bool rotation_scaled = o.stalk_rotation_inertia_scale != 1 || o.spike_rotation_inertia_scale != 1;
  const bool accelerated = o.grain_stalk_density_scale != 1 || o.twist_inertia_scale != 1 || rotation_scaled;
  if (accelerated) {  // the unaccelerated model: the same plant at the physical grain-stalk density and inertia
    CoarsePlant unscaled = rig.coarse;
    std::fill(unscaled.body_inertia_scale.begin(), unscaled.body_inertia_scale.end(), 1.0);
    unscaled.body_rotation_scale.clear();
    r.physical_stable_step_s = physical_step(nullptr, &unscaled, rig, bonds, materials, run).stable_s;
  }
  const bool coarse =
      o.rings_per_body > 1 ||
      CoarseSpikeOptions{o.branch_spheres_per_body, o.rachis_spheres_per_body, o.grain_stalk_on_branch, 1.0}.active();
  const core::TimeStepEstimate reference =
      coarse || accelerated ? physical_step(&rig.fine, nullptr, rig, bonds, materials, run) : sim.time_step_estimate();
  r.ring_resolved_stable_step_s = reference.stable_s;
  if (o.twist_inertia_scale != 1)
    r.warnings.push_back("twist inertia x " + std::to_string(o.twist_inertia_scale) +
                         " (smallest principal moment of elongated bodies): an acceleration; checked against the fine "
                         "spike (sims/README.md)");
  if (rotation_scaled)
    r.warnings.push_back("rotational inertia of the coarse stalk bodies x " + format_number(o.stalk_rotation_inertia_scale) +
                         " and of the spike's segments x " + format_number(o.spike_rotation_inertia_scale) +
                         ": an acceleration; checked over seeds (sims/README.md)");
  if (o.grain_stalk_density_scale != 1)
    r.warnings.push_back(
        "grain-stalk density x " + std::to_string(o.grain_stalk_density_scale) +
        ": an acceleration; compare threshing_rate_pct and pendulum_energy_transfer_pct with a run at another scale");
  detail::check_article_step(r.warnings, o.article_time_step_s, reference.stable_s, reference.limited_by, r.time_step_s,
                             coarse || accelerated);
  const long total = detail::step_count(r.simulated_s, sim.time_step(),
                                        "/threshing/duration_s, /threshing/contact_phase_s and /run/time_step_s");
  detail::check_budget(sim, total, run,
                       "shorten threshing.duration_s (the strike itself lasts milliseconds), use 1 plant, or shorten "
                       "the stalks (plant.*_stalk.rings and length_m)");
  // --- the drive: time stepping, the grain bonds' stresses sampled ------------
  GrainBondPeaks peaks(g, placed);
  ImpactSettle settle(g, placed, rig.roots, rig.held, bonds[BondClass::grain_stalk], head,
                      {o.settle_window_s, o.settle_stress_ratio, o.settle_rest_speed_m_s});
  const long window_steps = detail::clamped_steps(o.settle_window_s / sim.time_step(), 1, total);
  long next_window = window_steps;
  // The share of the pendulum's mechanical energy it gave to the plants.
  const double e0 =
      pendulum_energy_J(o.pendulum_mass_kg, o.arm_length_m, rig.start.angular_velocity_rad_s, rig.start.angle_rad, kG);
  auto energy_transfer_pct = [&] {
    const double e1 =
        pendulum_energy_J(o.pendulum_mass_kg, o.arm_length_m, sim.hinged_angular_velocity(0), sim.hinged_angle(0), kG);
    return e0 > 0 ? 100.0 * (e0 - e1) / e0 : 0.0;
  };
  const std::vector<int> grains = g.bodies_of(Part::grain);
  auto threshed_now = [&] {
    return detached_grains(static_cast<int>(g.bodies.size()), grains, rig.roots, intact_body_links(sim, g, placed));
  };
  const int frames = run.vtk_frames;
  const long frame_steps = frames > 0 ? std::max(1L, total / frames) : total;
  const long sample_steps = detail::clamped_steps(o.stress_sample_interval_s / sim.time_step(), 1, total);
  int frame = 0;
  const double cpu0 = detail::cpu_seconds(run);
  const auto wall0 = std::chrono::steady_clock::now();
  while (sim.step_count() < total) {
    const long to_frame = frame_steps - sim.step_count() % frame_steps;
    if (effects.has_pivot_hook()) {  // the loss opposes the swing
      const double w = sim.hinged_angular_velocity(0);
      sim.set_hinged_external_torque(0, w == 0 ? 0.0 : (w > 0 ? -1 : 1) * loss(w));
    }
    sim.run_steps(std::min({sample_steps, to_frame, total - sim.step_count()}));
    peaks.sample(sim);
    settle.sample(sim);
    if (sim.step_count() >= next_window) {  // at the first sample past the window: the drive's chunks stay as they were
      next_window = sim.step_count() + window_steps;
      const SettleWindow sw = settle.end_window(sim);
      if (sw.settled && r.settled_s < 0) {
        r.settled_s = r.free_swing_s + static_cast<double>(sim.step_count()) * sim.time_step();
        r.threshed_at_settled = threshed_now();
        r.pendulum_energy_transfer_at_settled_pct = energy_transfer_pct();
        if (o.stop_when_settled) r.stopped_early = sim.step_count() < total;
      }
    }
    if (frames > 0 && !run.vtk_prefix.empty() && (sim.step_count() % frame_steps == 0 || sim.step_count() == total))
      core::write_vtk(sim, run.vtk_prefix, frame++);
    if (progress) progress({static_cast<double>(sim.step_count()), static_cast<double>(total), "threshing"});
    if (r.stopped_early) break;
  }
  r.cpu_s = detail::cpu_seconds(run) - cpu0;
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  // --- the measurement ----------------------------------------------------------
  r.grain_bond_peak_normal_stress_median_Pa = peaks.normal_median_Pa();
  r.grain_bond_peak_shear_stress_median_Pa = peaks.shear_median_Pa();
  r.grain_bond_peak_normal_stress_max_Pa = peaks.normal_max_Pa();
  r.grain_bond_peak_shear_stress_max_Pa = peaks.shear_max_Pa();
  r.simulated_s = static_cast<double>(sim.step_count()) * sim.time_step();
  r.total_time_s = r.free_swing_s + r.simulated_s;
  const std::vector<char> detached =
      detached_grain_flags(static_cast<int>(g.bodies.size()), grains, rig.roots, intact_body_links(sim, g, placed));
  r.grains = static_cast<int>(grains.size());
  r.threshed_per_plant.assign(o.plants, 0);
  for (std::size_t k = 0; k < grains.size(); ++k)
    if (detached[k]) ++r.threshed, ++r.threshed_per_plant[rig.plant_of[grains[k]]];
  r.threshing_rate_pct = r.grains > 0 ? 100.0 * r.threshed / r.grains : 0;
  r.pendulum_angle_end_deg = sim.hinged_angle(0) * 180 / std::numbers::pi;
  r.pendulum_energy_transfer_pct = energy_transfer_pct();
  r.bonds_broken = sim.bond_count() - sim.intact_bond_count();
  r.steps = sim.step_count();
  return r;
}

ThreshingSeeds run_threshing_seeds(const ThreshingOptions& o, const PlantOptions& plant, const BondTable& bonds,
                                   const MaterialSet& materials, const RunOptions& run,
                                   const ProgressObserver& progress, const ActiveEffects& effects) {
  throw_if_any(o.validate());
  throw_if_any(run.validate());
  ThreshingSeeds out;
  for (int k = 0; k < o.seeds; ++k) {
    RunOptions r = run;
    r.seed = run.seed + k;
    const std::string stage = "threshing, seed " + std::to_string(k + 1) + " of " + std::to_string(o.seeds);
    ProgressObserver each;
    if (progress) each = [&](const Progress& p) { progress({k * p.total + p.done, o.seeds * p.total, stage.c_str()}); };
    out.seeds.push_back(r.seed);
    out.runs.push_back(run_threshing(o, plant, bonds, materials, r, 5, each, effects));
    for (const auto& w : out.runs.back().warnings)
      if (std::find(out.warnings.begin(), out.warnings.end(), w) == out.warnings.end()) out.warnings.push_back(w);
  }
  auto mean_sd = [&](auto get, double& mean, double& sd) {
    const double n = static_cast<double>(out.runs.size());
    double sum = 0, ss = 0;
    for (const auto& r : out.runs) sum += get(r);
    mean = sum / n;
    for (const auto& r : out.runs) ss += (get(r) - mean) * (get(r) - mean);
    sd = n > 1 ? std::sqrt(ss / (n - 1)) : 0.0;
  };
  mean_sd([](const ThreshingResult& r) { return r.threshing_rate_pct; }, out.rate_mean_pct, out.rate_sd_pct);
  mean_sd([](const ThreshingResult& r) { return r.pendulum_energy_transfer_pct; }, out.energy_mean_pct,
          out.energy_sd_pct);
  return out;
}

std::vector<std::string> threshing_fields() { return describe_fields<ThreshingOptions>(kThreshingFields); }

nlohmann::json threshing_defaults() {
  nlohmann::json d = lab_defaults("threshing");
  d["threshing"] = to_json(ThreshingOptions::article());
  return d;
}

nlohmann::json run_threshing_settings(const nlohmann::json& s, const ProgressObserver& progress) {
  const LabSettings c = read_lab_settings(s, "threshing", "threshing");
  const ThreshingOptions o =
      s.contains("threshing") ? threshing_options_from_json(s["threshing"], "/threshing") : ThreshingOptions::article();
  if (o.seeds == 1) {
    const ThreshingResult r = run_threshing(o, c.plant, c.bonds, c.materials, c.run, 5, progress, c.effects);
    return lab_result("threshing", r.responses(), c, r.warnings);
  }
  const ThreshingSeeds r = run_threshing_seeds(o, c.plant, c.bonds, c.materials, c.run, progress, c.effects);
  return lab_result("threshing", r.responses(), c, r.warnings);
}

}  // namespace ricecal::sims
