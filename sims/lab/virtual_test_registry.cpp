// The table of virtual lab tests: one row per test, alphabetical. A row
// names the test, says what it measures, names its settings block and points
// at the functions of its file pair in lab/.
#include "sims/effects/seeded_effects.hpp"
#include "sims/lab/bending.hpp"
#include "sims/lab/bending_analytic.hpp"
#include "sims/lab/derive_bonds.hpp"
#include "sims/lab/junction.hpp"
#include "sims/lab/lab_settings.hpp"
#include "sims/lab/plant_report.hpp"
#include "sims/lab/stack.hpp"
#include "sims/lab/tensile_shear.hpp"
#include "sims/lab/threshing.hpp"
#include "sims/lab/virtual_test.hpp"

#include <array>

namespace ricecal::sims {
namespace {
using nlohmann::json;
std::vector<std::string> no_block() { return {}; }

// Where each test draws from /run/seed, read from its code: the stalk sample tests (bending,
// tensile, shear), the junction tests and the beam formula (bending-analytic, whose first
// failure is the weakest bond's) only through a seeded effect at its values
// (bond_strength_scatter with inverse_weibull_modulus > 0: effects/seeded_effects.hpp); threshing also
// shifts each plant by a seeded jitter (threshing.cpp, placement_jitter_m > 0); a stack's
// fill (packed or factory) is a seeded random placement, always; derive-bonds and plant draw
// nothing.
bool seeded_effects(const char* test, const json& s) { return draws_from_seed(read_effects(s, test)); }
template <const char* Test>
bool effects_follow_seed(const json& s) {
  return seeded_effects(Test, s);
}
constexpr char kBending[] = "bending", kBendingAnalytic[] = "bending-analytic", kJunctionShear[] = "junction-shear",
               kJunctionTensile[] = "junction-tensile", kShear[] = "shear", kTensile[] = "tensile";
bool threshing_follows_seed(const json& s) {
  const json::json_pointer jitter("/threshing/placement_jitter_m");
  const double j =
      s.contains(jitter) && s[jitter].is_number() ? s[jitter].get<double>() : ThreshingOptions{}.placement_jitter_m;
  return j > 0 || seeded_effects("threshing", s);
}
bool always_follows_seed(const json&) { return true; }

const std::array<VirtualTest, 12> kTests{{
    {"bending",
     "three-point bending of a stalk segment: peak_force_N, slope_N_m over the quasi-static part (from "
     "quasi_static_from_m), the force-displacement curve",
     "bending", true, bending_defaults, run_bending_settings, bending_fields, effects_follow_seed<kBending>},
    {"bending-analytic",
     "three-point bending by the ring-bond beam formula in microseconds: peak_force_N (descent or first bond "
     "failure), beam_stiffness_N_m; honours the effects",
     "bending", true, bending_analytic_defaults, run_bending_analytic_settings, bending_fields,
     effects_follow_seed<kBendingAnalytic>},
    {"derive-bonds", "bond parameters from Eqs 1-10 and Tables A1, A4-A6 beside Table A7, with a verdict per row", "",
     true, derive_bonds_defaults, run_derive_bonds, no_block},
    {"junction-shear",
     "one grain on its grain stalk moved across the junction: failure_force_N, stiffness_N_m, the force-travel curve",
     "junction", true, [] { return junction_test_defaults("shear"); },
     [](const json& s, const ProgressObserver& p) { return run_junction_test_settings("shear", s, p); },
     junction_test_fields, effects_follow_seed<kJunctionShear>},
    {"junction-tensile",
     "one grain pulled off its grain stalk: stiffness_N_m, failure_force_N (Tables A4, A5), the force-travel curve",
     "junction", true, [] { return junction_test_defaults("tensile"); },
     [](const json& s, const ProgressObserver& p) { return run_junction_test_settings("tensile", s, p); },
     junction_test_fields, effects_follow_seed<kJunctionTensile>},
    {"plant", "the whole-plant geometry: counts per part and bond class; a VTK file with run.vtk_prefix", "", true,
     plant_report_defaults, run_plant_report, no_block},
    {"shear", "shear of a 40 mm sample of one structure: stiffness_N_m, failure_force_N, the force-travel curve",
     "shear", true, [] { return sample_test_defaults("shear"); },
     [](const json& s, const ProgressObserver& p) { return run_sample_test_settings("shear", s, p); },
     sample_test_fields, effects_follow_seed<kShear>},
    {"stack-grain-grain", "grain-grain stack angle (30 mm tube lifted): repose_angle_deg", "stack", true,
     [] { return stack_defaults("grain-grain"); },
     [](const json& s, const ProgressObserver& p) { return run_stack_settings("grain-grain", s, p); }, stack_fields,
     always_follows_seed},
    {"stack-grain-stalk",
     "grain-stalk stack angle (80 x 30 x 60 mm box, end wall lifted; rigid stalk pieces): repose_angle_deg", "stack",
     true, [] { return stack_defaults("grain-stalk"); },
     [](const json& s, const ProgressObserver& p) { return run_stack_settings("grain-stalk", s, p); }, stack_fields,
     always_follows_seed},
    {"stack-stalk-stalk",
     "stalk-stalk stack angle (80 x 30 x 60 mm box, end wall lifted; rigid stalk pieces): repose_angle_deg", "stack",
     true, [] { return stack_defaults("stalk-stalk"); },
     [](const json& s, const ProgressObserver& p) { return run_stack_settings("stalk-stalk", s, p); }, stack_fields,
     always_follows_seed},
    {"tensile",
     "tension of a 40 mm sample of one structure: stiffness_N_m, failure_force_N (checks Eqs 5 and 9), the "
     "force-travel curve",
     "tensile", true, [] { return sample_test_defaults("tensile"); },
     [](const json& s, const ProgressObserver& p) { return run_sample_test_settings("tensile", s, p); },
     sample_test_fields, effects_follow_seed<kTensile>},
    {"threshing",
     "pendulum impact on the plants: threshing_rate_pct (threshing.seeds > 1: mean, standard deviation, each seed's)",
     "threshing", true, threshing_defaults, run_threshing_settings, threshing_fields, threshing_follows_seed},
}};
}  // namespace

std::span<const VirtualTest> virtual_tests() { return kTests; }

const VirtualTest* find_virtual_test(const std::string& name) {
  for (const auto& t : kTests)
    if (name == t.name) return &t;
  return nullptr;
}

nlohmann::json run_virtual_test(const std::string& name, const nlohmann::json& settings,
                                const ProgressObserver& progress) {
  const VirtualTest* t = find_virtual_test(name);
  if (!t) {
    std::string names;
    for (const auto& x : kTests) names += (names.empty() ? "" : ", ") + std::string(x.name);
    throw Error("sims.settings.105", "test", "unknown test '" + name + "'; the tests are: " + names);
  }
  return t->run(settings.is_null() ? nlohmann::json::object() : settings, progress);
}

bool virtual_test_seed_dependent(const std::string& name, const nlohmann::json& settings) {
  const VirtualTest* t = find_virtual_test(name);
  return t && t->seed_dependent && t->seed_dependent(settings.is_null() ? nlohmann::json::object() : settings);
}

std::vector<std::string> describe_common_settings() { return describe_common_blocks(); }

}  // namespace ricecal::sims
