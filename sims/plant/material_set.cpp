#include "sims/plant/material_set.hpp"

#include "sims/article_data.hpp"
#include "sims/detail/checks.hpp"
#include "sims/detail/json_fields.hpp"

#include <array>

namespace ricecal::sims {
namespace {
const std::array<detail::Field<MaterialProps>, 3> kMaterialFields{{
    {"youngs_modulus_Pa", &MaterialProps::youngs_modulus_Pa, "Young's modulus (Pa)"},
    {"poisson_ratio", &MaterialProps::poisson_ratio, "Poisson ratio"},
    {"density_kg_m3", &MaterialProps::density_kg_m3, "density (kg/m^3)"},
}};
const std::array<detail::Field<ContactProps>, 3> kContactFields{{
    {"static_friction", &ContactProps::static_friction, "coefficient of static friction"},
    {"rolling_friction", &ContactProps::rolling_friction, "coefficient of rolling friction"},
    {"restitution", &ContactProps::restitution, "coefficient of restitution"},
}};
std::string fold(const std::string& m) { return m == "branch" ? "stalk" : m; }
std::string pair_key(const std::string& a, const std::string& b) {
  const std::string x = fold(a), y = fold(b);
  return x < y ? x + "-" + y : y + "-" + x;
}
}  // namespace

const ContactProps& MaterialSet::contact(const std::string& a, const std::string& b) const {
  auto it = contacts.find(pair_key(a, b));
  if (it == contacts.end())
    throw Error("sims.settings.170", "/contacts/" + pair_key(a, b),
                "no contact properties for " + a + " with " + b + "; add them under /contacts");
  return it->second;
}

std::vector<Problem> MaterialSet::validate(const std::string& path) const {
  std::vector<Problem> out;
  for (const auto& [n, m] : materials) {
    const std::string p = path + "/materials/" + n;
    detail::require_positive(out, p + "/youngs_modulus_Pa", m.youngs_modulus_Pa);
    detail::require_range(out, p + "/poisson_ratio", m.poisson_ratio, -0.99, 0.49);
    detail::require_positive(out, p + "/density_kg_m3", m.density_kg_m3);
  }
  for (const auto& [n, c] : contacts) {
    const std::string p = path + "/contacts/" + n;
    detail::require_non_negative(out, p + "/static_friction", c.static_friction);
    detail::require_non_negative(out, p + "/rolling_friction", c.rolling_friction);
    detail::require_range(out, p + "/restitution", c.restitution, 1e-3, 1.0);
  }
  return out;
}

MaterialSet material_set_from_json(const nlohmann::json* materials, const nlohmann::json* contacts,
                                   const std::string& path, MaterialSet m) {
  if (materials) {
    if (!materials->is_object()) throw Error("sims.settings.101", path + "/materials", "expected a JSON object");
    for (auto it = materials->begin(); it != materials->end(); ++it) {
      if (it.key() == "note") continue;
      detail::read_fields<MaterialProps>(it.value(), path + "/materials/" + it.key(), kMaterialFields,
                                         m.materials[it.key()]);
    }
  }
  if (contacts) {
    if (!contacts->is_object()) throw Error("sims.settings.101", path + "/contacts", "expected a JSON object");
    for (auto it = contacts->begin(); it != contacts->end(); ++it) {
      if (it.key() == "note") continue;
      const auto dash = it.key().find('-');
      if (dash == std::string::npos)
        throw Error("sims.settings.171", path + "/contacts/" + it.key(),
                    "a contact is named 'a-b' after two materials, e.g. 'grain-steel'");
      const std::string key = pair_key(it.key().substr(0, dash), it.key().substr(dash + 1));
      detail::read_fields<ContactProps>(it.value(), path + "/contacts/" + it.key(), kContactFields, m.contacts[key]);
    }
  }
  return m;
}

MaterialSet MaterialSet::article() {
  static const MaterialSet m =
      material_set_from_json(&article_data().at("materials"), &article_data().at("contacts"), "", MaterialSet{});
  return m;
}

nlohmann::json materials_to_json(const MaterialSet& m) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [n, p] : m.materials) j[n] = detail::write_fields<MaterialProps>(p, kMaterialFields);
  return j;
}
nlohmann::json contacts_to_json(const MaterialSet& m) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [n, c] : m.contacts) j[n] = detail::write_fields<ContactProps>(c, kContactFields);
  return j;
}

}  // namespace ricecal::sims
