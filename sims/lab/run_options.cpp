#include "sims/lab/run_options.hpp"

#include "sims/field_table.hpp"

#include <array>

namespace ricecal::sims {
namespace {
// 2^53 - 1: the largest seed every JSON reader holds exactly.
constexpr double kMaxSeed = 9007199254740991.0;

const std::array<Field<RunOptions>, 21> kRunFields{{
    {"time_step_s", &RunOptions::time_step_s, "s", closed(0, 1e-3),
     "explicit time step; 0 = time_step_fraction x stable step"},
    {"time_step_fraction", &RunOptions::time_step_fraction, "", above(0, 1), "fraction of the stable step"},
    {"damping", &RunOptions::damping, "", one_of("none|local"), "damping (local: quasi-static tests only)"},
    {"rolling_model", &RunOptions::rolling_model, "", one_of("cdt|epsd"), "rolling resistance (cdt: EDEM standard)"},
    {"local_damping", &RunOptions::local_damping, "", below(0, 1), "local damping alpha"},
    {"epsd_viscous_damping", &RunOptions::epsd_viscous_damping, "", closed(0, 1),
     "viscous damping ratio of the epsd rolling dashpot"},
    {"contact_model", &RunOptions::contact_model, "", one_of("hertz_mindlin|hooke"),
     "contact law (hertz_mindlin: EDEM/LIGGGHTS standard; hooke: linear spring-dashpot)"},
    {"hooke_characteristic_speed_m_s", &RunOptions::hooke_characteristic_speed_m_s, "m/s", closed(0, 1e3),
     "hooke stiffness: Hertz's overlap at this impact speed; 0 = impact_speed_m_s in use"},
    {"total_tangential_limit", &RunOptions::total_tangential_limit, "", yes_no(),
     "Coulomb limit caps spring + dashpot (false: the spring alone, as LIGGGHTS)"},
    {"clip_tensile_normal", &RunOptions::clip_tensile_normal, "", yes_no(),
     "the damped normal force is never tensile (false: as LIGGGHTS' default)"},
    {"max_rayleigh_fraction", &RunOptions::max_rayleigh_fraction, "", above(0, 1),
     "stable contact step as a fraction of the Rayleigh time"},
    {"steps_per_contact", &RunOptions::steps_per_contact, "", closed(5, 1e4),
     "the automatic step resolves an impact at impact_speed_m_s in this many steps"},
    {"impact_speed_m_s", &RunOptions::impact_speed_m_s, "m/s", closed(0, 1e3),
     "largest expected impact speed; 0 = from the scene's initial and prescribed speeds"},
    {"density_scale", &RunOptions::density_scale, "", closed(1, 1e12),
     "mass scaling for quasi-static tests (gravity divided by it)"},
    {"threads", &RunOptions::threads, "", closed(0, 256), "OpenMP threads inside the run (0 = core's choice)"},
    {"seed", &RunOptions::seed, "", closed(0, kMaxSeed), "seed varying the run's random parts (up to 2^53 - 1)"},
    {"csv_path", &RunOptions::csv_path, "", any_text(), "write the response curve as CSV here"},
    {"vtk_prefix", &RunOptions::vtk_prefix, "", any_text(), "write VTK snapshots with this prefix"},
    {"vtk_frames", &RunOptions::vtk_frames, "", closed(0, 10000), "number of VTK snapshots"},
    {"max_bond_steps", &RunOptions::max_bond_steps, "", above(0, 1e13),
     "refuse runs costing more element-steps (1e13: ~40 days at 3e6 per s)"},
    {"max_elements", &RunOptions::max_elements, "", above(0, 1e9),
     "refuse scenes of more spheres + bonds (counted from the settings before anything is built)"},
}};
}  // namespace

std::vector<Problem> RunOptions::validate(const std::string& path) const {
  return validate_fields<RunOptions>(*this, path, kRunFields);
}

RunOptions run_options_from_json(const nlohmann::json& j, const std::string& path, RunOptions b) {
  read_fields<RunOptions>(j, path, kRunFields, b);
  return b;
}
nlohmann::json to_json(const RunOptions& o) { return write_fields<RunOptions>(o, kRunFields); }
std::vector<std::string> describe_run_options() { return describe_fields<RunOptions>(kRunFields); }

}  // namespace ricecal::sims
