#pragma once
// The seed article's numbers as data: sims/data/article_defaults.json, embedded
// into the library at build time (CMake turns the file into a header), so the
// program never reads /work/shared or any file at run time and no article
// number lives in C++ code.
#include <nlohmann/json.hpp>

namespace ricecal::sims {

// The parsed defaults file (parsed once, on first use).
const nlohmann::json& article_data();

}  // namespace ricecal::sims
