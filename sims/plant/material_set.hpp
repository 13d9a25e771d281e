#pragma once
// Materials of the rice plant and the test rigs (Table 1, Table A1 densities)
// and their contact pairs (Table A3 means). The "branch" material (rachis,
// branches, grain stalks) uses the "stalk" rows of Table A3, as the article
// lumps them together for contacts (Section 2.2).
#include "sims/error.hpp"

#include <nlohmann/json.hpp>

#include <map>
#include <string>
#include <vector>

namespace ricecal::sims {

struct MaterialProps {
  double youngs_modulus_Pa = 0;  // E
  double poisson_ratio = 0;      // nu
  double density_kg_m3 = 0;      // rho
};

struct ContactProps {
  double static_friction = 0;   // mu_s (Table A3)
  double rolling_friction = 0;  // mu_r (Table A3)
  double restitution = 0;       // e (Table A3)
};

struct MaterialSet {
  std::map<std::string, MaterialProps> materials;  // grain, branch, stalk, steel, acrylic
  std::map<std::string, ContactProps> contacts;    // "grain-stalk", ... (names sorted inside the key)

  static MaterialSet article();
  // Contact of two materials; "branch" falls back to "stalk". Throws if absent.
  const ContactProps& contact(const std::string& a, const std::string& b) const;
  std::vector<Problem> validate(const std::string& path = "") const;
};

// Reads {"materials": {...}, "contacts": {...}} parts over `base`.
MaterialSet material_set_from_json(const nlohmann::json* materials, const nlohmann::json* contacts,
                                   const std::string& path, MaterialSet base = MaterialSet::article());
nlohmann::json materials_to_json(const MaterialSet& m);
nlohmann::json contacts_to_json(const MaterialSet& m);
std::vector<std::string> describe_material_fields();  // one material's fields, for `ricecal sim --list`
std::vector<std::string> describe_contact_fields();   // one contact pair's fields

}  // namespace ricecal::sims
