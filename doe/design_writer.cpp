#include "doe/design_writer.hpp"

#include <cmath>
#include <sstream>

#include <nlohmann/json.hpp>

#include "base/finite.hpp"
#include "doe/error.hpp"
#include "doe/report.hpp"

namespace ricecal::doe {

namespace {
void check(const Design& d, const DesignSpec& spec) {
  if (spec.factors.size() != d.factors())
    throw Error("doe.design.117", "factors",
                std::to_string(spec.factors.size()) + " factor ranges for a design with " +
                    std::to_string(d.factors()) + " factors");
}

// Row i (0-based, standard order) of the table in run order.
std::vector<std::size_t> rows_in_run_order(const Design& d) {
  std::vector<std::size_t> order(d.runs());
  for (std::size_t i = 0; i < order.size(); ++i) order[i] = d.run_order.empty() ? i : d.run_order[i];
  return order;
}

double level(const Design& d, const DesignSpec& spec, LevelUnits units, std::size_t row, std::size_t factor) {
  const double coded = d.coded(static_cast<Eigen::Index>(row), static_cast<Eigen::Index>(factor));
  if (units == LevelUnits::coded) return coded;
  // The user's own numbers at ±1; every other level follows from the coding.
  if (coded == -1.0) return spec.factors[factor].low;
  if (coded == 1.0) return spec.factors[factor].high;
  const double actual = d.coding[factor].to_actual(coded);
  // An axial point of a range near the largest double lies beyond it: no level to write.
  if (!std::isfinite(actual))
    throw Error("doe.design.120", "factor " + spec.factors[factor].name + "/high",
                "the level at coded " + shortest_text(coded) + " is beyond the range of a double (" +
                    shortest_text(spec.factors[factor].low) + " .. " + shortest_text(spec.factors[factor].high) +
                    " stretched to the design's axial points); rescale the factor (other units)");
  return actual;
}
}  // namespace

std::string design_csv(const Design& d, const DesignSpec& spec, LevelUnits units) {
  check(d, spec);
  std::ostringstream out;
  out << "run,std";
  for (const auto& c : d.coding) out << "," << c.name;
  out << "\n";
  const auto order = rows_in_run_order(d);
  for (std::size_t i = 0; i < order.size(); ++i) {
    out << (i + 1) << "," << d.std_order[order[i]];
    for (std::size_t j = 0; j < d.factors(); ++j) out << "," << shortest_text(level(d, spec, units, order[i], j));
    out << "\n";
  }
  return out.str();
}

std::string design_json(const Design& d, const DesignSpec& spec, LevelUnits units) {
  check(d, spec);
  using Json = nlohmann::ordered_json;
  Json j;
  j["format"] = "ricecal-design/1";
  j["kind"] = d.kind;
  Json fs = Json::array();
  for (const auto& f : spec.factors)
    fs.push_back({{"name", f.name}, {"unit", f.unit}, {"low", f.low}, {"high", f.high}});
  j["factors"] = fs;
  Json levels = Json::array(), std_order = Json::array();
  for (std::size_t i : rows_in_run_order(d)) {
    Json row = Json::array();
    for (std::size_t c = 0; c < d.factors(); ++c) row.push_back(level(d, spec, units, i, c));
    levels.push_back(row);
    std_order.push_back(d.std_order[i]);
  }
  j["runs"] = {{"units", units == LevelUnits::coded ? "coded" : "actual"}, {"levels", levels}};
  j["std_order"] = std_order;
  if (spec.seed) j["seed"] = *spec.seed;
  j["centre_points"] = d.centre_points;
  j["notes"] = d.notes;
  return ricecal::finite_json_text(j, 1, "the design", "doe.design.120");
}

}  // namespace ricecal::doe
