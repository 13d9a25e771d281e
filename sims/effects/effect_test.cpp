#include "sims/effects/effect.hpp"
#include "sims/lab/lab_settings.hpp"
#include "sims/lab/virtual_test.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <string>

using namespace ricecal::sims;
using nlohmann::json;

TEST_CASE("Effects catalog: alphabetical, every parameter's absent value inside its range, known tests", "[sims]") {
  const json cat = effect_catalog();
  REQUIRE(cat.size() == effects().size());
  for (std::size_t i = 1; i < cat.size(); ++i) CHECK(cat[i - 1]["name"] < cat[i]["name"]);
  for (const Effect* e : effects()) {
    INFO(e->name);
    CHECK(std::string(e->description).size() > 80);
    CHECK((e->kind == EffectKind::parameter_transform) == (e->transform != nullptr));
    for (const auto& p : e->parameters) CHECK(p.limits.contains(p.absent));
    for (const char* t : e->tests) CHECK(find_virtual_test(t) != nullptr);
  }
  json lr;
  for (const auto& e : cat)
    if (e["name"] == "loading_rate") lr = e;
  CHECK(lr["name"] == "loading_rate");
  CHECK(lr["kind"] == "parameter_transform");
  CHECK(lr["parameters"][0]["name"] == "stiffness_per_decade");
  CHECK(lr["parameters"][0]["absent"] == 0.0);
  CHECK(lr["covariates"][0] == "/bending/loading_speed_m_s");
  // Filtered to one test: only the effects that act on it.
  for (const auto& e : effect_catalog("stack-grain-grain")) CHECK(e["name"] != "loading_rate");
}

TEST_CASE("Every test's defaults list the effects that act on it at their absent values, and covariates {}", "[sims]") {
  for (const auto& t : virtual_tests()) {
    INFO(t.name);
    const json d = t.defaults();
    REQUIRE(d.contains("effects"));
    CHECK(d["covariates"] == json::object());
    for (const auto& [name, params] : d["effects"].items()) {
      const Effect* e = find_effect(name);
      REQUIRE(e);
      CHECK(applies_to(*e, t.name));
      for (const auto& p : e->parameters) CHECK(params[p.name].get<double>() == p.absent);
    }
  }
  CHECK(find_virtual_test("bending")->defaults()["effects"].contains("loading_rate"));
}

TEST_CASE("Bad effects and covariates blocks are sims.settings errors naming the JSON path", "[sims]") {
  auto error_of = [](const json& s, const std::string& test = "bending-analytic") {
    try {
      (void)read_lab_settings(s, test, "bending");
    } catch (const Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CHECK_THAT(error_of({{"effects", {{"humidity", json::object()}}}}),
             Catch::Contains("[sims.settings.180] /effects/humidity") && Catch::Contains("loading_rate"));
  CHECK_THAT(error_of({{"effects", {{"loading_rate", {{"stiffness", 0.1}}}}}}),
             Catch::Contains("/effects/loading_rate/stiffness") && Catch::Contains("unknown key"));
  CHECK_THAT(error_of({{"effects", {{"loading_rate", {{"stiffness_per_decade", 3.0}}}}}}),
             Catch::Contains("[sims.settings.113] /effects/loading_rate/stiffness_per_decade"));
  CHECK_THAT(error_of({{"effects", {{"loading_rate", {{"stiffness_per_decade", "high"}}}}}}),
             Catch::Contains("[sims.settings.103] /effects/loading_rate/stiffness_per_decade"));
  CHECK_THAT(error_of({{"effects", {{"loading_rate", 0.1}}}}), Catch::Contains("/effects/loading_rate"));
  CHECK_THAT(error_of({{"effects", {{"loading_rate", {{"stiffness_per_decade", 0.1}}}}}}, "stack-grain-grain"),
             Catch::Contains("[sims.settings.181] /effects/loading_rate") && Catch::Contains("bending"));
  CHECK_THAT(error_of({{"covariates", {{"moisture_content_pct", "wet"}}}}),
             Catch::Contains("[sims.settings.182] /covariates/moisture_content_pct"));
  CHECK_THAT(error_of({{"covariates", json::array()}}), Catch::Contains("/covariates"));
  // A transform that takes a parameter out of the engine's range names the effects and the parameter.
  CHECK_THAT(error_of({{"effects", {{"moisture", {{"friction_per_pct", 0.2}}}}},
                       {"covariates", {{"moisture_content_pct", 95}}}}),
             Catch::Contains("[sims.settings.183] /effects") && Catch::Contains("static_friction"));
}

TEST_CASE("Parameter transforms: loading_rate scales every bond class by exp(a log10(v/v_ref)), moisture also friction",
          "[sims]") {
  const LabSettings base = read_lab_settings(json::object(), "bending", "bending");
  const json s = {{"bending", {{"loading_speed_m_s", 5e-2}}},
                  {"effects",
                   {{"loading_rate", {{"stiffness_per_decade", 0.1}, {"strength_per_decade", -0.05}}},
                    {"moisture", {{"stiffness_per_pct", -0.01}, {"friction_per_pct", 0.02}, {"reference_pct", 50}}}}},
                  {"covariates", {{"moisture_content_pct", 60}}}};
  const LabSettings c = read_lab_settings(s, "bending", "bending");
  CHECK(c.warnings.empty());
  const double x = std::log10(5e-2 / 5e-4);  // 2 decades above the reference
  for (const BondClass k : all_bond_classes()) {
    CHECK(c.bonds[k].normal_stiffness_pa_per_m ==
          Approx(base.bonds[k].normal_stiffness_pa_per_m * std::exp(0.1 * x) * std::exp(-0.01 * 10)).epsilon(1e-14));
    CHECK(c.bonds[k].shear_stiffness_pa_per_m ==
          Approx(base.bonds[k].shear_stiffness_pa_per_m * std::exp(0.1 * x - 0.1)).epsilon(1e-14));
    CHECK(c.bonds[k].critical_normal_stress_pa ==
          Approx(base.bonds[k].critical_normal_stress_pa * std::exp(-0.05 * x)).epsilon(1e-14));
  }
  for (const auto& [pair, contact] : c.materials.contacts) {
    CHECK(contact.static_friction == Approx(base.materials.contacts.at(pair).static_friction * std::exp(0.2)));
    CHECK(contact.rolling_friction == Approx(base.materials.contacts.at(pair).rolling_friction * std::exp(0.2)));
  }
  // Without the covariate: the reference moisture (no change) and a warning.
  const LabSettings no_cov =
      read_lab_settings({{"effects", {{"moisture", {{"stiffness_per_pct", 0.05}}}}}}, "bending", "bending");
  REQUIRE(no_cov.warnings.size() == 1);
  CHECK_THAT(no_cov.warnings[0], Catch::Contains("moisture_content_pct"));
  CHECK(no_cov.bonds[BondClass::primary_stalks].normal_stiffness_pa_per_m ==
        base.bonds[BondClass::primary_stalks].normal_stiffness_pa_per_m);
  // Listed at absent: not applied, no warning.
  const LabSettings absent = read_lab_settings(find_virtual_test("bending")->defaults(), "bending", "bending");
  CHECK(absent.effects.empty());
  CHECK(absent.warnings.empty());
}
