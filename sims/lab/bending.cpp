#include "sims/lab/bending.hpp"

#include "sims/plant/coarse_stalk.hpp"

#include "sims/lab/detail/run_setup.hpp"
#include "sims/plant/plant_geometry.hpp"
#include "sims/plant/plant_scene.hpp"
#include "sims/plant/stalk_names.hpp"

#include "core/output.hpp"
#include "core/simulation.hpp"

#include <algorithm>
#include <cmath>
#include <ctime>
#include <fstream>
#include <numbers>

namespace ricecal::sims {
namespace {}

RingBeam ring_beam(const StalkOptions& s, const BondParameters& b, double ring_mass) {
  const double A = std::numbers::pi * b.radius_m * b.radius_m, I = 0.25 * std::numbers::pi * std::pow(b.radius_m, 4);
  const double rc = 0.5 * s.ring_circle_diameter_m;
  const int n = s.spheres_per_ring;
  // sum_j y_j^2 = n rc^2 / 2 for n >= 3 spheres evenly on the circle.
  RingBeam r;
  r.EI_N_m2 = s.pitch_m() * b.kn_N_m3 * (A * n * rc * rc / 2 + n * I);
  r.GA_N = s.pitch_m() * b.ks_N_m3 * n * A;
  r.mass_per_length_kg_m = ring_mass / s.pitch_m();
  return r;
}

double ProbeProfile::duration_s() const {
  double t = 0;
  for (const auto& p : pieces) t += p.travel_m / p.speed_m_s;
  return t;
}

double ProbeProfile::time_at(double travel) const {
  double t = 0, x = 0;
  for (const auto& p : pieces) {
    const double d = std::min(p.travel_m, std::max(0.0, travel - x));
    t += d / p.speed_m_s;
    x += p.travel_m;
  }
  return t;
}

ProbeProfile probe_profile(const BendingOptions& o) {
  // A linear ramp in kRampPieces steps softens the start: the probe's impact excites the
  // first bending mode, which local damping hardly damps while the sample moves one way
  // (sgn(v) does not change), and the peak then rides on that oscillation.
  constexpr int kRampPieces = 10;
  const double v = o.loading_speed_m_s, total = o.probe_start_gap_m + o.descent_m;
  ProbeProfile p;
  const double ramp = std::min(o.ramp_m, total);
  if (ramp > 0)
    for (int k = 0; k < kRampPieces; ++k) p.pieces.push_back({ramp / kRampPieces, v * (k + 0.5) / kRampPieces});
  if (total > ramp) p.pieces.push_back({total - ramp, v});
  return p;
}

double three_point_stiffness(const RingBeam& beam, double span) {
  return 1.0 / (std::pow(span, 3) / (48 * beam.EI_N_m2) + span / (4 * beam.GA_N));
}

nlohmann::json BendingResult::responses() const {
  return {{"peak_force_N", peak_force_N},
          {"displacement_at_peak_m", displacement_at_peak_m},
          {"beam_stiffness_N_m", beam_stiffness_N_m},
          {"quasi_static",
           {{"kinetic_over_elastic_at_peak", kinetic_over_elastic_at_peak},
            {"force_imbalance_at_peak", force_imbalance_at_peak},
            {"loading_time_over_first_period", loading_time_over_period}}},
          {"mode", mode},
          {"relaxed",
           {{"increments", mode == "relaxed" ? static_cast<int>(curve.size()) : 0},
            {"unconverged_increments", unconverged_increments},
            {"hold_periods", hold_periods}}},
          {"bonds", bonds},
          {"bonds_broken", bonds_broken},
          {"time_step_s", time_step_s},
          {"physical_stable_step_s", physical_stable_step_s},
          {"time_step_limited_by", time_step_limited_by},
          {"steps", steps},
          {"wall_seconds", wall_seconds},
          {"cpu_seconds", cpu_seconds}};
}

BendingResult run_bending(const BendingOptions& o, const PlantOptions& plant, const BondTable& bonds,
                          const MaterialSet& materials, const RunOptions& run) {
  const std::clock_t cpu_start = std::clock();
  throw_if_any(o.validate(plant));
  throw_if_any(run.validate());
  throw_if_any(bonds.validate());
  if (o.mode == "relaxed" && run.damping != "local")
    throw Error("sims.settings.216", "/run/damping",
                "the relaxed bending mode settles each increment by local damping; set run.damping to \"local\"");
  const StalkOptions& stalk = plant.stalk(o.stalk);
  const BondClass cls = detail::stalk_bond_class(o.stalk);
  const int rings = o.rings(plant);
  const double pitch = stalk.pitch_m();
  const double x0 = -0.5 * (rings - 1) * pitch;
  // Sample along x, one sphere of each ring on top (reference +z).
  const int m = o.rings_per_body;
  // The coarse stalk (m > 1) is made by coarsen_stalks: spheres keep their
  // order (ring k is body k / m), ring bonds across bodies get S / m, and a
  // body's mass properties are the sum of its rings' (no grid integration of
  // the long union, which took seconds per run).
  const CoarsePlant coarse =
      coarsen_stalks(build_stalk_segment(stalk, rings, cls, detail::stalk_part(o.stalk), Eigen::Vector3d(x0, 0, 0),
                                         Eigen::Vector3d::UnitX(), Eigen::Vector3d::UnitZ()),
                     CoarseStalkOptions{m, 0, false});
  const PlantGeometry& g = coarse.geometry;
  core::Scene scene;
  const SceneMaterials mats = add_materials(scene, materials, run.density_scale);
  const PlacedGeometry placed = add_geometry(scene, coarse, bonds, mats);

  // Supports touch the lowest sphere surfaces, the probe starts the gap above the highest
  // (rings of an odd sphere count are not symmetric top to bottom).
  double z_low = 0, z_high = 0;
  for (const auto& s : g.spheres)
    z_low = std::min(z_low, s.centre.z() - s.radius_m), z_high = std::max(z_high, s.centre.z() + s.radius_m);
  const double ro = 0.5 * stalk.outer_diameter_m();
  const double width = 2 * ro + 2 * std::max(o.probe_radius_m, o.support_radius_m);
  std::vector<core::WallId> supports;
  for (double side : {-1.0, 1.0}) {
    core::Wall w;
    w.name = side < 0 ? "support_left" : "support_right";
    w.shape = core::Cylinder{core::Vec3(side * 0.5 * o.span_m, -0.5 * width, z_low - o.support_radius_m),
                             core::Vec3::UnitY(), width, o.support_radius_m, false};
    w.material = mats.steel;
    supports.push_back(scene.add_wall(w));
  }
  // The probe's descent profile: speed pieces by probe travel from its start (gap included).
  const ProbeProfile profile = probe_profile(o);
  const double t_turn = profile.duration_s();
  const double t_hold = t_turn + o.hold_s;
  const double t_end = t_hold + (o.retract ? o.descent_m / o.retract_speed_m_s : 0.0);  // explicit mode
  core::Wall probe;
  probe.name = "probe";
  probe.shape = core::Cylinder{core::Vec3(0, -0.5 * width, z_high + o.probe_start_gap_m + o.probe_radius_m),
                               core::Vec3::UnitY(), width, o.probe_radius_m, false};
  probe.material = mats.steel;
  const bool relaxed = o.mode == "relaxed";  // the relaxed mode drives the probe itself (set_wall_velocity)
  if (relaxed) {
    probe.motion.segments = {{0.0, core::Vec3(0, 0, -o.loading_speed_m_s)}};
  } else {
    double t = 0;
    for (const auto& piece : profile.pieces) {
      probe.motion.segments.push_back({t, core::Vec3(0, 0, -piece.speed_m_s)});
      t += piece.travel_m / piece.speed_m_s;
    }
    probe.motion.segments.push_back({t_turn, core::Vec3::Zero()});
    probe.motion.segments.push_back({t_hold, core::Vec3(0, 0, o.retract ? o.retract_speed_m_s : 0.0)});
  }
  const core::WallId probe_id = scene.add_wall(probe);

  core::SimulationOptions sim_options = detail::core_options(run);
  sim_options.skin_m = o.neighbour_skin_m;  // 0 = core's default (0.1 x the smallest sphere diameter)
  core::Simulation sim(std::move(scene), sim_options);
  BendingResult r;
  r.mode = o.mode;
  r.time_step_s = sim.time_step();
  r.physical_stable_step_s = detail::physical_stable_step(sim, run.density_scale);
  r.time_step_limited_by = sim.time_step_estimate().limited_by;
  detail::check_article_step(r.warnings, o.article_time_step_s, sim, run.density_scale);

  // Rings at mid-span and over the supports, for the beam deflection.
  const int mid = (rings - 1) / 2;
  auto ring_at = [&](double x) { return std::clamp(static_cast<int>(std::lround((x - x0) / pitch)), 0, rings - 1); };
  const int left = ring_at(-0.5 * o.span_m), right = ring_at(0.5 * o.span_m);
  // Ring k's spheres: body k / m, offset (k % m) n in it.
  const int nr = stalk.spheres_per_ring;
  auto ring_sphere = [&](int k, int j) { return placed.sphere[g.bodies[k / m].first_sphere + (k % m) * nr + j]; };
  auto ring_z = [&](int k) {
    double z = 0;
    for (int j = 0; j < nr; ++j) z += sim.position(ring_sphere(k, j)).z();
    return z / nr;
  };
  double ring_mass = 0, weight = 0;
  for (int i = 0; i < sim.sphere_count(); ++i) weight += sim.mass(i);
  for (int j = 0; j < nr; ++j) ring_mass += sim.mass(ring_sphere(mid, j));
  weight *= 9.81 / run.density_scale;
  const RingBeam beam = ring_beam(stalk, bonds[cls], ring_mass);
  r.beam_stiffness_N_m = three_point_stiffness(beam, o.span_m);
  const double omega1 = std::pow(std::numbers::pi / o.span_m, 2) * std::sqrt(beam.EI_N_m2 / beam.mass_per_length_kg_m);
  r.loading_time_over_period =
      (relaxed ? o.descent_m / o.loading_speed_m_s : t_turn - profile.time_at(o.probe_start_gap_m)) /
      (2 * std::numbers::pi / omega1);

  // Cost check before any output is written.
  const double T1 = 2 * std::numbers::pi / omega1;
  const long per_check = std::max(1L, static_cast<long>(std::lround(T1 / 50 / sim.time_step())));
  const long hold_budget =
      std::max(per_check, static_cast<long>(std::ceil(o.relax_max_periods * T1 / sim.time_step())));
  const long total = static_cast<long>(std::ceil(t_end / sim.time_step()));
  if (relaxed)
    detail::check_budget(sim, static_cast<long>(std::ceil(t_turn / sim.time_step())) + o.increments * hold_budget, run,
                         "use fewer increments or a smaller relax_max_periods");
  else
    detail::check_budget(sim, total, run,
                         "raise run.density_scale (quasi-static only; check the indicators), raise the loading speed, "
                         "or shorten the descent");
  std::ofstream csv;
  if (!run.csv_path.empty()) {
    csv.open(run.csv_path);
    if (!csv) throw Error("sims.run.301", "/run/csv_path", "cannot write '" + run.csv_path + "'");
    csv << "time_s,probe_travel_m,displacement_m,deflection_m,force_N,support_force_N,kinetic_J,elastic_J\n";
  }
  auto record = [&] {
    CurvePoint p;
    p.time_s = sim.time();
    p.probe_travel_m = -sim.wall_displacement(probe_id).z();
    p.displacement_m = std::max(0.0, p.probe_travel_m - o.probe_start_gap_m);
    p.deflection_m = 0.5 * (ring_z(left) + ring_z(right)) - ring_z(mid);
    p.force_N = sim.wall_force(probe_id).z();
    p.support_force_N = -(sim.wall_force(supports[0]).z() + sim.wall_force(supports[1]).z());
    const core::Energies e = sim.energies();
    p.kinetic_J = e.kinetic;
    p.elastic_J = e.elastic;
    if (!std::isfinite(p.force_N))
      throw Error(
          "sims.run.302", "/run/time_step_s",
          "the run diverged (force is not finite) at t = " + std::to_string(p.time_s) + " s; use a smaller step");
    return p;
  };
  auto keep = [&](const CurvePoint& p) {
    r.curve.push_back(p);
    if (csv)
      csv << p.time_s << ',' << p.probe_travel_m << ',' << p.displacement_m << ',' << p.deflection_m << ',' << p.force_N
          << ',' << p.support_force_N << ',' << p.kinetic_J << ',' << p.elastic_J << '\n';
  };
  // Residual of the equilibrium: the supports carry the probe force plus the weight.
  auto imbalance = [&](const CurvePoint& p) {
    return std::abs(p.force_N + weight - p.support_force_N) / std::max(p.force_N, 1e-12);
  };
  auto kinetic_ratio = [](const CurvePoint& p) { return p.elastic_J > 0 ? p.kinetic_J / p.elastic_J : 1.0; };
  const int frames = run.vtk_frames;
  int frame = 0;

  if (relaxed) {
    // Quasi-static equilibrium mode: move the probe by descent / increments at the loading
    // speed, stop it, and let the damped sample settle (dynamic relaxation) until both
    // residuals are below relax_tolerance; the equilibrium point is the curve's point.
    const double step_travel = o.loading_speed_m_s * sim.time_step();
    for (int i = 1; i <= o.increments; ++i) {
      const double target = o.probe_start_gap_m + o.descent_m * i / o.increments;
      const long move =
          std::max(0L, static_cast<long>(std::lround((target + sim.wall_displacement(probe_id).z()) / step_travel)));
      sim.set_wall_velocity(probe_id, core::Vec3(0, 0, -o.loading_speed_m_s));
      sim.run_steps(move);
      sim.set_wall_velocity(probe_id, core::Vec3::Zero());
      CurvePoint p = record();
      long held = 0;
      while (held < hold_budget && !(imbalance(p) < o.relax_tolerance && kinetic_ratio(p) < o.relax_tolerance)) {
        sim.run_steps(per_check);
        held += per_check;
        p = record();
      }
      if (!(imbalance(p) < o.relax_tolerance && kinetic_ratio(p) < o.relax_tolerance)) ++r.unconverged_increments;
      r.hold_periods += held * sim.time_step() / T1;
      keep(p);
      if (frames > 0 && !run.vtk_prefix.empty()) core::write_vtk(sim, run.vtk_prefix, frame++);
    }
    if (o.retract || o.hold_s > 0)
      r.warnings.push_back(
          "relaxed mode: bending.retract and bending.hold_s are ignored (the curve ends at the last equilibrium)");
    if (r.unconverged_increments > 0)
      r.warnings.push_back(std::to_string(r.unconverged_increments) + " of " + std::to_string(o.increments) +
                           " increments did not reach relax_tolerance within relax_max_periods; raise "
                           "/bending/relax_max_periods or local damping");
  } else {
    const double interval = o.record_interval_m > 0 ? o.record_interval_m : o.descent_m / 200;
    const long per_record =
        std::max(1L, static_cast<long>(std::lround(interval / o.loading_speed_m_s / sim.time_step())));
    while (sim.step_count() < total) {
      sim.run_steps(std::min(per_record, total - sim.step_count()));
      keep(record());
      if (frames > 0 && !run.vtk_prefix.empty() && sim.step_count() >= (frame * total) / frames)
        core::write_vtk(sim, run.vtk_prefix, frame++);
    }
  }
  for (const auto& p : r.curve)
    if ((relaxed || p.time_s <= t_hold + 1e-12) && p.force_N > r.peak_force_N) {
      r.peak_force_N = p.force_N;
      r.displacement_at_peak_m = p.displacement_m;
      r.kinetic_over_elastic_at_peak = p.elastic_J > 0 ? p.kinetic_J / p.elastic_J : 0;
      r.force_imbalance_at_peak = imbalance(p);
    }
  r.bonds = sim.bond_count();
  r.bonds_broken = r.bonds - sim.intact_bond_count();
  r.steps = sim.step_count();
  r.wall_seconds = sim.summary().wall_seconds;
  r.cpu_seconds = static_cast<double>(std::clock() - cpu_start) / CLOCKS_PER_SEC;
  return r;
}

}  // namespace ricecal::sims
