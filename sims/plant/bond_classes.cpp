#include "sims/plant/bond_classes.hpp"

#include "sims/article_data.hpp"
#include "sims/detail/checks.hpp"
#include "sims/detail/json_fields.hpp"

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

const std::array<detail::Field<BondParameters>, 5> kFields{{
    {"kn_N_m3", &BondParameters::kn_N_m3, "normal stiffness per unit area (N/m^3)"},
    {"ks_N_m3", &BondParameters::ks_N_m3, "shear stiffness per unit area (N/m^3)"},
    {"sigma_c_Pa", &BondParameters::sigma_c_Pa, "critical normal stress (Pa)"},
    {"tau_c_Pa", &BondParameters::tau_c_Pa, "critical shear stress (Pa)"},
    {"radius_m", &BondParameters::radius_m, "bonded disk radius (m)"},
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

std::vector<Problem> BondParameters::validate(const std::string& path) const {
  std::vector<Problem> out;
  detail::require_positive(out, path + "/kn_N_m3", kn_N_m3);
  detail::require_positive(out, path + "/ks_N_m3", ks_N_m3);
  // Zero strength is allowed (a bond that breaks at once); negative is not.
  detail::require_non_negative(out, path + "/sigma_c_Pa", sigma_c_Pa,
                               "give a strength >= 0 (a very large value makes the bond unbreakable)");
  detail::require_non_negative(out, path + "/tau_c_Pa", tau_c_Pa,
                               "give a strength >= 0 (a very large value makes the bond unbreakable)");
  detail::require_positive(out, path + "/radius_m", radius_m);
  return out;
}

std::vector<Problem> BondTable::validate(const std::string& path) const {
  std::vector<Problem> out;
  for (BondClass c : all_bond_classes()) {
    auto more = (*this)[c].validate(path + "/" + name(c));
    out.insert(out.end(), more.begin(), more.end());
  }
  return out;
}

BondTable bond_table_from_json(const nlohmann::json& j, const std::string& path, BondTable t) {
  std::vector<std::string> keys(kNames.begin(), kNames.end());
  detail::check_keys(j, path, keys);
  for (BondClass c : all_bond_classes())
    if (j.contains(name(c))) detail::read_fields<BondParameters>(j[name(c)], path + "/" + name(c), kFields, t[c]);
  return t;
}

BondTable BondTable::article() {
  static const BondTable t = bond_table_from_json(article_data().at("bond_classes"), "/bond_classes", BondTable{});
  return t;
}

nlohmann::json to_json(const BondTable& t) {
  nlohmann::json j = nlohmann::json::object();
  for (BondClass c : all_bond_classes()) j[name(c)] = detail::write_fields<BondParameters>(t[c], kFields);
  return j;
}

}  // namespace ricecal::sims
