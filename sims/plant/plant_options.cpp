#include "sims/plant/plant_options.hpp"

#include "sims/article_data.hpp"
#include "sims/detail/checks.hpp"
#include "sims/detail/json_fields.hpp"

#include <array>
#include <cmath>
#include <numbers>

namespace ricecal::sims {
namespace {
using detail::Field;
using detail::num;

const std::array<Field<StalkOptions>, 5> kStalkFields{{
    {"rings", &StalkOptions::rings, "number of rigid rings"},
    {"spheres_per_ring", &StalkOptions::spheres_per_ring, "spheres per ring"},
    {"sphere_diameter_m", &StalkOptions::sphere_diameter_m, "ring sphere diameter = ring pitch (m)"},
    {"ring_circle_diameter_m", &StalkOptions::ring_circle_diameter_m, "circle through the sphere centres (m)"},
    {"length_m", &StalkOptions::length_m, "stalk length = rings x sphere diameter (m)"},
}};
const std::array<Field<RachisOptions>, 2> kRachisFields{{
    {"spheres", &RachisOptions::spheres, "rachis spheres"},
    {"sphere_diameter_m", &RachisOptions::sphere_diameter_m, "rachis sphere diameter (m)"},
}};
const std::array<Field<BranchOptions>, 8> kBranchFields{{
    {"side_branches", &BranchOptions::side_branches, "side primary branches (even)"},
    {"top_branches", &BranchOptions::top_branches, "top primary branches (0 or 2)"},
    {"spheres", &BranchOptions::spheres, "spheres per branch"},
    {"sphere_diameter_m", &BranchOptions::sphere_diameter_m, "branch sphere diameter (m)"},
    {"alpha_deg", &BranchOptions::alpha_deg, "side branch angle to the rachis (deg)"},
    {"stagger_deg", &BranchOptions::stagger_deg, "rotation between successive pairs (deg)"},
    {"first_level_rachis_sphere", &BranchOptions::first_level_rachis_sphere, "rachis sphere of the lowest pair"},
    {"level_step_rachis_spheres", &BranchOptions::level_step_rachis_spheres, "rachis spheres between pairs"},
}};
const std::array<Field<GrainStalkOptions>, 1> kGrainStalkFields{{
    {"sphere_diameter_m", &GrainStalkOptions::sphere_diameter_m, "grain stalk sphere diameter (m)"},
}};
const std::array<Field<GrainOptions>, 9> kGrainFields{{
    {"per_side_branch", &GrainOptions::per_side_branch, "grains per side branch"},
    {"per_top_branch", &GrainOptions::per_top_branch, "grains per top branch"},
    {"sphere_diameters_m", &GrainOptions::sphere_diameters_m, "clump sphere diameters, stalk end to tip (m)"},
    {"length_m", &GrainOptions::length_m, "grain length (m)"},
    {"beta_deg", &GrainOptions::beta_deg, "grain angle to its branch (deg)"},
    {"side_first_branch_sphere", &GrainOptions::side_first_branch_sphere, "branch sphere of the lowest grain pair"},
    {"side_step_branch_spheres", &GrainOptions::side_step_branch_spheres, "branch spheres between grain pairs"},
    {"top_first_branch_sphere", &GrainOptions::top_first_branch_sphere, "top-branch sphere of the lowest grain"},
    {"top_step_branch_spheres", &GrainOptions::top_step_branch_spheres, "top-branch spheres between grains"},
}};

}  // namespace

std::vector<Problem> StalkOptions::validate(const std::string& path) const {
  std::vector<Problem> out;
  detail::require_count(out, path + "/rings", rings, 2, "ring count");
  detail::require_count(out, path + "/spheres_per_ring", spheres_per_ring, 3, "spheres per ring");
  detail::require_positive(out, path + "/sphere_diameter_m", sphere_diameter_m);
  detail::require_positive(out, path + "/ring_circle_diameter_m", ring_circle_diameter_m);
  detail::require_positive(out, path + "/length_m", length_m);
  if (!out.empty()) return out;
  if (ring_circle_diameter_m <= sphere_diameter_m)
    out.push_back({"sims.settings.120", path + "/ring_circle_diameter_m",
                   num(ring_circle_diameter_m) + " m must exceed the sphere diameter " + num(sphere_diameter_m) +
                       " m, or the stalk is not hollow"});
  // Eq A1: ring k sits at z = 2(k-1)R, so a stalk of n rings is n x 2R long.
  const double fitted = rings * pitch_m();
  if (std::abs(fitted - length_m) > 1e-3 * pitch_m()) {
    const long best = std::lround(length_m / pitch_m());
    out.push_back({"sims.settings.121", path + "/rings",
                   std::to_string(rings) + " rings x pitch " + num(pitch_m()) + " m = " + num(fitted) +
                       " m does not fit length_m " + num(length_m) + " m; set rings to " + std::to_string(best) +
                       " and length_m to " + num(best * pitch_m()) + " (rings x sphere_diameter_m)"});
  }
  // The ring must be closed: neighbouring spheres on the circle touch or overlap.
  const double chord = ring_circle_diameter_m * std::sin(std::numbers::pi / spheres_per_ring);
  if (chord > sphere_diameter_m * (1 + 1e-9))
    out.push_back({"sims.settings.122", path + "/spheres_per_ring",
                   std::to_string(spheres_per_ring) + " spheres leave gaps of " + num(chord - sphere_diameter_m) +
                       " m on the ring circle; use at least " +
                       std::to_string(static_cast<int>(
                           std::ceil(std::numbers::pi / std::asin(sphere_diameter_m / ring_circle_diameter_m)))) +
                       " spheres"});
  return out;
}

std::vector<Problem> RachisOptions::validate(const std::string& path) const {
  std::vector<Problem> out;
  detail::require_count(out, path + "/spheres", spheres, 2, "rachis sphere count");
  detail::require_positive(out, path + "/sphere_diameter_m", sphere_diameter_m);
  return out;
}

std::vector<Problem> BranchOptions::validate(const std::string& path) const {
  std::vector<Problem> out;
  detail::require_count(out, path + "/side_branches", side_branches, 0, "side branch count");
  if (side_branches % 2 != 0)
    out.push_back({"sims.settings.130", path + "/side_branches",
                   std::to_string(side_branches) + " must be even (side branches come in opposite pairs)"});
  if (top_branches != 0 && top_branches != 2)
    out.push_back({"sims.settings.131", path + "/top_branches",
                   std::to_string(top_branches) + " must be 0 or 2 (one on each side of the rachis top)"});
  detail::require_count(out, path + "/spheres", spheres, 2, "branch sphere count");
  detail::require_positive(out, path + "/sphere_diameter_m", sphere_diameter_m);
  detail::require_range(out, path + "/alpha_deg", alpha_deg, 0, 90, " deg");
  detail::require_range(out, path + "/stagger_deg", stagger_deg, 0, 180, " deg");
  detail::require_count(out, path + "/first_level_rachis_sphere", first_level_rachis_sphere, 0, "rachis sphere index");
  detail::require_count(out, path + "/level_step_rachis_spheres", level_step_rachis_spheres, 1, "rachis sphere step");
  return out;
}

std::vector<Problem> GrainStalkOptions::validate(const std::string& path) const {
  std::vector<Problem> out;
  detail::require_positive(out, path + "/sphere_diameter_m", sphere_diameter_m);
  return out;
}

double GrainOptions::sphere_spacing_m() const {
  if (sphere_diameters_m.size() < 2) return 0;
  return (length_m - 0.5 * sphere_diameters_m.front() - 0.5 * sphere_diameters_m.back()) /
         static_cast<double>(sphere_diameters_m.size() - 1);
}

std::vector<Problem> GrainOptions::validate(const std::string& path) const {
  std::vector<Problem> out;
  detail::require_count(out, path + "/per_side_branch", per_side_branch, 0, "grain count");
  detail::require_count(out, path + "/per_top_branch", per_top_branch, 0, "grain count");
  if (sphere_diameters_m.empty())
    out.push_back({"sims.settings.140", path + "/sphere_diameters_m", "give at least one sphere diameter"});
  for (std::size_t i = 0; i < sphere_diameters_m.size(); ++i)
    detail::require_positive(out, path + "/sphere_diameters_m/" + std::to_string(i), sphere_diameters_m[i]);
  detail::require_positive(out, path + "/length_m", length_m);
  detail::require_range(out, path + "/beta_deg", beta_deg, 0, 90, " deg");
  if (out.empty() && sphere_diameters_m.size() > 1 && sphere_spacing_m() <= 0)
    out.push_back({"sims.settings.141", path + "/length_m",
                   num(length_m) + " m is shorter than the end spheres' radii; give a length above " +
                       num(0.5 * (sphere_diameters_m.front() + sphere_diameters_m.back())) + " m"});
  detail::require_count(out, path + "/side_first_branch_sphere", side_first_branch_sphere, 0, "branch sphere index");
  detail::require_count(out, path + "/side_step_branch_spheres", side_step_branch_spheres, 1, "branch sphere step");
  detail::require_count(out, path + "/top_first_branch_sphere", top_first_branch_sphere, 0, "branch sphere index");
  detail::require_count(out, path + "/top_step_branch_spheres", top_step_branch_spheres, 1, "branch sphere step");
  return out;
}

std::vector<Problem> PlantOptions::validate(const std::string& path) const {
  std::vector<Problem> out;
  auto add = [&](std::vector<Problem> more) { out.insert(out.end(), more.begin(), more.end()); };
  add(tertiary_stalk.validate(path + "/tertiary_stalk"));
  add(secondary_stalk.validate(path + "/secondary_stalk"));
  add(primary_stalk.validate(path + "/primary_stalk"));
  add(rachis.validate(path + "/rachis"));
  add(primary_branch.validate(path + "/primary_branch"));
  add(grain_stalk.validate(path + "/grain_stalk"));
  add(grain.validate(path + "/grain"));
  if (!out.empty()) return out;
  // Cross-part fits: branch levels on the rachis, grain stalks on the branches.
  const BranchOptions& b = primary_branch;
  if (b.side_branches > 0) {
    const int last = b.first_level_rachis_sphere + (b.side_branches / 2 - 1) * b.level_step_rachis_spheres;
    if (last >= rachis.spheres)
      out.push_back({"sims.settings.150", path + "/primary_branch/level_step_rachis_spheres",
                     std::to_string(b.side_branches / 2) + " levels of side branches need rachis sphere " +
                         std::to_string(last) + " but the rachis has " + std::to_string(rachis.spheres) +
                         "; reduce level_step_rachis_spheres or first_level_rachis_sphere"});
  }
  if (grain.per_side_branch > 0 && b.side_branches > 0) {
    const int last =
        grain.side_first_branch_sphere + ((grain.per_side_branch + 1) / 2 - 1) * grain.side_step_branch_spheres;
    if (last >= b.spheres)
      out.push_back({"sims.settings.151", path + "/grain/side_step_branch_spheres",
                     std::to_string(grain.per_side_branch) + " grains need branch sphere " + std::to_string(last) +
                         " but a branch has " + std::to_string(b.spheres) +
                         "; reduce side_step_branch_spheres or side_first_branch_sphere"});
  }
  if (grain.per_top_branch > 0 && b.top_branches > 0) {
    const int last = grain.top_first_branch_sphere + (grain.per_top_branch - 1) * grain.top_step_branch_spheres;
    if (last >= b.spheres)
      out.push_back({"sims.settings.152", path + "/grain/top_step_branch_spheres",
                     std::to_string(grain.per_top_branch) + " grains need top-branch sphere " + std::to_string(last) +
                         " but a branch has " + std::to_string(b.spheres) +
                         "; reduce top_step_branch_spheres or top_first_branch_sphere"});
  }
  return out;
}

const StalkOptions& PlantOptions::stalk(const std::string& name) const {
  if (name == "primary_stalk") return primary_stalk;
  if (name == "secondary_stalk") return secondary_stalk;
  if (name == "tertiary_stalk") return tertiary_stalk;
  throw Error("sims.settings.160", "stalk",
              "unknown stalk '" + name + "'; use primary_stalk, secondary_stalk or tertiary_stalk");
}

StalkOptions stalk_options_from_json(const nlohmann::json& j, const std::string& path, StalkOptions base) {
  detail::read_fields<StalkOptions>(j, path, kStalkFields, base);
  return base;
}

PlantOptions plant_options_from_json(const nlohmann::json& j, const std::string& path, PlantOptions p) {
  const std::vector<std::string> parts{"tertiary_stalk", "secondary_stalk", "primary_stalk", "rachis",
                                       "primary_branch", "grain_stalk",     "grain"};
  detail::check_keys(j, path, parts);
  if (j.contains("tertiary_stalk"))
    p.tertiary_stalk = stalk_options_from_json(j["tertiary_stalk"], path + "/tertiary_stalk", p.tertiary_stalk);
  if (j.contains("secondary_stalk"))
    p.secondary_stalk = stalk_options_from_json(j["secondary_stalk"], path + "/secondary_stalk", p.secondary_stalk);
  if (j.contains("primary_stalk"))
    p.primary_stalk = stalk_options_from_json(j["primary_stalk"], path + "/primary_stalk", p.primary_stalk);
  if (j.contains("rachis")) detail::read_fields<RachisOptions>(j["rachis"], path + "/rachis", kRachisFields, p.rachis);
  if (j.contains("primary_branch"))
    detail::read_fields<BranchOptions>(j["primary_branch"], path + "/primary_branch", kBranchFields, p.primary_branch);
  if (j.contains("grain_stalk"))
    detail::read_fields<GrainStalkOptions>(j["grain_stalk"], path + "/grain_stalk", kGrainStalkFields, p.grain_stalk);
  if (j.contains("grain")) detail::read_fields<GrainOptions>(j["grain"], path + "/grain", kGrainFields, p.grain);
  return p;
}

PlantOptions PlantOptions::article() {
  static const PlantOptions p = plant_options_from_json(article_data().at("plant"), "/plant", PlantOptions{});
  return p;
}

nlohmann::json to_json(const StalkOptions& s) { return detail::write_fields<StalkOptions>(s, kStalkFields); }

nlohmann::json to_json(const PlantOptions& p) {
  return {{"tertiary_stalk", to_json(p.tertiary_stalk)},
          {"secondary_stalk", to_json(p.secondary_stalk)},
          {"primary_stalk", to_json(p.primary_stalk)},
          {"rachis", detail::write_fields<RachisOptions>(p.rachis, kRachisFields)},
          {"primary_branch", detail::write_fields<BranchOptions>(p.primary_branch, kBranchFields)},
          {"grain_stalk", detail::write_fields<GrainStalkOptions>(p.grain_stalk, kGrainStalkFields)},
          {"grain", detail::write_fields<GrainOptions>(p.grain, kGrainFields)}};
}

}  // namespace ricecal::sims
