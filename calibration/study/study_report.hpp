#pragma once
// The report folder of a study, rendered from its result JSON alone (so
// `ricecal report DIR` redraws it from the stored result): report.md for a
// reader, csv/ with every table, plots/ (study_plots.hpp). Files are written
// atomically (temporary file + rename).
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "calibration/study/study_plots.hpp"

namespace ricecal::calibration {

void write_study_report(const nlohmann::ordered_json& result, const std::filesystem::path& folder, bool plots);

// report.md's text.
std::string render_report(const nlohmann::ordered_json& result, const PlotSet& plots);

// The CSV tables: file name -> content.
std::vector<std::pair<std::string, std::string>> study_tables(const nlohmann::ordered_json& result);

// A number for a reader: 4 significant digits, scientific outside 1e-3..1e6; Error
// calibration.output.300 for NaN or infinity (a report shows neither).
std::string readable(double v, int digits = 4);

}  // namespace ricecal::calibration
