#include "sims/plant/bond_classes.hpp"

#include "sims/article_data.hpp"
#include "sims/field_table.hpp"

namespace ricecal::sims {
namespace {
constexpr std::array<const char*, kBondClassCount> kNames{"grain_stalk",
                                                          "primary_branches",
                                                          "rachis",
                                                          "primary_stalks",
                                                          "secondary_stalks",
                                                          "tertiary_stalks",
                                                          "primary_branches-rachis",
                                                          "rachis-primary_stalk",
                                                          "primary_stalks-secondary_stalks",
                                                          "secondary_stalks-tertiary_stalks"};

// Table A7 spans 6e9-4.7e12 N/m^3; 1e15 keeps a stiffer bond's step (~1/sqrt(S)) affordable.
const std::array<Field<BondParameters>, 5> kFields{{
    {"kn_N_m3", &BondParameters::normal_stiffness_pa_per_m, "N/m^3", above(0, 1e15),
     "normal stiffness per unit area S_n"},
    {"ks_N_m3", &BondParameters::shear_stiffness_pa_per_m, "N/m^3", above(0, 1e15),
     "shear stiffness per unit area S_t"},
    {"sigma_c_Pa", &BondParameters::critical_normal_stress_pa, "Pa", closed(0, 1e12),
     "critical normal stress (0 = breaks under any load)"},
    {"tau_c_Pa", &BondParameters::critical_shear_stress_pa, "Pa", closed(0, 1e12),
     "critical shear stress (0 = breaks under any load)"},
    {"radius_m", &BondParameters::radius_m, "m", above(0, 0.01), "bonded disk radius R_B"},
}};
}  // namespace

const char* name(BondClass c) { return kNames[static_cast<int>(c)]; }

std::optional<BondClass> bond_class_from_name(const std::string& s) {
  for (int i = 0; i < kBondClassCount; ++i)
    if (s == kNames[i]) return static_cast<BondClass>(i);
  return std::nullopt;
}

std::array<BondClass, kBondClassCount> all_bond_classes() {
  std::array<BondClass, kBondClassCount> out{};
  for (int i = 0; i < kBondClassCount; ++i) out[i] = static_cast<BondClass>(i);
  return out;
}

std::vector<Problem> BondTable::validate(const std::string& path) const {
  std::vector<Problem> out;
  for (BondClass c : all_bond_classes()) {
    auto more = validate_fields<BondParameters>((*this)[c], path + "/" + name(c), kFields);
    out.insert(out.end(), more.begin(), more.end());
  }
  return out;
}

BondTable bond_table_from_json(const nlohmann::json& j, const std::string& path, BondTable t) {
  check_keys(j, path, std::vector<std::string>(kNames.begin(), kNames.end()));
  for (BondClass c : all_bond_classes())
    if (j.contains(name(c))) read_fields<BondParameters>(j[name(c)], path + "/" + name(c), kFields, t[c]);
  return t;
}

BondTable BondTable::article() {
  static const BondTable t = bond_table_from_json(article_data().at("bond_classes"), "/bond_classes", BondTable{});
  return t;
}

nlohmann::json to_json(const BondTable& t) {
  nlohmann::json j = nlohmann::json::object();
  for (BondClass c : all_bond_classes()) j[name(c)] = write_fields<BondParameters>(t[c], kFields);
  return j;
}

std::vector<std::string> describe_bond_fields() { return describe_fields<BondParameters>(kFields); }

}  // namespace ricecal::sims
