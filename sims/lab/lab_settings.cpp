#include "sims/lab/lab_settings.hpp"

#include "sims/article_data.hpp"
#include "sims/field_table.hpp"

namespace ricecal::sims {

RunOptions article_run(const std::string& test) {
  const nlohmann::json& acc = article_data().at("acceleration");
  return acc.contains(test) ? run_options_from_json(acc.at(test), "/acceleration/" + test) : RunOptions{};
}

LabSettings read_lab_settings(const nlohmann::json& s, const std::string& test, const std::string& block) {
  std::vector<std::string> keys{"test", "plant", "bonds", "materials", "contacts", "run"};
  if (!block.empty()) keys.push_back(block);
  check_keys(s, "", keys);
  if (s.contains("test") && (!s["test"].is_string() || s["test"].get<std::string>() != test))
    throw Error(
        "sims.settings.104", "/test",
        "this file is for test " + s["test"].dump() + ", not '" + test + "'; run it with that test or remove the key");
  LabSettings c;
  c.run = article_run(test);
  if (s.contains("plant")) c.plant = plant_options_from_json(s["plant"], "/plant");
  if (s.contains("bonds")) c.bonds = bond_table_from_json(s["bonds"], "/bonds");
  c.materials = material_set_from_json(s.contains("materials") ? &s["materials"] : nullptr,
                                       s.contains("contacts") ? &s["contacts"] : nullptr, "");
  if (s.contains("run")) c.run = run_options_from_json(s["run"], "/run", c.run);
  throw_if_any(c.plant.validate());
  throw_if_any(c.bonds.validate());
  throw_if_any(c.materials.validate());
  return c;
}

nlohmann::json lab_defaults(const std::string& test) {
  const MaterialSet m = MaterialSet::article();
  return {{"test", test},
          {"plant", to_json(PlantOptions::article())},
          {"bonds", to_json(BondTable::article())},
          {"materials", materials_to_json(m)},
          {"contacts", contacts_to_json(m)},
          {"run", to_json(article_run(test))}};
}

nlohmann::json lab_result(const std::string& test, nlohmann::json responses, const std::vector<std::string>& warnings) {
  return {{"test", test}, {"responses", std::move(responses)}, {"warnings", warnings}};
}

std::vector<std::string> describe_common_blocks() {
  std::vector<std::string> out;
  auto block = [&](const std::string& title, const std::vector<std::string>& lines) {
    out.push_back(title);
    for (const auto& l : lines) out.push_back("  " + l);
  };
  block("\"run\" (numerics of every test):", describe_run_options());
  block("\"bonds\": {CLASS: {...}}, CLASS a Table A7 row (grain_stalk, primary_stalks, rachis-primary_stalk, ...):",
        describe_bond_fields());
  block("\"materials\": {NAME: {...}}, NAME grain | branch | stalk | steel | acrylic:", describe_material_fields());
  block("\"contacts\": {\"A-B\": {...}}, A and B two material names (branch uses the stalk rows):",
        describe_contact_fields());
  block("\"plant\": {PART: {...}}:", describe_plant_options());
  return out;
}

}  // namespace ricecal::sims
