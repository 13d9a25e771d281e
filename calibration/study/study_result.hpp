#pragma once
// The result of a study as data (`"format": "ricecal-study-result/1"`, README
// "Studies"): the study as read, each finished stage's record (design tables
// with responses, the `analyze --json` blocks of every fit, the path table,
// reachability, optimum, verification), the calibrated parameters beside the
// published ones, and where the time went. The report is rendered from this
// alone (`ricecal report DIR`), and `ricecal check` compares it with a golden.
#include <nlohmann/json.hpp>

#include <string>

#include "calibration/study/study.hpp"
#include "calibration/study/study_context.hpp"
#include "calibration/study/study_state.hpp"

namespace ricecal::calibration {

nlohmann::ordered_json study_result(const Study& study, const StudyState& state, const StudyContext& context,
                                    const std::string& status, const std::string& error, double wall_seconds);

}  // namespace ricecal::calibration
