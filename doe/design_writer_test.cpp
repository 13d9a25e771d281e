#include "doe/design_writer.hpp"

#include <catch2/catch.hpp>

#include <nlohmann/json.hpp>

using namespace ricecal::doe;

namespace {
DesignSpec bbd_spec() {
  DesignSpec s;
  s.type = "bbd";
  // 36.1 and 38.0 code to centre 37.05, half-range 0.95: centre − half-range is 36.099999999999994.
  s.factors = {{"x4", "MPa", 36.1, 38.0}, {"x5", "mm", 0.3, 0.55}, {"x2", "N/m3", 1.2e12, 1.45e12}};
  return s;
}
}  // namespace

TEST_CASE("The design's actual levels at -1 and +1 are the user's numbers as given", "[doe]") {
  const DesignSpec s = bbd_spec();
  const Design d = make_design(s);
  const std::string csv = design_csv(d, s, LevelUnits::actual);
  CHECK_THAT(csv, Catch::StartsWith("run,std,x4,x5,x2\n1,1,36.1,0.3,1.325e+12\n2,2,38,0.3,1.325e+12\n"));
  CHECK_THAT(csv, !Catch::Contains("36.09999"));
  const auto j = nlohmann::json::parse(design_json(d, s, LevelUnits::actual));
  CHECK(j["format"] == "ricecal-design/1");
  CHECK(j["factors"][0]["low"].get<double>() == 36.1);
  CHECK(j["runs"]["units"] == "actual");
  CHECK(j["runs"]["levels"][0][0].get<double>() == 36.1);
  CHECK(j["runs"]["levels"].size() == 17);
  CHECK(j["centre_points"] == 5);
  CHECK_FALSE(j.contains("seed"));
}

TEST_CASE("Coded tables and randomised run orders are written in run order with their seed", "[doe]") {
  DesignSpec s = bbd_spec();
  s.seed = 11;
  const Design d = make_design(s);
  const auto j = nlohmann::json::parse(design_json(d, s, LevelUnits::coded));
  CHECK(j["seed"] == 11);
  for (std::size_t i = 0; i < d.runs(); ++i) {
    const std::size_t row = d.run_order[i];
    CHECK(j["std_order"][i] == d.std_order[row]);
    CHECK(j["runs"]["levels"][i][0].get<double>() == d.coded(static_cast<Eigen::Index>(row), 0));
  }
  const std::string csv = design_csv(d, s, LevelUnits::coded);
  CHECK_THAT(csv, Catch::StartsWith("run,std,x4,x5,x2\n1," + std::to_string(d.std_order[d.run_order[0]]) + ","));
}
