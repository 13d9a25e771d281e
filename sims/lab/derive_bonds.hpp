#pragma once
// `ricecal sim derive-bonds`: the bond parameters of Eqs 1-10 from Tables A1,
// A4-A6 beside Table A7, with a verdict per row (plant/bond_derivation.hpp),
// as JSON and as the printed table.
#include "sims/lab/progress.hpp"

#include <nlohmann/json.hpp>

namespace ricecal::sims {

nlohmann::json derive_bonds_defaults();
nlohmann::json run_derive_bonds(const nlohmann::json& settings, const ProgressObserver& progress);

}  // namespace ricecal::sims
