#include "sims/lab/lab_settings.hpp"

#include "sims/lab/bending.hpp"
#include "sims/lab/stack.hpp"
#include "sims/lab/tensile_shear.hpp"
#include "sims/lab/threshing.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <limits>

using namespace ricecal::sims;
using nlohmann::json;

namespace {
std::string first_path(const std::vector<Problem>& p) { return p.empty() ? "" : p.front().path; }
}  // namespace

TEST_CASE("The article's default settings of every test validate", "[sims]") {
  const PlantOptions plant = PlantOptions::article();
  CHECK(plant.validate().empty());
  CHECK(BendingOptions::article().validate(plant).empty());
  CHECK(ThreshingOptions::article().validate().empty());
  for (const char* k : {"grain-grain", "stalk-stalk", "grain-stalk"})
    CHECK(StackOptions::article(k).validate(plant).empty());
  CHECK(SampleTestOptions::article("tensile").validate(plant, "/tensile").empty());
  CHECK(SampleTestOptions::article("shear").validate(plant, "/shear").empty());
  CHECK(RunOptions{}.validate().empty());
  CHECK(BondTable::article().validate().empty());
  CHECK(MaterialSet::article().validate().empty());
}

TEST_CASE("Bending defaults are the article's: 150 mm sample of 375 primary rings over a 130 mm span at 60 mm/min",
          "[sims]") {
  const BendingOptions b = BendingOptions::article();
  CHECK(b.stalk == "primary_stalk");
  CHECK(b.sample_length_m == Approx(0.150));
  CHECK(b.span_m == Approx(0.130));
  CHECK(b.loading_speed_m_s == Approx(60e-3 / 60));
  CHECK(b.descent_m == Approx(0.015));
  CHECK(b.rings(PlantOptions::article()) == 375);
}

TEST_CASE("A span longer than the sample is refused with the fix", "[sims]") {
  BendingOptions b = BendingOptions::article();
  b.span_m = 0.16;
  const auto p = b.validate(PlantOptions::article());
  REQUIRE(p.size() == 1);
  CHECK(p[0].id == "sims.settings.211");
  CHECK(p[0].text() ==
        "[sims.settings.211] /bending/span_m: 0.16 m exceeds sample length 0.15 m; shorten the span or lengthen the "
        "sample");
}

TEST_CASE("A sample length that is not a whole number of rings is refused, naming the nearest fit", "[sims]") {
  BendingOptions b = BendingOptions::article();
  b.sample_length_m = 0.15012;
  const auto p = b.validate(PlantOptions::article());
  REQUIRE(!p.empty());
  CHECK(p[0].path == "/bending/sample_length_m");
  CHECK(p[0].message.find("use 0.15 m (375 rings)") != std::string::npos);
}

TEST_CASE("A negative pendulum angle is refused with its range", "[sims]") {
  ThreshingOptions t = ThreshingOptions::article();
  t.release_angle_deg = -30;
  const auto p = t.validate();
  REQUIRE(p.size() == 1);
  CHECK(p[0].id == "sims.settings.113");
  CHECK(
      p[0].text() ==
      "[sims.settings.113] /threshing/release_angle_deg: -30 deg is outside the range (0, 90] deg (release angle from "
      "the vertical): it must be greater than 0 deg");
}

TEST_CASE("NaN settings are refused as not finite", "[sims]") {
  BendingOptions b = BendingOptions::article();
  b.loading_speed_m_s = std::numeric_limits<double>::quiet_NaN();
  const auto p = b.validate(PlantOptions::article());
  REQUIRE(!p.empty());
  CHECK(p[0].id == "sims.settings.110");
  CHECK(first_path(p) == "/bending/loading_speed_m_s");
  BondTable t = BondTable::article();
  t[BondClass::rachis].normal_stiffness_pa_per_m = std::numeric_limits<double>::infinity();
  CHECK(first_path(t.validate()) == "/bonds/rachis/kn_N_m3");
}

TEST_CASE("Unknown keys in test settings name the path and the known keys", "[sims]") {
  try {
    bending_options_from_json(json::parse(R"({"span_m": 0.12, "spam_m": 1})"), "/bending");
    FAIL("accepted an unknown key");
  } catch (const Error& e) {
    CHECK(e.id() == "sims.settings.102");
    CHECK(e.path() == "/bending/spam_m");
    CHECK(std::string(e.what()).find("span_m") != std::string::npos);
  }
  CHECK_THROWS_WITH(bond_table_from_json(json::parse(R"({"rachiss": {}})"), "/bonds"),
                    Catch::Contains("/bonds/rachiss"));
}

TEST_CASE("Stack settings: a segment length that is not whole rings and a test kind that does not exist are refused",
          "[sims]") {
  StackOptions s = StackOptions::article("stalk-stalk");
  CHECK(s.segments == 200);
  s.segment_length_m = 0.0152;
  CHECK(first_path(s.validate(PlantOptions::article())) == "/stack/segment_length_m");
  CHECK_THROWS_WITH(StackOptions::article("grain-pebble"), Catch::Contains("not a stack test"));
}

TEST_CASE("Contacts of branch material fall back to the stalk rows of Table A3", "[sims]") {
  const MaterialSet m = MaterialSet::article();
  CHECK(m.contact("branch", "grain").static_friction == m.contact("stalk", "grain").static_friction);
  CHECK(m.contact("steel", "grain").restitution == m.contact("grain", "steel").restitution);
  CHECK_THROWS_WITH(m.contact("grain", "rubber"), Catch::Contains("/contacts/"));
}

TEST_CASE("Every test's defaults hold the complete settings of every block it reads", "[sims]") {
  const json d = bending_defaults();
  for (const char* block : {"test", "plant", "bonds", "materials", "contacts", "run", "bending"})
    CHECK(d.contains(block));
  CHECK(d.at(json::json_pointer("/bonds/primary_stalks/kn_N_m3")) == 4.05e12);
  CHECK(d.at(json::json_pointer("/run/density_scale")) == 1e6);  // bending's acceleration
  CHECK(d.at(json::json_pointer("/contacts/stalk-steel/static_friction")) == 0.488);
  CHECK(d.at(json::json_pointer("/plant/primary_stalk/rings")) == 607);
  // Read back, the defaults are the settings a run without a file uses.
  const LabSettings c = read_lab_settings(d, "bending", "bending");
  CHECK(to_json(c.bonds) == d.at("bonds"));
  CHECK(to_json(c.run) == d.at("run"));
  CHECK(to_json(bending_options_from_json(d.at("bending"), "/bending")) == d.at("bending"));
  CHECK(threshing_defaults().at("threshing").at("seeds") == 1);
  CHECK(stack_defaults("grain-stalk").at("stack").at("kind") == "grain-stalk");
  CHECK(sample_test_defaults("shear").at("run").at("density_scale") == 1e8);
}

TEST_CASE("Common blocks: a value outside its range names the path, the range and the field", "[sims]") {
  CHECK_THROWS_WITH(
      read_lab_settings(json::parse(R"({"bonds": {"rachis": {"kn_N_m3": -1}}})"), "bending", "bending"),
      Catch::Contains("[sims.settings.113] /bonds/rachis/kn_N_m3: -1 N/m^3 is outside the range (0, 1e+15]"));
  CHECK_THROWS_WITH(
      read_lab_settings(json::parse(R"({"materials": {"grain": {"poisson_ratio": 0.5}}})"), "bending", ""),
      Catch::Contains("/materials/grain/poisson_ratio") && Catch::Contains("at most 0.49"));
  CHECK_THROWS_WITH(
      read_lab_settings(json::parse(R"({"plant": {"primary_stalk": {"rings": 4294967297}}})"), "plant", ""),
      Catch::Contains("/plant/primary_stalk/rings: 4294967297 is outside the range [2, 10000]"));
}
