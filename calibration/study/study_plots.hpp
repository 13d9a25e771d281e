#pragma once
// The report's plots, drawn with gnuplot (Debian's gnuplot-nox) from a study
// result: Pareto chart of the screening's standardized effects, the path,
// contour plots of the surface for every factor pair, predicted vs actual,
// residuals vs run order, and the verification runs' force-displacement
// curves. Each plot is a data file and a script in plots/ (kept, so a reader
// can redraw it) and an SVG and a PNG. Without gnuplot the scripts are still
// written and the report says the images are missing; a study never fails
// for want of a plot.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

namespace ricecal::calibration {

struct Plot {
  std::string name;    // file stem in plots/ ("pareto", "contour_kn_radius")
  std::string title;   // what it shows
  std::string stage;   // the stage it belongs to ("screening", "path", ...)
  bool drawn = false;  // SVG and PNG exist
};

struct PlotSet {
  std::vector<Plot> plots;
  std::string note;  // why images are missing ("" when drawn)
};

PlotSet write_plots(const nlohmann::ordered_json& result, const std::filesystem::path& folder, bool draw);

// Evaluate a polynomial given as {"Intercept": b0, "x1": b1, "x1*x2": b12, "x1^2": b11} at named values.
double evaluate_terms(const nlohmann::ordered_json& coefficients, const std::vector<std::string>& names,
                      const std::vector<double>& x);

}  // namespace ricecal::calibration
