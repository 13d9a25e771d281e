#include "sims/lab/derive_bonds.hpp"

#include "sims/lab/lab_settings.hpp"
#include "sims/plant/bond_derivation.hpp"

namespace ricecal::sims {

nlohmann::json derive_bonds_defaults() { return lab_defaults("derive-bonds"); }

nlohmann::json run_derive_bonds(const nlohmann::json& s, const ProgressObserver&) {
  const LabSettings c = read_lab_settings(s, "derive-bonds", "");
  throw_if_any(c.run.validate());
  const Derivation d = derive_bond_parameters(c.plant);
  nlohmann::json out = lab_result("derive-bonds", to_json(d), {});
  out["table"] = format_table(d);
  return out;
}

}  // namespace ricecal::sims
