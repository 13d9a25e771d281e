#include "sims/lab/virtual_test.hpp"

#include "sims/article_data.hpp"
#include "sims/detail/json_fields.hpp"
#include "sims/lab/bending.hpp"
#include "sims/lab/stack.hpp"
#include "sims/lab/tensile_shear.hpp"
#include "sims/lab/test_options.hpp"
#include "sims/lab/threshing.hpp"
#include "sims/plant/bond_derivation.hpp"
#include "sims/plant/geometry_vtk.hpp"
#include "sims/plant/material_set.hpp"
#include "sims/plant/plant_geometry.hpp"

#include <array>

namespace ricecal::sims {
namespace {
using nlohmann::json;

// The parts every settings file may carry besides the test's own block.
struct Common {
  PlantOptions plant = PlantOptions::article();
  BondTable bonds = BondTable::article();
  MaterialSet materials = MaterialSet::article();
  RunOptions run;
};

RunOptions article_run(const char* test) {
  const json& acc = article_data().at("acceleration");
  return acc.contains(test) ? run_options_from_json(acc.at(test), std::string("/acceleration/") + test) : RunOptions{};
}

Common read_common(const json& s, const std::string& test, const std::string& block) {
  std::vector<std::string> keys{"test", "plant", "bonds", "materials", "contacts", "run"};
  if (!block.empty()) keys.push_back(block);
  detail::check_keys(s, "", keys);
  if (s.contains("test") && (!s["test"].is_string() || s["test"].get<std::string>() != test))
    throw Error(
        "sims.settings.104", "/test",
        "this file is for test " + s["test"].dump() + ", not '" + test + "'; run it with that test or remove the key");
  Common c;
  c.run = article_run(test.c_str());
  if (s.contains("plant")) c.plant = plant_options_from_json(s["plant"], "/plant");
  if (s.contains("bonds")) c.bonds = bond_table_from_json(s["bonds"], "/bonds");
  c.materials = material_set_from_json(s.contains("materials") ? &s["materials"] : nullptr,
                                       s.contains("contacts") ? &s["contacts"] : nullptr, "");
  if (s.contains("run")) c.run = run_options_from_json(s["run"], "/run", c.run);
  throw_if_any(c.plant.validate());
  throw_if_any(c.bonds.validate());
  throw_if_any(c.materials.validate());
  throw_if_any(c.run.validate());
  return c;
}

json envelope(const std::string& test, json responses, const std::vector<std::string>& warnings) {
  return {{"test", test}, {"responses", std::move(responses)}, {"warnings", warnings}};
}

// --- bending --------------------------------------------------------------
json bending_defaults() {
  return {
      {"test", "bending"}, {"bending", to_json(BendingOptions::article())}, {"run", to_json(article_run("bending"))}};
}
json bending_run(const json& s) {
  const Common c = read_common(s, "bending", "bending");
  const BendingOptions o =
      s.contains("bending") ? bending_options_from_json(s["bending"], "/bending") : BendingOptions::article();
  const BendingResult r = run_bending(o, c.plant, c.bonds, c.materials, c.run);
  json out = envelope("bending", r.responses(), r.warnings);
  out["curve_points"] = r.curve.size();
  if (!c.run.csv_path.empty()) out["curve_csv"] = c.run.csv_path;
  return out;
}

// --- derive-bonds: Eqs 1-10 beside Table A7 ---------------------------------
json derive_defaults() { return {{"test", "derive-bonds"}}; }
json derive_run(const json& s) {
  const Common c = read_common(s, "derive-bonds", "");
  const Derivation d = derive_bond_parameters(c.plant);
  json out = envelope("derive-bonds", to_json(d), {});
  out["table"] = format_table(d);
  return out;
}

// --- plant: the geometry, counts and a VTK file to look at -------------------
json plant_defaults() { return {{"test", "plant"}, {"plant", to_json(PlantOptions::article())}}; }
json plant_run(const json& s) {
  const Common c = read_common(s, "plant", "");
  const PlantGeometry g = build_plant(c.plant);
  json parts = json::object(), bonds = json::object();
  for (Part p : {Part::tertiary_stalk, Part::secondary_stalk, Part::primary_stalk, Part::rachis, Part::primary_branch,
                 Part::grain_stalk, Part::grain})
    parts[name(p)] = {{"bodies", g.body_count(p)}, {"spheres", g.sphere_count(p)}};
  for (BondClass b : all_bond_classes()) bonds[name(b)] = g.bond_count(b);
  json r{{"spheres", g.spheres.size()},
         {"bodies", g.bodies.size()},
         {"bonds", g.bonds.size()},
         {"grains", g.body_count(Part::grain)},
         {"parts", parts},
         {"bonds_per_class", bonds}};
  double top = 0;
  for (const auto& sp : g.spheres) top = std::max(top, sp.centre.z() + sp.radius_m);
  r["height_m"] = top;
  if (!c.run.vtk_prefix.empty()) {
    write_geometry_vtk(g, c.run.vtk_prefix + "_plant.vtk");
    r["vtk"] = c.run.vtk_prefix + "_plant.vtk";
  }
  return envelope("plant", r, {});
}

// --- threshing and stack angles ---------------------------------------------------
json threshing_defaults() {
  return {{"test", "threshing"},
          {"threshing", to_json(ThreshingOptions::article())},
          {"run", to_json(article_run("threshing"))}};
}
json threshing_run(const json& s) {
  const Common c = read_common(s, "threshing", "threshing");
  const ThreshingOptions o =
      s.contains("threshing") ? threshing_options_from_json(s["threshing"], "/threshing") : ThreshingOptions::article();
  const ThreshingResult r = run_threshing(o, c.plant, c.bonds, c.materials, c.run);
  return envelope("threshing", r.responses(), r.warnings);
}
template <int K>
json stack_defaults() {
  static const char* kinds[] = {"grain-grain", "grain-stalk", "stalk-stalk"};
  static const char* names[] = {"stack-grain-grain", "stack-grain-stalk", "stack-stalk-stalk"};
  return {
      {"test", names[K]}, {"stack", to_json(StackOptions::article(kinds[K]))}, {"run", to_json(article_run("stack"))}};
}
template <int K>
json stack_run(const json& s) {
  static const char* kinds[] = {"grain-grain", "grain-stalk", "stalk-stalk"};
  static const char* names[] = {"stack-grain-grain", "stack-grain-stalk", "stack-stalk-stalk"};
  const Common c = read_common(s, names[K], "stack");
  StackOptions o = StackOptions::article(kinds[K]);
  if (s.contains("stack")) o = stack_options_from_json(s["stack"], "/stack", o);
  const StackResult r = run_stack(o, c.plant, c.materials, c.run);
  return envelope(names[K], r.responses(), r.warnings);
}
template <int K>
json sample_defaults() {
  static const char* kinds[] = {"shear", "tensile"};
  return {{"test", kinds[K]},
          {kinds[K], to_json(SampleTestOptions::article(kinds[K]))},
          {"run", to_json(article_run(kinds[K]))}};
}
template <int K>
json sample_run(const json& s) {
  static const char* kinds[] = {"shear", "tensile"};
  const Common c = read_common(s, kinds[K], kinds[K]);
  SampleTestOptions o = SampleTestOptions::article(kinds[K]);
  if (s.contains(kinds[K])) o = sample_options_from_json(s[kinds[K]], std::string("/") + kinds[K], o);
  const SampleTestResult r = run_sample_test(o, c.plant, c.bonds, c.materials, c.run);
  return envelope(kinds[K], r.responses(), r.warnings);
}

const std::array<VirtualTest, 9> kTests{{
    {"bending",
     "three-point bending of a stalk segment: peak_force_N, force-displacement curve, quasi-static indicators",
     "bending", true, bending_defaults, bending_run, describe_bending_options},
    {"derive-bonds", "bond parameters from Eqs 1-10 and Tables A1, A4-A6 beside Table A7, with a verdict per row", "",
     true, derive_defaults, derive_run, [] { return std::vector<std::string>{}; }},
    {"plant", "the whole-plant geometry: counts per part and bond class; a VTK file with run.vtk_prefix", "", true,
     plant_defaults, plant_run, [] { return std::vector<std::string>{}; }},
    {"shear", "shear of a 40 mm sample of one structure: shear_stiffness_N_m, failure_force_N", "shear", true,
     sample_defaults<0>, sample_run<0>, describe_sample_options},
    {"stack-grain-grain", "grain-grain stack angle (30 mm tube lifted): repose_angle_deg", "stack", true,
     stack_defaults<0>, stack_run<0>, describe_stack_options},
    {"stack-grain-stalk",
     "grain-stalk stack angle (80 x 30 x 60 mm box, end wall lifted; rigid stalk pieces): repose_angle_deg", "stack",
     true, stack_defaults<1>, stack_run<1>, describe_stack_options},
    {"stack-stalk-stalk",
     "stalk-stalk stack angle (80 x 30 x 60 mm box, end wall lifted; rigid stalk pieces): repose_angle_deg", "stack",
     true, stack_defaults<2>, stack_run<2>, describe_stack_options},
    {"tensile", "tension of a 40 mm sample of one structure: stiffness_N_m, failure_force_N (checks Eqs 5 and 9)",
     "tensile", true, sample_defaults<1>, sample_run<1>, describe_sample_options},
    {"threshing", "pendulum impact on the plant: threshing_rate_pct", "threshing", true, threshing_defaults,
     threshing_run, describe_threshing_options},
}};
}  // namespace
}  // namespace ricecal::sims

namespace ricecal::sims {

std::span<const VirtualTest> virtual_tests() { return kTests; }

const VirtualTest* find_virtual_test(const std::string& name) {
  for (const auto& t : kTests)
    if (name == t.name) return &t;
  return nullptr;
}

nlohmann::json run_virtual_test(const std::string& name, const nlohmann::json& settings) {
  const VirtualTest* t = find_virtual_test(name);
  if (!t) {
    std::string names;
    for (const auto& x : kTests) names += (names.empty() ? "" : ", ") + std::string(x.name);
    throw Error("sims.settings.105", "test", "unknown test '" + name + "'; the tests are: " + names);
  }
  return t->run(settings.is_null() ? nlohmann::json::object() : settings);
}

}  // namespace ricecal::sims
