#pragma once
// Reading JSON input: every file a verb reads goes through these two
// functions, so that syntax errors name the file, line and column the same
// way everywhere (and input rules tighten in one place).
#include "base/error.hpp"

#include <nlohmann/json.hpp>

#include <string>

namespace ricecal {

// The whole file as text. Throws Error(error_id, path, ...) when it cannot be
// read (missing, a directory, unreadable).
std::string read_text_file(const std::string& path, const std::string& error_id);

// Parses JSON text; `source` names it in messages (a path, "argument -f").
// Throws Error(error_id, "source:line:column", ...) on a syntax error.
nlohmann::json parse_json(const std::string& text, const std::string& source, const std::string& error_id);

// read_text_file + parse_json.
nlohmann::json read_json_file(const std::string& path, const std::string& error_id);

}  // namespace ricecal
