#pragma once
// The one validator behind both measurement readers: the JSON reader passes its document
// with locations = JSON pointers; the CSV reader builds the same document from its rows and
// maps each pointer to "file.csv:LINE (column NAME)".
#include <functional>
#include <string>

#include <nlohmann/json.hpp>

#include "calibration/diagnosis/measurements.hpp"

namespace ricecal::calibration::detail {

using Locate = std::function<std::string(const std::string& json_pointer)>;

Measurements measurements_from_document(const nlohmann::json& document, const Locate& locate);

// "/" for the root, else the pointer itself (how JSON locations are written in errors).
std::string pointer_location(const std::string& json_pointer);

}  // namespace ricecal::calibration::detail
