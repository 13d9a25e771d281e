#pragma once
// Reads the "stages" list of a study: each entry's options (stage_options.hpp)
// with their defaults, the names it refers to, and the order rules (a path
// needs a screening before it, an optimum a surface, ...; study.schema.109).
#include <vector>

#include "calibration/study/detail/schema_cursor.hpp"
#include "calibration/study/stage_options.hpp"

namespace ricecal::calibration {

struct Study;

std::vector<StageSpec> read_stages(const detail::SchemaCursor& stages, const Study& study);

// The stage kinds (stage_registry.cpp), alphabetical.
const std::vector<std::string>& stage_kinds();

}  // namespace ricecal::calibration
