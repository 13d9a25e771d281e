#include "sims/lab/test_options.hpp"

#include "sims/article_data.hpp"
#include "sims/detail/checks.hpp"
#include "sims/detail/json_fields.hpp"
#include "sims/plant/bond_classes.hpp"

#include <algorithm>
#include <array>
#include <cmath>

namespace ricecal::sims {
namespace {
using detail::Field;
using detail::num;

const std::array<Field<RunOptions>, 12> kRunFields{{
    {"time_step_s", &RunOptions::time_step_s, "explicit time step (s); 0 = time_step_fraction x stable step"},
    {"time_step_fraction", &RunOptions::time_step_fraction, "fraction of the stable step, (0, 1]"},
    {"damping", &RunOptions::damping, "\"none\" or \"local\" (quasi-static tests only)"},
    {"rolling_model", &RunOptions::rolling_model, "\"cdt\" (EDEM standard) or \"epsd\""},
    {"local_damping", &RunOptions::local_damping, "local damping alpha, [0, 1)"},
    {"density_scale", &RunOptions::density_scale, "mass scaling for quasi-static tests (gravity divided by it)"},
    {"threads", &RunOptions::threads, "OpenMP threads inside the run"},
    {"seed", &RunOptions::seed, "seed varying the run"},
    {"csv_path", &RunOptions::csv_path, "write the response curve as CSV here"},
    {"vtk_prefix", &RunOptions::vtk_prefix, "write VTK snapshots with this prefix"},
    {"vtk_frames", &RunOptions::vtk_frames, "number of VTK snapshots"},
    {"max_bond_steps", &RunOptions::max_bond_steps, "refuse runs costing more bonds x steps"},
}};
const std::array<Field<BendingOptions>, 20> kBendingFields{{
    {"stalk", &BendingOptions::stalk, "primary_stalk | secondary_stalk | tertiary_stalk"},
    {"sample_length_m", &BendingOptions::sample_length_m, "sample length (m), a whole number of ring pitches"},
    {"span_m", &BendingOptions::span_m, "distance between the supports (m)"},
    {"support_radius_m", &BendingOptions::support_radius_m, "support cylinder radius (m)"},
    {"probe_radius_m", &BendingOptions::probe_radius_m, "probe cylinder radius (m)"},
    {"probe_start_gap_m", &BendingOptions::probe_start_gap_m, "gap between probe and sample at t = 0 (m)"},
    {"loading_speed_m_s", &BendingOptions::loading_speed_m_s, "probe descent speed (m/s)"},
    {"descent_m", &BendingOptions::descent_m, "probe travel after contact (m)"},
    {"retract_speed_m_s", &BendingOptions::retract_speed_m_s, "probe retraction speed (m/s)"},
    {"retract", &BendingOptions::retract, "simulate the retraction"},
    {"hold_s", &BendingOptions::hold_s, "hold at full descent before retracting (s)"},
    {"rings_per_body", &BendingOptions::rings_per_body, "coarse stalk: rings per rigid body (1 = ring-resolved)"},
    {"record_interval_m", &BendingOptions::record_interval_m, "probe travel between curve points (m); 0 = descent/200"},
    {"article_time_step_s", &BendingOptions::article_time_step_s, "the article's time step, checked and reported (s)"},
    {"neighbour_skin_m", &BendingOptions::neighbour_skin_m,
     "Verlet skin of the neighbour lists (m); 0 = core default (0.1 x smallest sphere diameter)"},
    {"ramp_m", &BendingOptions::ramp_m, "probe travel (m, gap included) of a linear speed ramp at the start; 0 = none"},
    {"mode", &BendingOptions::mode, "\"explicit\" (continuous descent) or \"relaxed\" (equilibrium increments)"},
    {"increments", &BendingOptions::increments, "relaxed: equal probe increments over the descent"},
    {"relax_tolerance", &BendingOptions::relax_tolerance,
     "relaxed: force residual and kinetic/elastic ending an increment"},
    {"relax_max_periods", &BendingOptions::relax_max_periods,
     "relaxed: hold budget per increment (first bending periods)"},
}};
const std::array<Field<ThreshingOptions>, 20> kThreshingFields{{
    {"pendulum_mass_kg", &ThreshingOptions::pendulum_mass_kg, "pendulum mass (kg)"},
    {"arm_length_m", &ThreshingOptions::arm_length_m, "hinge to head centre (m)"},
    {"release_angle_deg", &ThreshingOptions::release_angle_deg, "release angle from the vertical (deg), (0, 90]"},
    {"head_radius_m", &ThreshingOptions::head_radius_m, "striking head radius (m)"},
    {"strike_height_m", &ThreshingOptions::strike_height_m, "strike height above the plant base (m); 0 = spike middle"},
    {"plants", &ThreshingOptions::plants, "plants per run (1 or 2)"},
    {"plant_spacing_m", &ThreshingOptions::plant_spacing_m, "distance between two plants (m)"},
    {"duration_s", &ThreshingOptions::duration_s,
     "time after release (s); the free swing to contact is exact (not integrated), the rest simulated"},
    {"contact_phase_s", &ThreshingOptions::contact_phase_s,
     "> 0: simulate this long from just before contact instead of up to duration_s (s)"},
    {"placement_jitter_m", &ThreshingOptions::placement_jitter_m, "seed-driven random shift of each plant (m)"},
    {"article_time_step_s", &ThreshingOptions::article_time_step_s, "the article's time step (s)"},
    {"rings_per_body", &ThreshingOptions::rings_per_body, "coarse stalk: rings per rigid body (1 = ring-resolved)"},
    {"stalk_contact_bonded_rings_only", &ThreshingOptions::stalk_contact_bonded_rings_only,
     "coarse stalk: only the bonded boundary rings touch"},
    {"grain_stalk_density_scale", &ThreshingOptions::grain_stalk_density_scale,
     "grain-stalk density x this (acceleration; check at two values)"},
    {"neighbour_skin_m", &ThreshingOptions::neighbour_skin_m,
     "Verlet skin of the neighbour lists (m); 0 = core default (0.1 x smallest sphere diameter)"},
    {"stress_sample_interval_s", &ThreshingOptions::stress_sample_interval_s,
     "grain-bond stresses sampled this often for their peaks (s)"},
    {"branch_spheres_per_body", &ThreshingOptions::branch_spheres_per_body,
     "coarse spike: branch spheres per rigid segment (1 = resolved)"},
    {"rachis_spheres_per_body", &ThreshingOptions::rachis_spheres_per_body,
     "coarse spike: rachis spheres per rigid segment (1 = resolved)"},
    {"grain_stalk_on_branch", &ThreshingOptions::grain_stalk_on_branch,
     "coarse spike: grain stalk rigid on its branch; grain-stalk - grain bond (S/2) kept"},
    {"twist_inertia_scale", &ThreshingOptions::twist_inertia_scale,
     "smallest principal moment of elongated bodies (segments, coarse stalk bodies) x this, capped at the middle one "
     "(acceleration)"},
}};
const std::array<Field<StackOptions>, 19> kStackFields{{
    {"kind", &StackOptions::kind, "grain-grain | stalk-stalk | grain-stalk"},
    {"tube_diameter_m", &StackOptions::tube_diameter_m, "grain-grain: tube inner diameter (m)"},
    {"tube_height_m", &StackOptions::tube_height_m, "grain-grain: tube height (m)"},
    {"box_length_m", &StackOptions::box_length_m, "box: inner length (m)"},
    {"box_width_m", &StackOptions::box_width_m, "box: inner width (m)"},
    {"box_height_m", &StackOptions::box_height_m, "box: inner height (m)"},
    {"grains", &StackOptions::grains, "grains to fill in"},
    {"particle", &StackOptions::particle, "grains are: grain (5-sphere clump) | sphere"},
    {"sphere_diameter_m", &StackOptions::sphere_diameter_m, "particle sphere: diameter (m)"},
    {"segments", &StackOptions::segments, "stalk segments to fill in"},
    {"segment_length_m", &StackOptions::segment_length_m, "stalk segment length (m)"},
    {"stalk", &StackOptions::stalk, "stalk of the segments"},
    {"lift_speed_m_s", &StackOptions::lift_speed_m_s, "lifting speed (m/s)"},
    {"fill", &StackOptions::fill,
     "packed (lattice) | factory (seeded random insertion above factory_height_m, all at t = 0)"},
    {"factory_height_m", &StackOptions::factory_height_m, "factory release height (m)"},
    {"factory_rate_per_s", &StackOptions::factory_rate_per_s,
     "the article's factory rate (particles/s); recorded, not reproduced"},
    {"lift_start_s", &StackOptions::lift_start_s, "lifting starts at (s)"},
    {"duration_s", &StackOptions::duration_s, "total simulated time (s)"},
    {"article_time_step_s", &StackOptions::article_time_step_s, "the article's time step (s)"},
}};
const std::array<Field<SampleTestOptions>, 6> kSampleFields{{
    {"kind", &SampleTestOptions::kind, "tensile | shear"},
    {"structure", &SampleTestOptions::structure, "Table A7 row of a member (primary_stalks, rachis, ...)"},
    {"sample_length_m", &SampleTestOptions::sample_length_m, "sample length (m)"},
    {"speed_m_s", &SampleTestOptions::speed_m_s, "clamp or blade speed (m/s)"},
    {"blade_thickness_m", &SampleTestOptions::blade_thickness_m, "shear blade thickness (m)"},
    {"max_strain", &SampleTestOptions::max_strain, "tensile: stop after this strain if nothing broke"},
}};

bool is_stalk(const std::string& s) { return s == "primary_stalk" || s == "secondary_stalk" || s == "tertiary_stalk"; }

void check_article_step(std::vector<Problem>& out, const std::string& path, double dt) {
  detail::require_non_negative(out, path, dt, "give the article's step or 0");
}
}  // namespace

std::vector<Problem> RunOptions::validate(const std::string& path) const {
  std::vector<Problem> out;
  detail::require_non_negative(out, path + "/time_step_s", time_step_s,
                               "give a step in seconds, or 0 for the automatic stable step");
  detail::require_range(out, path + "/time_step_fraction", time_step_fraction, 1e-6, 1.0);
  if (damping != "none" && damping != "local")
    out.push_back(
        {"sims.settings.201", path + "/damping", "'" + damping + "' is not a damping; use \"none\" or \"local\""});
  detail::require_range(out, path + "/local_damping", local_damping, 0.0, 0.99);
  if (rolling_model != "cdt" && rolling_model != "epsd")
    out.push_back({"sims.settings.202", path + "/rolling_model",
                   "'" + rolling_model + "' is not a rolling model; use \"cdt\" or \"epsd\""});
  detail::require_range(out, path + "/density_scale", density_scale, 1.0, 1e12);
  detail::require_count(out, path + "/threads", threads, 0, "thread count");
  detail::require_count(out, path + "/vtk_frames", vtk_frames, 0, "frame count");
  detail::require_positive(out, path + "/max_bond_steps", max_bond_steps);
  return out;
}

BendingOptions BendingOptions::article() {
  static const BendingOptions o =
      bending_options_from_json(article_data().at("tests").at("bending"), "/bending", BendingOptions{});
  return o;
}

int BendingOptions::rings(const PlantOptions& plant) const {
  if (!is_stalk(stalk)) return 0;
  return static_cast<int>(std::lround(sample_length_m / plant.stalk(stalk).pitch_m()));
}

std::vector<Problem> BendingOptions::validate(const PlantOptions& plant, const std::string& path) const {
  std::vector<Problem> out;
  if (!is_stalk(stalk)) {
    out.push_back({"sims.settings.210", path + "/stalk",
                   "'" + stalk + "' is not a stalk; use primary_stalk, secondary_stalk or tertiary_stalk"});
    return out;
  }
  detail::require_positive(out, path + "/sample_length_m", sample_length_m);
  detail::require_positive(out, path + "/span_m", span_m);
  detail::require_positive(out, path + "/support_radius_m", support_radius_m);
  detail::require_positive(out, path + "/probe_radius_m", probe_radius_m);
  detail::require_non_negative(out, path + "/probe_start_gap_m", probe_start_gap_m);
  detail::require_positive(out, path + "/loading_speed_m_s", loading_speed_m_s);
  detail::require_positive(out, path + "/descent_m", descent_m);
  detail::require_positive(out, path + "/retract_speed_m_s", retract_speed_m_s);
  detail::require_non_negative(out, path + "/record_interval_m", record_interval_m);
  detail::require_non_negative(out, path + "/hold_s", hold_s);
  check_article_step(out, path + "/article_time_step_s", article_time_step_s);
  detail::require_non_negative(out, path + "/ramp_m", ramp_m);
  detail::require_non_negative(out, path + "/neighbour_skin_m", neighbour_skin_m);
  if (std::isfinite(ramp_m) && ramp_m > probe_start_gap_m + descent_m)
    out.push_back({"sims.settings.217", path + "/ramp_m",
                   num(ramp_m) + " m exceeds the probe's travel " + num(probe_start_gap_m + descent_m) +
                       " m (gap + descent); shorten the ramp"});
  if (mode != "explicit" && mode != "relaxed")
    out.push_back(
        {"sims.settings.215", path + "/mode", "'" + mode + "' is not a bending mode; use \"explicit\" or \"relaxed\""});
  detail::require_count(out, path + "/increments", increments, 1, "increment count");
  detail::require_range(out, path + "/relax_tolerance", relax_tolerance, 1e-9, 0.5, "");
  detail::require_positive(out, path + "/relax_max_periods", relax_max_periods);
  if (!out.empty()) return out;
  if (span_m >= sample_length_m)
    out.push_back({"sims.settings.211", path + "/span_m",
                   num(span_m) + " m exceeds sample length " + num(sample_length_m) +
                       " m; shorten the span or lengthen the sample"});
  const double pitch = plant.stalk(stalk).pitch_m();
  const int n = rings(plant);
  if (std::abs(n * pitch - sample_length_m) > 1e-3 * pitch)
    out.push_back({"sims.settings.212", path + "/sample_length_m",
                   num(sample_length_m) + " m is not a whole number of ring pitches (" + num(pitch) + " m) of the " +
                       stalk + "; use " + num(n * pitch) + " m (" + std::to_string(n) + " rings)"});
  if (n < 3) out.push_back({"sims.settings.213", path + "/sample_length_m", "the sample needs at least 3 rings"});
  if (rings_per_body < 1 || (n > 0 && n % std::max(1, rings_per_body) != 0))
    out.push_back({"sims.settings.214", path + "/rings_per_body",
                   std::to_string(rings_per_body) + " does not divide the sample's " + std::to_string(n) +
                       " rings; use a divisor of it"});
  return out;
}

ThreshingOptions ThreshingOptions::article() {
  static const ThreshingOptions o =
      threshing_options_from_json(article_data().at("tests").at("threshing"), "/threshing", ThreshingOptions{});
  return o;
}

std::vector<Problem> ThreshingOptions::validate(const std::string& path) const {
  std::vector<Problem> out;
  detail::require_positive(out, path + "/pendulum_mass_kg", pendulum_mass_kg);
  detail::require_positive(out, path + "/arm_length_m", arm_length_m);
  if (std::isfinite(release_angle_deg) && release_angle_deg < 0)
    out.push_back({"sims.settings.220", path + "/release_angle_deg",
                   num(release_angle_deg) + " deg is negative; give the angle from the vertical in (0, 90]"});
  else
    detail::require_range(out, path + "/release_angle_deg", release_angle_deg, 1e-6, 90.0, " deg");
  detail::require_positive(out, path + "/head_radius_m", head_radius_m);
  detail::require_non_negative(out, path + "/strike_height_m", strike_height_m);
  if (plants != 1 && plants != 2)
    out.push_back({"sims.settings.221", path + "/plants", std::to_string(plants) + " plants: use 1 or 2"});
  detail::require_non_negative(out, path + "/plant_spacing_m", plant_spacing_m);
  detail::require_positive(out, path + "/duration_s", duration_s);
  detail::require_non_negative(out, path + "/placement_jitter_m", placement_jitter_m);
  check_article_step(out, path + "/article_time_step_s", article_time_step_s);
  if (rings_per_body < 1)
    out.push_back({"sims.settings.222", path + "/rings_per_body",
                   std::to_string(rings_per_body) + " must be at least 1 (1 = ring-resolved)"});
  if (!(grain_stalk_density_scale >= 1) || !std::isfinite(grain_stalk_density_scale))
    out.push_back({"sims.settings.223", path + "/grain_stalk_density_scale",
                   num(grain_stalk_density_scale) + " must be a finite number >= 1 (1 = physical density)"});
  detail::require_non_negative(out, path + "/contact_phase_s", contact_phase_s);
  detail::require_positive(out, path + "/stress_sample_interval_s", stress_sample_interval_s);
  detail::require_non_negative(out, path + "/neighbour_skin_m", neighbour_skin_m);
  if (branch_spheres_per_body < 1)
    out.push_back({"sims.settings.224", path + "/branch_spheres_per_body",
                   std::to_string(branch_spheres_per_body) + " must be at least 1 (1 = resolved chain)"});
  if (rachis_spheres_per_body < 1)
    out.push_back({"sims.settings.225", path + "/rachis_spheres_per_body",
                   std::to_string(rachis_spheres_per_body) + " must be at least 1 (1 = resolved chain)"});
  if (!(twist_inertia_scale >= 1) || !std::isfinite(twist_inertia_scale))
    out.push_back({"sims.settings.226", path + "/twist_inertia_scale",
                   num(twist_inertia_scale) + " must be a finite number >= 1 (1 = physical inertia)"});
  if (grain_stalk_on_branch && grain_stalk_density_scale != 1)
    out.push_back(
        {"sims.settings.227", path + "/grain_stalk_density_scale",
         "with grain_stalk_on_branch the grain stalks are part of their branch (no grain-stalk body to scale); use 1"});
  return out;
}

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
  std::vector<Problem> out;
  const bool tube = kind == "grain-grain";
  if (kind != "grain-grain" && kind != "stalk-stalk" && kind != "grain-stalk") {
    out.push_back({"sims.settings.230", path + "/kind",
                   "'" + kind + "' is not a stack test; use grain-grain, stalk-stalk or grain-stalk"});
    return out;
  }
  if (tube) {
    detail::require_positive(out, path + "/tube_diameter_m", tube_diameter_m);
    detail::require_positive(out, path + "/tube_height_m", tube_height_m);
    detail::require_count(out, path + "/grains", grains, 1, "grain count");
    if (particle != "grain" && particle != "sphere")
      out.push_back({"sims.settings.235", path + "/particle", "'" + particle + "': use \"grain\" or \"sphere\""});
    detail::require_positive(out, path + "/sphere_diameter_m", sphere_diameter_m);
    const double size = particle == "sphere" ? sphere_diameter_m : plant.grain.length_m;
    if (tube_diameter_m > 0 && std::isfinite(size) && size > tube_diameter_m)
      out.push_back({"sims.settings.236", path + "/tube_diameter_m",
                     num(tube_diameter_m) + " m is narrower than a particle (" + num(size) +
                         " m); make the tube wider than the particles"});
  } else {
    detail::require_positive(out, path + "/box_length_m", box_length_m);
    detail::require_positive(out, path + "/box_width_m", box_width_m);
    detail::require_positive(out, path + "/box_height_m", box_height_m);
    detail::require_count(out, path + "/segments", segments, kind == "stalk-stalk" ? 1 : 0, "segment count");
    detail::require_count(out, path + "/grains", grains, 0, "grain count");
    if (kind == "grain-stalk" && segments == 0 && grains == 0)
      out.push_back(
          {"sims.settings.237", path + "/grains", "the box holds no particles; set grains or segments above 0"});
    if (particle != "grain" && particle != "sphere")
      out.push_back({"sims.settings.235", path + "/particle", "'" + particle + "': use \"grain\" or \"sphere\""});
    detail::require_positive(out, path + "/sphere_diameter_m", sphere_diameter_m);
    detail::require_positive(out, path + "/segment_length_m", segment_length_m);
    // The box must hold a particle: its longest extent below the box's smallest dimension.
    const double smallest = std::min({box_length_m, box_width_m, box_height_m});
    const char* which = smallest == box_length_m  ? "/box_length_m"
                        : smallest == box_width_m ? "/box_width_m"
                                                  : "/box_height_m";
    const double grain_size = particle == "sphere" ? sphere_diameter_m : plant.grain.length_m;
    const double largest = std::max(segments > 0 ? segment_length_m : 0.0, grains > 0 ? grain_size : 0.0);
    if (smallest > 0 && std::isfinite(largest) && largest > smallest)
      out.push_back({"sims.settings.238", path + which,
                     num(smallest) + " m is smaller than a particle (" + num(largest) +
                         " m long); make the box larger than the particles"});
    if (!is_stalk(stalk))
      out.push_back({"sims.settings.231", path + "/stalk",
                     "'" + stalk + "' is not a stalk; use primary_stalk, secondary_stalk or tertiary_stalk"});
    else if (std::isfinite(segment_length_m) && segment_length_m > 0) {
      const double pitch = plant.stalk(stalk).pitch_m();
      const long n = std::lround(segment_length_m / pitch);
      if (std::abs(n * pitch - segment_length_m) > 1e-3 * pitch)
        out.push_back({"sims.settings.232", path + "/segment_length_m",
                       num(segment_length_m) + " m is not a whole number of ring pitches (" + num(pitch) + " m); use " +
                           num(n * pitch) + " m"});
    }
  }
  detail::require_positive(out, path + "/lift_speed_m_s", lift_speed_m_s);
  if (fill != "packed" && fill != "factory")
    out.push_back({"sims.settings.233", path + "/fill", "'" + fill + "': use \"packed\" or \"factory\""});
  if (fill == "factory") {
    detail::require_positive(out, path + "/factory_height_m", factory_height_m);
    detail::require_positive(out, path + "/factory_rate_per_s", factory_rate_per_s);
  }
  detail::require_non_negative(out, path + "/lift_start_s", lift_start_s);
  detail::require_positive(out, path + "/duration_s", duration_s);
  if (out.empty() && duration_s <= lift_start_s)
    out.push_back({"sims.settings.234", path + "/duration_s",
                   num(duration_s) + " s ends before lifting starts at " + num(lift_start_s) + " s; lengthen it"});
  check_article_step(out, path + "/article_time_step_s", article_time_step_s);
  return out;
}

SampleTestOptions SampleTestOptions::article(const std::string& kind) {
  if (kind != "tensile" && kind != "shear")
    throw Error("sims.settings.240", "/sample/kind", "'" + kind + "': use tensile or shear");
  SampleTestOptions base;
  base.kind = kind;
  return sample_options_from_json(article_data().at("tests").at(kind), "/" + kind, base);
}

std::vector<Problem> SampleTestOptions::validate(const PlantOptions&, const std::string& path) const {
  std::vector<Problem> out;
  if (kind != "tensile" && kind != "shear")
    out.push_back({"sims.settings.240", path + "/kind", "'" + kind + "': use tensile or shear"});
  const auto c = bond_class_from_name(structure);
  const bool member =
      c && (*c == BondClass::primary_stalks || *c == BondClass::secondary_stalks || *c == BondClass::tertiary_stalks ||
            *c == BondClass::rachis || *c == BondClass::primary_branches);
  if (!member)
    out.push_back({"sims.settings.241", path + "/structure",
                   "'" + structure +
                       "' is not a member structure; use primary_stalks, secondary_stalks, tertiary_stalks, rachis or "
                       "primary_branches"});
  detail::require_positive(out, path + "/sample_length_m", sample_length_m);
  detail::require_positive(out, path + "/speed_m_s", speed_m_s);
  if (kind == "shear") detail::require_positive(out, path + "/blade_thickness_m", blade_thickness_m);
  detail::require_range(out, path + "/max_strain", max_strain, 1e-6, 0.5);
  return out;
}

RunOptions run_options_from_json(const nlohmann::json& j, const std::string& path, RunOptions b) {
  detail::read_fields<RunOptions>(j, path, kRunFields, b);
  return b;
}
BendingOptions bending_options_from_json(const nlohmann::json& j, const std::string& path, BendingOptions b) {
  detail::read_fields<BendingOptions>(j, path, kBendingFields, b);
  return b;
}
ThreshingOptions threshing_options_from_json(const nlohmann::json& j, const std::string& path, ThreshingOptions b) {
  detail::read_fields<ThreshingOptions>(j, path, kThreshingFields, b);
  return b;
}
StackOptions stack_options_from_json(const nlohmann::json& j, const std::string& path, StackOptions b) {
  detail::read_fields<StackOptions>(j, path, kStackFields, b);
  return b;
}
SampleTestOptions sample_options_from_json(const nlohmann::json& j, const std::string& path, SampleTestOptions b) {
  detail::read_fields<SampleTestOptions>(j, path, kSampleFields, b);
  return b;
}
nlohmann::json to_json(const RunOptions& o) { return detail::write_fields<RunOptions>(o, kRunFields); }
nlohmann::json to_json(const BendingOptions& o) { return detail::write_fields<BendingOptions>(o, kBendingFields); }
nlohmann::json to_json(const ThreshingOptions& o) {
  return detail::write_fields<ThreshingOptions>(o, kThreshingFields);
}
nlohmann::json to_json(const StackOptions& o) { return detail::write_fields<StackOptions>(o, kStackFields); }
nlohmann::json to_json(const SampleTestOptions& o) { return detail::write_fields<SampleTestOptions>(o, kSampleFields); }
std::vector<std::string> describe_run_options() { return detail::describe_fields<RunOptions>(kRunFields); }
std::vector<std::string> describe_bending_options() { return detail::describe_fields<BendingOptions>(kBendingFields); }
std::vector<std::string> describe_threshing_options() {
  return detail::describe_fields<ThreshingOptions>(kThreshingFields);
}
std::vector<std::string> describe_stack_options() { return detail::describe_fields<StackOptions>(kStackFields); }
std::vector<std::string> describe_sample_options() { return detail::describe_fields<SampleTestOptions>(kSampleFields); }

}  // namespace ricecal::sims
