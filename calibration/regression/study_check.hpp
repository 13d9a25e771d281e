#pragma once
// Regression check of a study result (`"format": "ricecal-study-result/1"`,
// `ricecal run STUDY`) against a stored golden: every fit of every stage (the
// screening's and each surface region's `analyze --json` blocks, compared as
// check.hpp compares analyze results), every run's responses in the design
// tables, the path's responses and chosen step, the least-squares estimates with their
// standard errors and chi2, and the verification runs.
// Paths of moved values start with the stage: "screening/peak_force_N/anova/kn/ss",
// "surface[0]/table/run 3/peak_force_N", "verification/peak_force_N/mean".
#include <nlohmann/json.hpp>
#include <vector>

#include "calibration/regression/check.hpp"

namespace ricecal::calibration {

bool is_study_result(const nlohmann::ordered_json& j);

// Throws check.input.401 when either document is not a study result.
std::vector<MovedValue> check_study_result(const nlohmann::ordered_json& result, const nlohmann::ordered_json& golden,
                                           const CheckOptions& options = {});

}  // namespace ricecal::calibration
