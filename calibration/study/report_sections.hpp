#pragma once
// The sections of report.md (study_report.cpp puts them in order): the set-up,
// one section per stage, the reachability findings.
#include <nlohmann/json.hpp>
#include <string>

#include "calibration/study/study_plots.hpp"

namespace ricecal::calibration {

std::string setup_section(const nlohmann::ordered_json& result);
std::string stage_section(const nlohmann::ordered_json& result, const nlohmann::ordered_json& stage,
                          const PlotSet& plots);
std::string reachability_section(const nlohmann::ordered_json& result);

}  // namespace ricecal::calibration
