#pragma once
// The ten structure classes of Table A7, each with its own parallel-bond
// parameters (EDEM "Hertz-Mindlin with bonding" / Potyondy & Cundall 2004:
// stiffness per unit area, critical stresses, bonded disk radius).
//
// One struct carries a bond's parameters from the settings file to the
// engine: core's. The JSON keys are Table A7's columns and map onto its
// members in the field table (bond_classes.cpp), and nowhere else:
//   kn_N_m3    -> normal_stiffness_pa_per_m  (S_n, N/m^3)
//   ks_N_m3    -> shear_stiffness_pa_per_m   (S_t, N/m^3)
//   sigma_c_Pa -> critical_normal_stress_pa  (sigma_c)
//   tau_c_Pa   -> critical_shear_stress_pa   (tau_c)
//   radius_m   -> radius_m                   (R_B; A = pi R_B^2, I = pi R_B^4/4, J = 2I)
// A strength of 0 (a bond that fails under any load) is allowed in the
// settings; plant_scene places it as the smallest positive stress core takes.
#include "sims/error.hpp"

#include "core/bond.hpp"

#include <nlohmann/json.hpp>

#include <array>
#include <optional>
#include <string>
#include <vector>

namespace ricecal::sims {

enum class BondClass : int {
  grain_stalk = 0,                   // grain stalk-grain and grain stalk-branch bonds (treated as equal, Section 2.6.2)
  primary_branches,                  // along a primary branch
  rachis,                            // along the rachis
  primary_stalks,                    // ring to ring in the primary stalk
  secondary_stalks,                  // ring to ring in the secondary stalk
  tertiary_stalks,                   // ring to ring in the tertiary stalk
  primary_branches_rachis,           // branch base to the rachis
  rachis_primary_stalk,              // rachis base to the top ring of the primary stalk
  primary_stalks_secondary_stalks,   // node between primary and secondary stalk
  secondary_stalks_tertiary_stalks,  // node between secondary and tertiary stalk
};
inline constexpr int kBondClassCount = 10;

// The Table A7 row name ("primary_branches-rachis", ...), as used in JSON.
const char* name(BondClass c);
std::optional<BondClass> bond_class_from_name(const std::string& s);
std::array<BondClass, kBondClassCount> all_bond_classes();

using BondParameters = core::BondParameters;

struct BondTable {
  std::array<BondParameters, kBondClassCount> classes;  // indexed by BondClass
  BondParameters& operator[](BondClass c) { return classes[static_cast<int>(c)]; }
  const BondParameters& operator[](BondClass c) const { return classes[static_cast<int>(c)]; }
  static BondTable article();  // data/article_defaults.json "bond_classes"
  std::vector<Problem> validate(const std::string& path = "/bonds") const;
};

// Reads {"primary_stalks": {"kn_N_m3": ...}, ...} over `base`.
BondTable bond_table_from_json(const nlohmann::json& j, const std::string& path, BondTable base = BondTable::article());
nlohmann::json to_json(const BondTable& t);
std::vector<std::string> describe_bond_fields();  // the fields of one class, for `ricecal sim --list`

}  // namespace ricecal::sims
