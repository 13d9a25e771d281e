#include "sims/lab/threshing.hpp"

#include "sims/lab/detail/run_setup.hpp"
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
#include <chrono>
#include <cmath>
#include <ctime>
#include <numbers>
#include <numeric>
#include <random>

namespace ricecal::sims {
namespace {
constexpr double kG = 9.81;

int find(std::vector<int>& parent, int a) {
  while (parent[a] != a) a = parent[a] = parent[parent[a]];
  return a;
}
}  // namespace

int detached_grains(int bodies, const std::vector<int>& grains, const std::vector<int>& roots,
                    const std::vector<std::pair<int, int>>& links) {
  std::vector<int> parent(bodies);
  std::iota(parent.begin(), parent.end(), 0);
  for (auto [a, b] : links) parent[find(parent, a)] = find(parent, b);
  std::vector<char> rooted(bodies, 0);
  for (int r : roots) rooted[find(parent, r)] = 1;
  int n = 0;
  for (int g : grains) n += rooted[find(parent, g)] ? 0 : 1;
  return n;
}

double free_swing_time_s(double L, double release, double contact, double g) {
  const double k = std::sin(0.5 * release);
  const double psi_c = std::asin(std::clamp(std::sin(0.5 * contact) / k, -1.0, 1.0));
  // Composite Simpson on a smooth integrand (k < 1 for release < 180 deg).
  const int n = 2000;
  const double h = (0.5 * std::numbers::pi - psi_c) / n;
  auto f = [k](double psi) { return 1.0 / std::sqrt(1.0 - k * k * std::sin(psi) * std::sin(psi)); };
  double sum = f(psi_c) + f(0.5 * std::numbers::pi);
  for (int i = 1; i < n; ++i) sum += (i % 2 ? 4.0 : 2.0) * f(psi_c + i * h);
  return std::sqrt(L / g) * sum * h / 3.0;
}

nlohmann::json ThreshingResult::responses() const {
  return {{"threshing_rate_pct", threshing_rate_pct},
          {"threshed", threshed},
          {"grains", grains},
          {"impact_speed_m_s", impact_speed_m_s},
          {"pendulum_angle_start_deg", pendulum_angle_start_deg},
          {"pendulum_angle_end_deg", pendulum_angle_end_deg},
          {"bonds_broken", bonds_broken},
          {"steps", steps},
          {"time_step_s", time_step_s},
          {"physical_stable_step_s", physical_stable_step_s},
          {"step_limited_by", step_limited_by},
          {"rings_per_body", rings_per_body},
          {"grain_stalk_density_scale", grain_stalk_density_scale},
          {"pendulum_energy_transfer_pct", pendulum_energy_transfer_pct},
          {"bodies", bodies},
          {"spheres_in_scene", spheres_in_scene},
          {"bonds", bond_count},
          {"free_swing_s", free_swing_s},
          {"simulated_s", simulated_s},
          {"total_time_s", total_time_s},
          {"step_limiting_bodies", step_limiting_bodies},
          {"branch_spheres_per_body", branch_spheres_per_body},
          {"rachis_spheres_per_body", rachis_spheres_per_body},
          {"grain_stalk_on_branch", grain_stalk_on_branch},
          {"twist_inertia_scale", twist_inertia_scale},
          {"grain_bond_peak_normal_stress_median_Pa", grain_bond_peak_normal_stress_median_Pa},
          {"grain_bond_peak_shear_stress_median_Pa", grain_bond_peak_shear_stress_median_Pa},
          {"grain_bond_peak_normal_stress_max_Pa", grain_bond_peak_normal_stress_max_Pa},
          {"grain_bond_peak_shear_stress_max_Pa", grain_bond_peak_shear_stress_max_Pa},
          {"timing", {{"cpu_s", cpu_s}, {"wall_s", wall_s}}}};
}

ThreshingResult run_threshing(const ThreshingOptions& o, const PlantOptions& plant, const BondTable& bonds,
                              const MaterialSet& materials, const RunOptions& run, int held_rings) {
  throw_if_any(o.validate());
  throw_if_any(run.validate());
  throw_if_any(bonds.validate());
  if (run.density_scale != 1)
    throw Error("sims.settings.250", "/run/density_scale",
                "density scaling changes an impact's dynamics; use 1 for threshing");
  if (run.damping != "none")
    throw Error("sims.settings.251", "/run/damping", "local damping must be off for the impact test; use \"none\"");
  const PlantGeometry one = build_plant(plant);
  // Plants side by side along the hinge axis (x), each shifted by a seeded jitter.
  std::mt19937_64 rng(static_cast<std::uint64_t>(run.seed));
  std::uniform_real_distribution<double> jitter(-o.placement_jitter_m, o.placement_jitter_m);
  PlantGeometry fine;
  for (int k = 0; k < o.plants; ++k) {
    const double x = (k - 0.5 * (o.plants - 1)) * o.plant_spacing_m;
    fine.append(one, Eigen::Vector3d(x + jitter(rng), jitter(rng), 0));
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
  const CoarsePlant coarse = coarsen_spike(coarsen_stalks(fine, co), so);
  const PlantGeometry& g = coarse.geometry;
  // Held: the bodies holding the lowest `held_rings` rings of each plant's tertiary stalk.
  std::vector<int> roots;
  std::vector<char> held(g.bodies.size(), 0);
  for (int b = 0; b < static_cast<int>(g.bodies.size()); ++b)
    if (g.bodies[b].part == Part::tertiary_stalk && g.bodies[b].index_in_part < held_rings)
      held[b] = 1, roots.push_back(b);

  core::Scene scene;
  const SceneMaterials mats = add_materials(scene, materials, 1.0, o.grain_stalk_density_scale);
  const PlacedGeometry placed = add_geometry(scene, coarse, bonds, mats, [&](int b) -> std::optional<Eigen::Vector3d> {
    if (held[b]) return Eigen::Vector3d::Zero();
    return std::nullopt;
  });

  // Strike height: middle of the spike unless given.
  double spike_lo = 1e300, spike_hi = -1e300, reach = 0;
  for (const auto& s : g.spheres) {
    const Part p = g.bodies[s.body].part;
    if (p == Part::rachis || p == Part::primary_branch || p == Part::grain || p == Part::grain_stalk) {
      spike_lo = std::min(spike_lo, s.centre.z());
      spike_hi = std::max(spike_hi, s.centre.z());
      reach = std::max(reach, -s.centre.y() + s.radius_m);  // extent toward the pendulum (-y)
    }
  }
  const double z_strike = o.strike_height_m > 0 ? o.strike_height_m : 0.5 * (spike_lo + spike_hi);
  const double L = o.arm_length_m, rh = o.head_radius_m;
  const double head_len = o.plants * o.plant_spacing_m + 0.06;
  core::HingedBody h;
  h.name = "pendulum";
  h.hinge_point = core::Vec3(0, 0, z_strike + L);
  h.axis = core::Vec3::UnitX();
  h.mass_kg = o.pendulum_mass_kg;
  h.centre_of_mass = core::Vec3(0, 0, z_strike);
  h.material = mats.steel;
  h.shapes = {core::Cylinder{core::Vec3(-0.5 * head_len, 0, z_strike), core::Vec3::UnitX(), head_len, rh, false}};
  // Start just before contact (0.1 mm gap) with the swing's angular velocity.
  const double y_contact = -(reach + rh + 1e-4);
  const double theta_c = std::asin(std::clamp(y_contact / L, -1.0, 1.0));  // negative: on the -y side
  const double theta0 = o.release_angle_deg * std::numbers::pi / 180;
  ThreshingResult r;
  if (std::abs(theta_c) >= theta0) {
    r.warnings.push_back("the pendulum released at " + std::to_string(o.release_angle_deg) +
                         " deg does not reach the spike");
  }
  const double omega = std::sqrt(std::max(0.0, 2 * kG * (std::cos(theta_c) - std::cos(theta0)) / L));
  if (std::abs(theta_c) < theta0) r.free_swing_s = free_swing_time_s(L, theta0, std::abs(theta_c), kG);
  r.simulated_s = o.contact_phase_s > 0 ? o.contact_phase_s : o.duration_s - r.free_swing_s;
  if (!(r.simulated_s > 0))
    throw Error("sims.settings.228", "/threshing/duration_s",
                std::to_string(o.duration_s) +
                    " s after release ends before the pendulum reaches the spike (free swing " +
                    std::to_string(r.free_swing_s) +
                    " s); give a longer duration_s, or contact_phase_s > 0 to simulate a fixed time from contact");
  h.initial_angle_rad = theta_c;
  h.initial_angular_velocity_rad_s = omega;
  scene.add_hinged_body(h);
  r.impact_speed_m_s = omega * L;
  r.pendulum_angle_start_deg = theta_c * 180 / std::numbers::pi;

  r.rings_per_body = o.rings_per_body;
  r.branch_spheres_per_body = o.branch_spheres_per_body;
  r.rachis_spheres_per_body = o.rachis_spheres_per_body;
  r.grain_stalk_on_branch = o.grain_stalk_on_branch;
  r.twist_inertia_scale = o.twist_inertia_scale;
  {
    const std::vector<BodyStepLimit> limits = body_step_limits(scene, g, placed);
    for (std::size_t k = 0; k < std::min<std::size_t>(3, limits.size()); ++k)
      r.step_limiting_bodies.push_back(limits[k].describe());
  }
  r.grain_stalk_density_scale = o.grain_stalk_density_scale;
  r.bodies = static_cast<int>(g.bodies.size());
  r.spheres_in_scene = scene.sphere_count();
  r.bond_count = scene.bond_count();
  core::SimulationOptions sim_options = detail::core_options(run);
  sim_options.skin_m =
      o.neighbour_skin_m;  // 0 = core's default; only the rebuild count changes, not the contacts found
  core::Simulation sim(std::move(scene), sim_options);
  r.time_step_s = sim.time_step();
  r.step_limited_by = sim.time_step_estimate().limited_by;
  r.physical_stable_step_s = detail::physical_stable_step(sim, 1.0);
  if (o.grain_stalk_density_scale != 1 || o.twist_inertia_scale != 1) {
    // The stable step of the unaccelerated model: the same scene at the physical grain-stalk density and inertia.
    CoarsePlant unscaled = coarse;
    std::fill(unscaled.body_inertia_scale.begin(), unscaled.body_inertia_scale.end(), 1.0);
    core::Scene physical;
    const SceneMaterials pm = add_materials(physical, materials, 1.0, 1.0);
    add_geometry(physical, unscaled, bonds, pm, [&](int b) -> std::optional<Eigen::Vector3d> {
      if (held[b]) return Eigen::Vector3d::Zero();
      return std::nullopt;
    });
    r.physical_stable_step_s =
        core::estimate_time_step(physical, detail::core_options(run).max_rayleigh_fraction).stable_s;
  }
  if (o.twist_inertia_scale != 1)
    r.warnings.push_back("twist inertia x " + std::to_string(o.twist_inertia_scale) +
                         " (smallest principal moment of elongated bodies): an acceleration; checked against the fine "
                         "spike (sims/README.md)");
  if (o.grain_stalk_density_scale != 1)
    r.warnings.push_back(
        "grain-stalk density x " + std::to_string(o.grain_stalk_density_scale) +
        ": an acceleration; compare threshing_rate_pct and pendulum_energy_transfer_pct with a run at another scale");

  detail::check_article_step(r.warnings, o.article_time_step_s, sim, 1.0);
  const long total = static_cast<long>(std::ceil(r.simulated_s / sim.time_step()));
  detail::check_budget(sim, total, run,
                       "shorten threshing.duration_s (the strike itself lasts milliseconds), use 1 plant, or shorten "
                       "the stalks (plant.*_stalk.rings and length_m)");
  // The grain bonds (class grain_stalk) of each grain, for their peak stresses.
  const std::vector<int> grains = g.bodies_of(Part::grain);
  std::vector<std::vector<core::BondId>> grain_bonds(grains.size());
  {
    std::vector<int> grain_index(g.bodies.size(), -1), grain_of_stalk(g.spheres.size(), -1);
    for (std::size_t k = 0; k < grains.size(); ++k) grain_index[grains[k]] = static_cast<int>(k);
    for (const GeometryBond& b : g.bonds)  // grain stalk sphere -> its grain
      if (b.bond_class == BondClass::grain_stalk) {
        if (grain_index[g.spheres[b.j].body] >= 0) grain_of_stalk[b.i] = grain_index[g.spheres[b.j].body];
        if (grain_index[g.spheres[b.i].body] >= 0) grain_of_stalk[b.j] = grain_index[g.spheres[b.i].body];
      }
    for (std::size_t k = 0; k < g.bonds.size(); ++k) {
      const GeometryBond& b = g.bonds[k];
      if (b.bond_class != BondClass::grain_stalk) continue;
      const int gi = grain_of_stalk[b.i] >= 0 ? grain_of_stalk[b.i] : grain_of_stalk[b.j];
      if (gi >= 0) grain_bonds[gi].push_back(placed.bond[k]);
    }
  }
  std::vector<double> peak_sigma(grains.size(), 0.0), peak_tau(grains.size(), 0.0);
  auto sample = [&] {
    for (std::size_t k = 0; k < grains.size(); ++k)
      for (core::BondId b : grain_bonds[k]) {
        const core::BondView v = sim.bond(b);
        if (!v.intact) continue;
        peak_sigma[k] = std::max(peak_sigma[k], v.normal_stress_pa);
        peak_tau[k] = std::max(peak_tau[k], v.shear_stress_pa);
      }
  };
  const int frames = run.vtk_frames;
  const long frame_steps = frames > 0 ? std::max(1L, total / frames) : total;
  const long sample_steps = std::max(1L, static_cast<long>(std::lround(o.stress_sample_interval_s / sim.time_step())));
  int frame = 0;
  const std::clock_t cpu0 = std::clock();
  const auto wall0 = std::chrono::steady_clock::now();
  while (sim.step_count() < total) {
    const long to_frame = frame_steps - sim.step_count() % frame_steps;
    sim.run_steps(std::min({sample_steps, to_frame, total - sim.step_count()}));
    sample();
    if (frames > 0 && !run.vtk_prefix.empty() && (sim.step_count() % frame_steps == 0 || sim.step_count() == total))
      core::write_vtk(sim, run.vtk_prefix, frame++);
  }
  auto median = [](std::vector<double> v) {
    if (v.empty()) return 0.0;
    std::sort(v.begin(), v.end());
    return v.size() % 2 ? v[v.size() / 2] : 0.5 * (v[v.size() / 2 - 1] + v[v.size() / 2]);
  };
  r.grain_bond_peak_normal_stress_median_Pa = median(peak_sigma);
  r.grain_bond_peak_shear_stress_median_Pa = median(peak_tau);
  r.grain_bond_peak_normal_stress_max_Pa =
      peak_sigma.empty() ? 0.0 : *std::max_element(peak_sigma.begin(), peak_sigma.end());
  r.grain_bond_peak_shear_stress_max_Pa = peak_tau.empty() ? 0.0 : *std::max_element(peak_tau.begin(), peak_tau.end());
  r.cpu_s = static_cast<double>(std::clock() - cpu0) / CLOCKS_PER_SEC;
  r.wall_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - wall0).count();
  r.simulated_s = static_cast<double>(sim.step_count()) * sim.time_step();
  r.total_time_s = r.free_swing_s + r.simulated_s;
  std::vector<std::pair<int, int>> links;
  for (std::size_t b = 0; b < g.bonds.size(); ++b)
    if (sim.bond(placed.bond[b]).intact) links.emplace_back(g.spheres[g.bonds[b].i].body, g.spheres[g.bonds[b].j].body);
  r.grains = static_cast<int>(grains.size());
  r.threshed = detached_grains(static_cast<int>(g.bodies.size()), grains, roots, links);
  r.threshing_rate_pct = r.grains > 0 ? 100.0 * r.threshed / r.grains : 0;
  r.pendulum_angle_end_deg = sim.hinged_angle(0) * 180 / std::numbers::pi;
  // Mechanical energy of the point-mass pendulum, 1/2 m L^2 w^2 + m g L (1 - cos theta): the share it gave to the plant.
  auto energy = [&](double w, double th) {
    return 0.5 * o.pendulum_mass_kg * L * L * w * w + o.pendulum_mass_kg * kG * L * (1 - std::cos(th));
  };
  const double e0 = energy(omega, theta_c);
  r.pendulum_energy_transfer_pct =
      e0 > 0 ? 100.0 * (e0 - energy(sim.hinged_angular_velocity(0), sim.hinged_angle(0))) / e0 : 0.0;
  r.bonds_broken = sim.bond_count() - sim.intact_bond_count();
  r.steps = sim.step_count();
  return r;
}

}  // namespace ricecal::sims
