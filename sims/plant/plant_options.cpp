#include "sims/plant/plant_options.hpp"

#include "sims/article_data.hpp"
#include "sims/field_table.hpp"

#include <algorithm>
#include <array>
#include <cmath>
#include <numbers>

namespace ricecal::sims {
namespace {
// Sizes: the plant's parts are 0.25-4 mm (Appendix A); 50 mm is a generous
// upper bound on any sphere and 2 m on a stalk. Counts: the article's plant
// has 607 rings and 64 branch spheres; 10 000 caps a stalk or chain whose run
// stays affordable.
const std::array<Field<StalkOptions>, 5> kStalkFields{{
    {"rings", &StalkOptions::rings, "", closed(2, 10000), "number of rigid rings"},
    {"spheres_per_ring", &StalkOptions::spheres_per_ring, "", closed(3, 1000), "spheres per ring"},
    {"sphere_diameter_m", &StalkOptions::sphere_diameter_m, "m", above(0, 0.05), "ring sphere diameter = ring pitch"},
    {"ring_circle_diameter_m", &StalkOptions::ring_circle_diameter_m, "m", above(0, 0.1),
     "circle through the sphere centres"},
    {"length_m", &StalkOptions::length_m, "m", above(0, 2), "stalk length = rings x sphere diameter"},
}};
const std::array<Field<RachisOptions>, 2> kRachisFields{{
    {"spheres", &RachisOptions::spheres, "", closed(2, 10000), "rachis spheres"},
    {"sphere_diameter_m", &RachisOptions::sphere_diameter_m, "m", above(0, 0.05), "rachis sphere diameter"},
}};
const std::array<Field<BranchOptions>, 8> kBranchFields{{
    {"side_branches", &BranchOptions::side_branches, "", closed(0, 1000), "side primary branches (even)"},
    {"top_branches", &BranchOptions::top_branches, "", closed(0, 2), "top primary branches (0 or 2)"},
    {"spheres", &BranchOptions::spheres, "", closed(2, 10000), "spheres per branch"},
    {"sphere_diameter_m", &BranchOptions::sphere_diameter_m, "m", above(0, 0.05), "branch sphere diameter"},
    {"alpha_deg", &BranchOptions::alpha_deg, "deg", closed(0, 90), "side branch angle to the rachis"},
    {"stagger_deg", &BranchOptions::stagger_deg, "deg", closed(0, 180), "rotation between successive pairs"},
    {"first_level_rachis_sphere", &BranchOptions::first_level_rachis_sphere, "", closed(0, 10000),
     "rachis sphere of the lowest pair (0-based)"},
    {"level_step_rachis_spheres", &BranchOptions::level_step_rachis_spheres, "", closed(1, 10000),
     "rachis spheres between pairs"},
}};
const std::array<Field<GrainStalkOptions>, 1> kGrainStalkFields{{
    {"sphere_diameter_m", &GrainStalkOptions::sphere_diameter_m, "m", above(0, 0.05), "grain stalk sphere diameter"},
}};
const std::array<Field<GrainOptions>, 9> kGrainFields{{
    {"per_side_branch", &GrainOptions::per_side_branch, "", closed(0, 1000), "grains per side branch"},
    {"per_top_branch", &GrainOptions::per_top_branch, "", closed(0, 1000), "grains per top branch"},
    {"sphere_diameters_m", &GrainOptions::sphere_diameters_m, "m", above(0, 0.05),
     "clump sphere diameters, stalk end to tip"},
    {"length_m", &GrainOptions::length_m, "m", above(0, 0.1), "grain length, tip to tip"},
    {"beta_deg", &GrainOptions::beta_deg, "deg", closed(0, 90), "grain angle to its branch"},
    {"side_first_branch_sphere", &GrainOptions::side_first_branch_sphere, "", closed(0, 10000),
     "branch sphere of the lowest grain pair (0-based)"},
    {"side_step_branch_spheres", &GrainOptions::side_step_branch_spheres, "", closed(1, 10000),
     "branch spheres between grain pairs"},
    {"top_first_branch_sphere", &GrainOptions::top_first_branch_sphere, "", closed(0, 10000),
     "top-branch sphere of the lowest grain (0-based)"},
    {"top_step_branch_spheres", &GrainOptions::top_step_branch_spheres, "", closed(1, 10000),
     "top-branch spheres between grains"},
}};
}  // namespace

std::vector<Problem> StalkOptions::validate(const std::string& path) const {
  std::vector<Problem> out = validate_fields<StalkOptions>(*this, path, kStalkFields);
  if (!out.empty()) return out;
  if (ring_circle_diameter_m <= sphere_diameter_m)
    out.push_back({"sims.settings.120", path + "/ring_circle_diameter_m",
                   format_number(ring_circle_diameter_m) + " m must exceed the sphere diameter " +
                       format_number(sphere_diameter_m) + " m, or the stalk is not hollow"});
  // Eq A1: ring k sits at z = 2(k-1)R, so a stalk of n rings is n x 2R long.
  const double fitted = rings * pitch_m();
  if (std::abs(fitted - length_m) > 1e-3 * pitch_m()) {
    const long best = std::lround(length_m / pitch_m());
    out.push_back({"sims.settings.121", path + "/rings",
                   std::to_string(rings) + " rings x pitch " + format_number(pitch_m()) +
                       " m = " + format_number(fitted) + " m does not fit length_m " + format_number(length_m) +
                       " m; set rings to " + std::to_string(best) + " and length_m to " +
                       format_number(best * pitch_m()) + " (rings x sphere_diameter_m)"});
  }
  // The ring must be closed: neighbouring spheres on the circle touch or overlap.
  const double pi = std::numbers::pi;
  const double chord = ring_circle_diameter_m * std::sin(pi / spheres_per_ring);
  if (chord > sphere_diameter_m * (1 + 1e-9))
    out.push_back(
        {"sims.settings.122", path + "/spheres_per_ring",
         std::to_string(spheres_per_ring) + " spheres leave gaps of " + format_number(chord - sphere_diameter_m) +
             " m on the ring circle; use at least " +
             std::to_string(static_cast<int>(std::ceil(pi / std::asin(sphere_diameter_m / ring_circle_diameter_m)))) +
             " spheres"});
  return out;
}

std::vector<Problem> RachisOptions::validate(const std::string& path) const {
  return validate_fields<RachisOptions>(*this, path, kRachisFields);
}

std::vector<Problem> BranchOptions::validate(const std::string& path) const {
  std::vector<Problem> out = validate_fields<BranchOptions>(*this, path, kBranchFields);
  if (side_branches % 2 != 0)
    out.push_back({"sims.settings.130", path + "/side_branches",
                   std::to_string(side_branches) + " must be even (side branches come in opposite pairs)"});
  if (top_branches == 1)
    out.push_back(
        {"sims.settings.131", path + "/top_branches", "1 must be 0 or 2 (one on each side of the rachis top)"});
  return out;
}

std::vector<Problem> GrainStalkOptions::validate(const std::string& path) const {
  return validate_fields<GrainStalkOptions>(*this, path, kGrainStalkFields);
}

double GrainOptions::sphere_spacing_m() const {
  if (sphere_diameters_m.size() < 2) return 0;
  return (length_m - 0.5 * sphere_diameters_m.front() - 0.5 * sphere_diameters_m.back()) /
         static_cast<double>(sphere_diameters_m.size() - 1);
}

std::vector<Problem> GrainOptions::validate(const std::string& path) const {
  std::vector<Problem> out = validate_fields<GrainOptions>(*this, path, kGrainFields);
  if (sphere_diameters_m.empty())
    out.push_back({"sims.settings.140", path + "/sphere_diameters_m", "give at least one sphere diameter"});
  if (out.empty() && sphere_diameters_m.size() > 1 && sphere_spacing_m() <= 0)
    out.push_back({"sims.settings.141", path + "/length_m",
                   format_number(length_m) + " m is shorter than the end spheres' radii; give a length above " +
                       format_number(0.5 * (sphere_diameters_m.front() + sphere_diameters_m.back())) + " m"});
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

PlantSize plant_size(const PlantOptions& p) {
  // As build_plant (plant_geometry.cpp) makes them, part by part; the part with the most
  // elements names the settings to reduce.
  PlantSize n;
  double most = -1;
  auto add = [&](double spheres, double bonds, const std::string& settings) {
    n.spheres += spheres;
    n.bonds += bonds;
    if (spheres + bonds > most) most = spheres + bonds, n.largest = settings;
  };
  const StalkOptions* stalks[] = {&p.tertiary_stalk, &p.secondary_stalk, &p.primary_stalk};
  const char* names[] = {"tertiary_stalk", "secondary_stalk", "primary_stalk"};
  for (std::size_t k = 0; k < 3; ++k) {
    const double rings = stalks[k]->rings, per_ring = stalks[k]->spheres_per_ring;
    // Ring to ring, sphere for sphere; the node below: each sphere of the smaller ring to the
    // nearest of the other.
    const double node = k > 0 ? std::min<double>(stalks[k - 1]->spheres_per_ring, per_ring) : 0.0;
    add(rings * per_ring, (rings - 1) * per_ring + node,
        "/plant/" + std::string(names[k]) + "/rings and spheres_per_ring");
  }
  // The chain, and the top ring of the primary stalk to its first sphere.
  add(p.rachis.spheres, (p.rachis.spheres - 1.0) + p.primary_stalk.spheres_per_ring, "/plant/rachis/spheres");
  // Each branch: its chain, and its first sphere to the rachis.
  const double branches = static_cast<double>(p.primary_branch.side_branches) + p.primary_branch.top_branches;
  add(branches * p.primary_branch.spheres, branches * p.primary_branch.spheres,
      "/plant/primary_branch/side_branches and spheres");
  // Each grain: its clump and a grain-stalk sphere bonded to the branch and to the clump.
  const double grains = static_cast<double>(p.primary_branch.side_branches) * p.grain.per_side_branch +
                        static_cast<double>(p.primary_branch.top_branches) * p.grain.per_top_branch;
  add(grains * (1.0 + static_cast<double>(p.grain.sphere_diameters_m.size())), 2 * grains,
      "/plant/grain/per_side_branch and per_top_branch");
  return n;
}

const StalkOptions& PlantOptions::stalk(const std::string& name) const {
  if (name == "primary_stalk") return primary_stalk;
  if (name == "secondary_stalk") return secondary_stalk;
  if (name == "tertiary_stalk") return tertiary_stalk;
  throw Error("sims.settings.160", "stalk",
              "unknown stalk '" + name + "'; use primary_stalk, secondary_stalk or tertiary_stalk");
}

StalkOptions stalk_options_from_json(const nlohmann::json& j, const std::string& path, StalkOptions base) {
  read_fields<StalkOptions>(j, path, kStalkFields, base);
  return base;
}

PlantOptions plant_options_from_json(const nlohmann::json& j, const std::string& path, PlantOptions p) {
  const std::vector<std::string> parts{"tertiary_stalk", "secondary_stalk", "primary_stalk", "rachis",
                                       "primary_branch", "grain_stalk",     "grain"};
  check_keys(j, path, parts);
  if (j.contains("tertiary_stalk"))
    p.tertiary_stalk = stalk_options_from_json(j["tertiary_stalk"], path + "/tertiary_stalk", p.tertiary_stalk);
  if (j.contains("secondary_stalk"))
    p.secondary_stalk = stalk_options_from_json(j["secondary_stalk"], path + "/secondary_stalk", p.secondary_stalk);
  if (j.contains("primary_stalk"))
    p.primary_stalk = stalk_options_from_json(j["primary_stalk"], path + "/primary_stalk", p.primary_stalk);
  if (j.contains("rachis")) read_fields<RachisOptions>(j["rachis"], path + "/rachis", kRachisFields, p.rachis);
  if (j.contains("primary_branch"))
    read_fields<BranchOptions>(j["primary_branch"], path + "/primary_branch", kBranchFields, p.primary_branch);
  if (j.contains("grain_stalk"))
    read_fields<GrainStalkOptions>(j["grain_stalk"], path + "/grain_stalk", kGrainStalkFields, p.grain_stalk);
  if (j.contains("grain")) read_fields<GrainOptions>(j["grain"], path + "/grain", kGrainFields, p.grain);
  return p;
}

PlantOptions PlantOptions::article() {
  static const PlantOptions p = plant_options_from_json(article_data().at("plant"), "/plant", PlantOptions{});
  return p;
}

nlohmann::json to_json(const StalkOptions& s) { return write_fields<StalkOptions>(s, kStalkFields); }

nlohmann::json to_json(const PlantOptions& p) {
  return {{"tertiary_stalk", to_json(p.tertiary_stalk)},
          {"secondary_stalk", to_json(p.secondary_stalk)},
          {"primary_stalk", to_json(p.primary_stalk)},
          {"rachis", write_fields<RachisOptions>(p.rachis, kRachisFields)},
          {"primary_branch", write_fields<BranchOptions>(p.primary_branch, kBranchFields)},
          {"grain_stalk", write_fields<GrainStalkOptions>(p.grain_stalk, kGrainStalkFields)},
          {"grain", write_fields<GrainOptions>(p.grain, kGrainFields)}};
}

std::vector<std::string> describe_plant_options() {
  std::vector<std::string> out;
  auto block = [&](const std::string& title, std::vector<std::string> lines) {
    out.push_back(title + ":");
    for (auto& l : lines) out.push_back("  " + l);
  };
  block("tertiary_stalk, secondary_stalk, primary_stalk", describe_fields<StalkOptions>(kStalkFields));
  block("rachis", describe_fields<RachisOptions>(kRachisFields));
  block("primary_branch", describe_fields<BranchOptions>(kBranchFields));
  block("grain_stalk", describe_fields<GrainStalkOptions>(kGrainStalkFields));
  block("grain", describe_fields<GrainOptions>(kGrainFields));
  return out;
}

}  // namespace ricecal::sims
