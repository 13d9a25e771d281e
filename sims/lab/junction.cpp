#include "sims/lab/junction.hpp"


#include "sims/article_data.hpp"
#include "sims/field_table.hpp"
#include "sims/lab/detail/run_setup.hpp"
#include "sims/lab/junction_hand.hpp"
#include "sims/lab/lab_settings.hpp"
#include "sims/plant/coarse_spike.hpp"
#include "sims/plant/plant_scene.hpp"

#include "core/simulation.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace ricecal::sims {
namespace {
const std::array<Field<JunctionTestOptions>, 7> kJunctionFields{{
    {"kind", &JunctionTestOptions::kind, "", one_of("tensile|shear"),
     "the test: pull the grain off along the bond axis, or move it across"},
    {"speed_m_s", &JunctionTestOptions::speed_m_s, "m/s", above(0, 10), "clamp speed"},
    {"max_travel_m", &JunctionTestOptions::max_travel_m, "m", above(0, 0.05),
     "stop after this clamp travel if the bond has not broken"},
    {"window_low_fraction", &JunctionTestOptions::window_low_fraction, "", closed(0, 1),
     "stiffness: elastic window from this fraction of the peak force"},
    {"window_high_fraction", &JunctionTestOptions::window_high_fraction, "", closed(0, 1),
     "stiffness: elastic window up to this fraction of the peak force"},
    {"grain_stalk_on_branch", &JunctionTestOptions::grain_stalk_on_branch, "", yes_no(),
     "the threshing fast path's junction (threshing.grain_stalk_on_branch): the bond's S_n, S_t / 2"},
    {"junction_class", &JunctionTestOptions::junction_class, "", any_text(),
     "the junction tested: grain_stalk, primary_branches-rachis, rachis-primary_stalk, "
     "primary_stalks-secondary_stalks or secondary_stalks-tertiary_stalks"},
}};

const char* const kJunctionClasses =
    "grain_stalk, primary_branches-rachis, rachis-primary_stalk, primary_stalks-secondary_stalks, "
    "secondary_stalks-tertiary_stalks";

std::string block_key(const std::string& kind) { return "junction_" + kind; }

// Least-squares slope of force over travel between two fractions of the peak, before the peak.
double window_slope(const std::vector<double>& x, const std::vector<double>& y, double lo, double hi) {
  const auto peak_it = std::max_element(y.begin(), y.end());
  const double peak = *peak_it;
  const std::size_t end = static_cast<std::size_t>(peak_it - y.begin());
  double n = 0, sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i <= end; ++i) {
    if (y[i] < lo * peak || y[i] > hi * peak) continue;
    n += 1, sx += x[i], sy += y[i], sxx += x[i] * x[i], sxy += x[i] * y[i];
  }
  const double d = n * sxx - sx * sx;
  return n >= 2 && d > 0 ? (n * sxy - sx * sy) / d : 0;
}

// The stiffness divisor coarsen_spike gives the junction's bond when the grain stalk is rigid on its branch.
double coarse_spike_divisor(const PlantGeometry& plant, const JunctionGeometry& j) {
  CoarseSpikeOptions spike;
  spike.grain_stalk_on_branch = true;
  const CoarsePlant c = coarsen_spike(coarsen_stalks(plant, CoarseStalkOptions{}), spike);
  const int a = c.sphere_of_fine_sphere[j.plant_grain_stalk_sphere], b = c.sphere_of_fine_sphere[j.plant_grain_sphere];
  for (std::size_t k = 0; k < c.geometry.bonds.size(); ++k)
    if (c.geometry.bonds[k].i == std::min(a, b) && c.geometry.bonds[k].j == std::max(a, b))
      return c.bond_stiffness_divisor[k];
  throw std::logic_error("coarse_spike_divisor: the coarse spike lost the grain's bond");
}

const nlohmann::json& measured_row(const char* table, BondClass c) {
  return article_data().at("measurements").at(table).at("rows").at(name(c));
}
}  // namespace

JunctionTestOptions JunctionTestOptions::article(const std::string& kind) {
  if (kind != "tensile" && kind != "shear")
    throw Error("sims.settings.280", "/junction/kind", "'" + kind + "': use tensile or shear");
  JunctionTestOptions base;
  base.kind = kind;
  return junction_options_from_json(article_data().at("tests").at(block_key(kind)), "/junction", base);
}

std::vector<Problem> JunctionTestOptions::validate(const std::string& path) const {
  std::vector<Problem> out = validate_fields<JunctionTestOptions>(*this, path, kJunctionFields);
  const std::optional<BondClass> c = bond_class_from_name(junction_class);
  if (!c || !is_junction_class(*c))
    out.push_back({"sims.settings.283", path + "/junction_class",
                   "'" + junction_class + "' is not a junction class: use one of " + kJunctionClasses +
                       (c ? " (a structure's own bonds are tested by `tensile` and `shear`)" : "")});
  else if (grain_stalk_on_branch && *c != BondClass::grain_stalk)
    out.push_back({"sims.settings.284", path + "/grain_stalk_on_branch",
                   "true only for junction_class grain_stalk: the threshing fast path keeps " + junction_class +
                       " bonds as built (stiffness divisor 1), so leave it false"});
  if (!(window_low_fraction < window_high_fraction))
    out.push_back({"sims.settings.281", path + "/window_high_fraction",
                   format_number(window_high_fraction) + " must be greater than window_low_fraction " +
                       format_number(window_low_fraction) + " (the elastic window would be empty)"});
  return out;
}

JunctionTestOptions junction_options_from_json(const nlohmann::json& j, const std::string& path,
                                               JunctionTestOptions b) {
  read_fields<JunctionTestOptions>(j, path, kJunctionFields, b);
  return b;
}
nlohmann::json to_json(const JunctionTestOptions& o) { return write_fields<JunctionTestOptions>(o, kJunctionFields); }

nlohmann::json JunctionTestResult::responses() const {
  nlohmann::json out = {
      {"stiffness_N_m", stiffness_N_m},
      {"failure_force_N", failure_force_N},
      {"stiffness_bond_N_m", stiffness_bond_N_m},
      {"failure_bond_N", failure_bond_N},
      {"limited_by", limited_by},
      {"normal_stress_ratio_at_peak", normal_stress_ratio_at_peak},
      {"shear_stress_ratio_at_peak", shear_stress_ratio_at_peak},
      {"measured_stiffness_N_m", measured_stiffness_N_m > 0 ? nlohmann::json(measured_stiffness_N_m) : nullptr},
      {"measured_stiffness_sd_N_m", measured_stiffness_N_m > 0 ? nlohmann::json(measured_stiffness_sd_N_m) : nullptr},
      {"measured_failure_N", measured_failure_N},
      {"measured_failure_sd_N", measured_failure_sd_N},
      {"centre_distance_m", centre_distance_m},
      {"stiffness_divisor", stiffness_divisor},
      {"free_bodies", 0},
      {"loading_time_over_first_period", nullptr},
      {"bonds_broken", bonds_broken},
      {"steps", steps},
      {"time_step_s", time_step_s}};
  if (junction_class != "grain_stalk") {  // the grain junction's responses stay as they were
    out["junction_class"] = junction_class;
    out["junction_bonds"] = junction_bonds;
    out["bonds_at_peak"] = bonds_at_peak;
    out["initial_stiffness_bond_N_m"] = initial_stiffness_bond_N_m;
  }
  return out;
}

nlohmann::json JunctionTestResult::curve_json() const { return {{"displacement_m", travel_m}, {"force_N", force_N}}; }

namespace {
// The grain's one bond (header comment's formulas; kept as they were, so the grain junction's responses are unchanged).
void grain_hand(JunctionTestResult& r, const JunctionGeometry& j, const BondParameters& bp, bool tensile,
                double& fail_travel) {
  const double area = std::numbers::pi * bp.radius_m * bp.radius_m;
  const double sn = bp.normal_stiffness_pa_per_m, st = bp.shear_stiffness_pa_per_m;
  const double sigma_c = bp.critical_normal_stress_pa, tau_c = bp.critical_shear_stress_pa;
  if (tensile) {
    r.stiffness_bond_N_m = sn * area;
    r.failure_bond_N = sigma_c * area;
    r.limited_by = "tension";
    fail_travel = sigma_c / sn;
  } else {
    r.stiffness_bond_N_m = st * area;
    const double d_shear = tau_c / st, d_tension = std::sqrt(2 * j.centre_distance_m * sigma_c / sn);
    fail_travel = std::min(d_shear, d_tension);
    r.limited_by = d_shear <= d_tension ? "shear" : "tension";
    r.failure_bond_N = st * area * fail_travel;  // = tau_c A when the shear strength is reached first
    const double turn_deg = std::atan(fail_travel / j.centre_distance_m) * 180 / std::numbers::pi;
    if (turn_deg > 10)
      r.warnings.push_back("the bond turns by ~" + std::to_string(static_cast<int>(std::round(turn_deg))) +
                           " deg before it fails: failure_bond_N and stiffness_bond_N_m are small-angle formulas "
                           "and only indicate the order of the run's values");
  }
}
}  // namespace

JunctionTestResult run_junction_test(const JunctionTestOptions& o, const PlantOptions& plant, const BondTable& bonds,
                                     const MaterialSet& materials, const RunOptions& run, const ActiveEffects& effects,
                                     const ProgressObserver& progress) {
  throw_if_any(o.validate("/junction"));
  throw_if_any(run.validate());
  throw_if_any(plant.validate());
  const BondClass cls = *bond_class_from_name(o.junction_class);
  const bool grain = cls == BondClass::grain_stalk;
  // The junction is cut from the plant threshing builds: refuse a plant too large to build first.
  const PlantSize size = plant_size(plant);
  detail::check_scene_size(size.spheres, size.bonds, run, "the plant the junction is cut from",
                           "make the plant smaller (" + size.largest + ")");
  const PlantGeometry whole = build_plant(plant);
  const JunctionGeometry j = cut_junction(whole, cls);
  const PlantGeometry& g = j.geometry;
  const bool tensile = o.kind == "tensile";
  const Eigen::Vector3d dir = tensile ? j.axis : j.across;

  JunctionTestResult r;
  r.junction_class = o.junction_class;
  r.junction_bonds = r.bonds_at_peak = static_cast<int>(g.bonds.size());
  r.stiffness_divisor = o.grain_stalk_on_branch ? coarse_spike_divisor(whole, j) : 1.0;
  // Each bond's parameters as placed: the class's, the effects' hook, then the divisor (as plant_scene places a
  // coarse bond).
  std::vector<BondParameters> placed_bonds;
  for (std::size_t k = 0; k < g.bonds.size(); ++k) {
    BondParameters bp = bonds[cls];
    if (effects.has_bond_hook())
      effects.bond(BondSite{cls, 0.0, grain ? 0 : static_cast<std::uint64_t>(j.plant_bonds[k])},
                   static_cast<std::uint64_t>(run.seed), bp);
    bp.normal_stiffness_pa_per_m /= r.stiffness_divisor;
    bp.shear_stiffness_pa_per_m /= r.stiffness_divisor;
    placed_bonds.push_back(bp);
  }

  core::Scene scene;
  const SceneMaterials mats = add_materials(scene, materials, run.density_scale);
  const PlacedGeometry placed = add_geometry(
      scene, g, bonds, mats,
      [&](int body) -> std::optional<Eigen::Vector3d> {
        return body == 1 ? Eigen::Vector3d(o.speed_m_s * dir) : Eigen::Vector3d::Zero();
      },
      [&](int k, BondParameters& p) { p = placed_bonds[k]; });
  core::Simulation sim(std::move(scene), detail::core_options(run, 0.0));  // no gravity: the clamps hold the weight

  r.time_step_s = sim.time_step();
  r.centre_distance_m = j.centre_distance_m;
  double fail_travel = 0, last_failure_travel = 0;
  if (grain) {
    grain_hand(r, j, placed_bonds.front(), tensile, fail_travel);
    last_failure_travel = fail_travel;
  } else {
    std::vector<JunctionBondLine> lines;
    for (std::size_t k = 0; k < g.bonds.size(); ++k) {
      const Eigen::Vector3d to = g.spheres[g.bonds[k].j].centre - g.spheres[g.bonds[k].i].centre;
      lines.push_back({to.normalized(), to.norm(), placed_bonds[k]});
    }
    const JunctionHand h = junction_hand(lines, dir, o.max_travel_m, o.window_low_fraction, o.window_high_fraction);
    r.stiffness_bond_N_m = h.stiffness_N_m;
    r.initial_stiffness_bond_N_m = h.initial_stiffness_N_m;
    r.failure_bond_N = h.failure_N;
    r.limited_by = h.limited_by;
    fail_travel = h.peak_travel_m;
    last_failure_travel = h.last_failure_travel_m;
    if (h.turn_at_peak_deg > 10)
      r.warnings.push_back("a bond turns by ~" + std::to_string(static_cast<int>(std::round(h.turn_at_peak_deg))) +
                           " deg before the junction's peak: the junction breaks only after a large turn of its bonds "
                           "(the hand curve follows it; the parallel bond itself is a small-deflection model)");
  }
  const char* a4 = "table_A4_normal_stiffness";
  const char* a56 = tensile ? "table_A5_max_tensile_force" : "table_A6_max_shear_force";
  if (tensile) {
    r.measured_stiffness_N_m = measured_row(a4, cls).at("mean").get<double>() * 1e3;
    r.measured_stiffness_sd_N_m = measured_row(a4, cls).at("sd").get<double>() * 1e3;
  }
  r.measured_failure_N = measured_row(a56, cls).at("mean").get<double>();
  r.measured_failure_sd_N = measured_row(a56, cls).at("sd").get<double>();

  const long total = detail::step_count(o.max_travel_m / o.speed_m_s, sim.time_step(),
                                        "/junction/max_travel_m, /junction/speed_m_s and /run/time_step_s");
  detail::check_budget(
      sim, std::min(static_cast<double>(total), 3 * last_failure_travel / o.speed_m_s / sim.time_step() + 1), run,
      "raise /junction/speed_m_s or run.time_step_s");
  // ~1000 records up to the expected failure: the recorded peak is within ~0.1 % of the last intact force.
  const long per_record =
      std::max(1L, std::min(std::max(1L, total / 400),
                            detail::clamped_steps(fail_travel / 1000 / (o.speed_m_s * sim.time_step()), 1, total)));
  // Each bond's sign: +1 when its sphere i is on the held piece (the force on i is then the force against the motion).
  std::vector<double> sign;
  for (std::size_t k = 0; k < g.bonds.size(); ++k)
    sign.push_back(sim.bond(placed.bond[k]).i == placed.sphere[g.bonds[k].i] ? 1.0 : -1.0);
  double peak = -1;
  while (sim.step_count() < total) {
    sim.run_steps(per_record);
    // The force the bonds exert on the moved piece, against the clamp's motion; the largest stress ratios.
    double f = 0, sigma_ratio = -1e300, tau_ratio = 0;
    int intact = 0;
    for (std::size_t k = 0; k < g.bonds.size(); ++k) {
      const core::BondView bv = sim.bond(placed.bond[k]);
      if (!bv.intact) continue;
      ++intact;
      const Eigen::Vector3d axis = (sim.position(bv.j) - sim.position(bv.i)).normalized();
      const Eigen::Vector3d force_on_i = bv.normal_force_n * axis + bv.shear_force_n;
      f += sign[k] * force_on_i.dot(dir);
      sigma_ratio = std::max(sigma_ratio, bv.normal_stress_pa / placed_bonds[k].critical_normal_stress_pa);
      tau_ratio = std::max(tau_ratio, bv.shear_stress_pa / placed_bonds[k].critical_shear_stress_pa);
    }
    if (intact == 0) break;
    r.travel_m.push_back(o.speed_m_s * sim.time());
    r.force_N.push_back(f);
    if (f > peak) {
      peak = f;
      r.normal_stress_ratio_at_peak = sigma_ratio;
      r.shear_stress_ratio_at_peak = tau_ratio;
      r.bonds_at_peak = intact;
    }
    if (progress) progress({static_cast<double>(sim.step_count()), static_cast<double>(total), o.kind.c_str()});
  }
  if (r.force_N.empty())
    throw Error("sims.run.302", "/junction",
                std::string(grain ? "the bond broke" : "the junction's bonds broke") +
                    " before the first record (or no step ran): lower /junction/speed_m_s or "
                "run.time_step_s so that the loading is resolved");
  r.failure_force_N = *std::max_element(r.force_N.begin(), r.force_N.end());
  r.stiffness_N_m = window_slope(r.travel_m, r.force_N, o.window_low_fraction, o.window_high_fraction);
  r.bonds_broken = sim.bond_count() - sim.intact_bond_count();
  r.steps = sim.step_count();
  if (r.bonds_broken < static_cast<int>(g.bonds.size()))
    r.warnings.push_back(grain ? "the bond did not break within /junction/max_travel_m; failure_force_N is the force at "
                                 "the end of the travel"
                               : "not every bond of the junction broke within /junction/max_travel_m; "
                                 "failure_force_N is the largest force recorded");
  if (!run.csv_path.empty()) detail::write_travel_force_csv(run.csv_path, r.travel_m, r.force_N);
  return r;
}

std::vector<std::string> junction_test_fields() { return describe_fields<JunctionTestOptions>(kJunctionFields); }

nlohmann::json junction_test_defaults(const std::string& kind) {
  nlohmann::json d = lab_defaults("junction-" + kind);
  d["junction"] = to_json(JunctionTestOptions::article(kind));
  return d;
}

nlohmann::json run_junction_test_settings(const std::string& kind, const nlohmann::json& s,
                                          const ProgressObserver& progress) {
  const std::string test = "junction-" + kind;
  const LabSettings c = read_lab_settings(s, test, "junction");
  JunctionTestOptions o = JunctionTestOptions::article(kind);
  if (s.contains("junction")) o = junction_options_from_json(s["junction"], "/junction", o);
  if (o.kind != kind)
    throw Error("sims.settings.115", "/junction/kind",
                "'" + o.kind + "' in the " + test + " test's block; give \"" + kind + "\" or leave the key out");
  const JunctionTestResult r = run_junction_test(o, c.plant, c.bonds, c.materials, c.run, c.effects, progress);
  nlohmann::json out = lab_result(test, r.responses(), c, r.warnings);
  out["curve"] = r.curve_json();
  return out;
}

}  // namespace ricecal::sims
