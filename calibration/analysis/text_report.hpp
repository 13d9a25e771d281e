#pragma once
// The text output of `ricecal analyze`, laid out like Design-Expert's ANOVA page:
// per response the ANOVA table, the fit's warnings (in words), fit statistics,
// coefficients, the equations in coded and actual units, the elimination steps and the
// reduced model when a term was removed, then the optimisation solutions.
#include <string>

#include "calibration/analysis/analysis.hpp"

namespace ricecal::calibration {

std::string text_report(const AnalyzeFile& file, const Analysis& analysis);

}  // namespace ricecal::calibration
