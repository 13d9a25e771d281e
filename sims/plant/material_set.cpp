#include "sims/plant/material_set.hpp"

#include "sims/article_data.hpp"
#include "sims/field_table.hpp"

#include <array>

namespace ricecal::sims {
namespace {
// Plant tissue ~1e6-1e9 Pa, steel 2e11 Pa; a stiffer material shrinks the contact step (~1/sqrt(E)).
const std::array<Field<MaterialProps>, 3> kMaterialFields{{
    {"youngs_modulus_Pa", &MaterialProps::youngs_modulus_Pa, "Pa", above(0, 1e12), "Young's modulus E"},
    {"poisson_ratio", &MaterialProps::poisson_ratio, "", closed(-0.99, 0.49), "Poisson ratio nu (Hertz: below 0.5)"},
    {"density_kg_m3", &MaterialProps::density_kg_m3, "kg/m^3", above(0, 1e5), "density rho"},
}};
const std::array<Field<ContactProps>, 3> kContactFields{{
    {"static_friction", &ContactProps::static_friction, "", closed(0, 10), "coefficient of static friction mu_s"},
    {"rolling_friction", &ContactProps::rolling_friction, "", closed(0, 10), "coefficient of rolling friction mu_r"},
    {"restitution", &ContactProps::restitution, "", closed(1e-3, 1), "coefficient of restitution e"},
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
  auto add = [&](std::vector<Problem> more) { out.insert(out.end(), more.begin(), more.end()); };
  for (const auto& [n, m] : materials)
    add(validate_fields<MaterialProps>(m, path + "/materials/" + n, kMaterialFields));
  for (const auto& [n, c] : contacts) add(validate_fields<ContactProps>(c, path + "/contacts/" + n, kContactFields));
  return out;
}

MaterialSet material_set_from_json(const nlohmann::json* materials, const nlohmann::json* contacts,
                                   const std::string& path, MaterialSet m) {
  if (materials) {
    if (!materials->is_object()) throw Error("sims.settings.101", path + "/materials", "expected a JSON object");
    const bool closed = !m.materials.empty();  // over a base set, no new names (building the article's set adds them)
    for (auto it = materials->begin(); it != materials->end(); ++it) {
      if (it.key() == "note") continue;
      // Over a base set (the article's), a name it lacks is an unknown key: no part of a plant or rig uses it.
      if (closed && !m.materials.count(it.key()) && !m.materials.count(fold(it.key()))) {
        std::string names;
        for (const auto& [n, p] : m.materials) names += (names.empty() ? "" : ", ") + n;
        throw Error("sims.settings.172", path + "/materials/" + it.key(),
                    "unknown material; the materials are " + names);
      }
      read_fields<MaterialProps>(it.value(), path + "/materials/" + it.key(), kMaterialFields, m.materials[it.key()]);
    }
  }
  if (contacts) {
    if (!contacts->is_object()) throw Error("sims.settings.101", path + "/contacts", "expected a JSON object");
    const bool closed = !m.contacts.empty();
    for (auto it = contacts->begin(); it != contacts->end(); ++it) {
      if (it.key() == "note") continue;
      const auto dash = it.key().find('-');
      if (dash == std::string::npos)
        throw Error("sims.settings.171", path + "/contacts/" + it.key(),
                    "a contact is named 'a-b' after two materials, e.g. 'grain-steel'");
      const std::string key = pair_key(it.key().substr(0, dash), it.key().substr(dash + 1));
      if (closed && !m.contacts.count(key)) {
        std::string names;
        for (const auto& [n, c] : m.contacts) names += (names.empty() ? "" : ", ") + n;
        throw Error("sims.settings.172", path + "/contacts/" + it.key(), "unknown contact; the contacts are " + names);
      }
      read_fields<ContactProps>(it.value(), path + "/contacts/" + it.key(), kContactFields, m.contacts[key]);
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
  for (const auto& [n, p] : m.materials) j[n] = write_fields<MaterialProps>(p, kMaterialFields);
  return j;
}
std::vector<std::string> describe_material_fields() { return describe_fields<MaterialProps>(kMaterialFields); }
std::vector<std::string> describe_contact_fields() { return describe_fields<ContactProps>(kContactFields); }

nlohmann::json contacts_to_json(const MaterialSet& m) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& [n, c] : m.contacts) j[n] = write_fields<ContactProps>(c, kContactFields);
  return j;
}

}  // namespace ricecal::sims
