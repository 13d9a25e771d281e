#pragma once
// The audit as JSON (`ricecal reproduce DIR --json OUT`, format "ricecal-reproduce/1"):
// per file the blocks with every cell {row, column, printed, computed, agrees,
// explanation} and the explanations {kind, block, text, cells}.
#include <nlohmann/json.hpp>

#include "calibration/audit/audit.hpp"

namespace ricecal::calibration {

nlohmann::ordered_json audit_json(const FileAudit& audit);

}  // namespace ricecal::calibration
