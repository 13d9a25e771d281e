#include "sims/lab/lab_settings.hpp"

#include "sims/article_data.hpp"
#include "sims/field_table.hpp"
#include "sims/lab/virtual_test.hpp"

namespace ricecal::sims {

RunOptions article_run(const std::string& test) {
  const nlohmann::json& acc = article_data().at("acceleration");
  return acc.contains(test) ? run_options_from_json(acc.at(test), "/acceleration/" + test) : RunOptions{};
}

namespace {
// A setting an effect reads (e.g. /bending/loading_speed_m_s): from the
// settings file, else from the test's defaults (built once, when needed).
std::optional<double> number_at(const nlohmann::json& j, const std::string& pointer) {
  const nlohmann::json::json_pointer p(pointer);
  if (j.contains(p) && j[p].is_number()) return j[p].get<double>();
  return std::nullopt;
}

void apply_effects(const nlohmann::json& s, const std::string& test, LabSettings& c) {
  const nlohmann::json& cov = c.effects.covariates;
  std::optional<nlohmann::json> defaults;
  const EffectConditions conditions(
      [&](const std::string& n) -> std::optional<double> {
        return cov.contains(n) ? std::optional<double>(cov[n].get<double>()) : std::nullopt;
      },
      [&](const std::string& p) {
        if (auto x = number_at(s, p)) return x;
        if (!defaults) {
          const VirtualTest* t = find_virtual_test(test);
          defaults = t ? t->defaults() : nlohmann::json::object();
        }
        return number_at(*defaults, p);
      },
      &c.warnings);
  c.effects.transform(conditions, c.bonds, c.materials);
  // The transformed values must still be values the engine accepts.
  std::vector<Problem> problems = c.bonds.validate();
  for (auto& p : c.materials.validate()) problems.push_back(p);
  if (!problems.empty())
    throw Error("sims.settings.183", "/effects",
                "the effects take a parameter outside its range: " + problems.front().text() +
                    "; use smaller effect parameters or conditions closer to the reference");
}
}  // namespace

LabSettings read_lab_settings(const nlohmann::json& s, const std::string& test, const std::string& block) {
  std::vector<std::string> keys{"test", "plant", "bonds", "materials", "contacts", "run", "effects", "covariates"};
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
  c.effects = read_effects(s, test);
  if (!c.effects.empty()) apply_effects(s, test, c);
  return c;
}

nlohmann::json lab_defaults(const std::string& test) {
  const MaterialSet m = MaterialSet::article();
  return {{"test", test},
          {"plant", to_json(PlantOptions::article())},
          {"bonds", to_json(BondTable::article())},
          {"materials", materials_to_json(m)},
          {"contacts", contacts_to_json(m)},
          {"run", to_json(article_run(test))},
          {"effects", default_effects(test)},
          {"covariates", nlohmann::json::object()}};
}

nlohmann::json lab_result(const std::string& test, nlohmann::json responses, const std::vector<std::string>& warnings) {
  return {{"test", test}, {"responses", std::move(responses)}, {"warnings", warnings}};
}

nlohmann::json lab_result(const std::string& test, nlohmann::json responses, const LabSettings& settings,
                          const std::vector<std::string>& warnings) {
  std::vector<std::string> all = settings.warnings;
  all.insert(all.end(), warnings.begin(), warnings.end());
  return lab_result(test, std::move(responses), all);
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
  out.push_back(
      "\"effects\": {EFFECT: {PARAMETER: value}}: physical effects (ricecal sim --effects lists them with their "
      "parameters); \"covariates\": {NAME: value}: measured conditions they read (moisture_content_pct, ...)");
  return out;
}

}  // namespace ricecal::sims
