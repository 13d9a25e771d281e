#pragma once
// The run store's key: a content hash of everything that determines a run's
// result — the simulator's identity (name and version), the fully resolved
// settings in a canonical serialisation, and the seed. Equal content gives
// the same key in any process and on any machine; any change gives a new one.
#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <optional>
#include <string>
#include <string_view>

namespace ricecal::calibration {

// Canonical JSON text: object keys in byte order, no whitespace, strings as
// nlohmann escapes them, integers in decimal, floating-point numbers as the
// shortest text that reads back to the same double (std::to_chars), with
// ".0" added when that text looks like an integer (so 1 and 1.0 stay two
// settings, as a simulator may read them differently).
// Throws calibration::Error runner.settings.311 at `path` + the JSON pointer
// of a NaN or infinite number (JSON cannot carry one; a key must not hide it).
std::string canonical_json(const nlohmann::json& value, const std::string& path = "");

// 128-bit XXH3 of the bytes, as 32 lowercase hex digits.
std::string content_hash(std::string_view bytes);

// content_hash of a file's bytes; nullopt when it is not a readable regular file.
std::optional<std::string> file_content_hash(const std::filesystem::path& file);

// The key of one run. The three parts are length-prefixed, so no choice of
// identity or settings text can make two different runs share their input.
std::string run_key(const std::string& identity, const std::string& canonical_settings, std::uint64_t seed);

}  // namespace ricecal::calibration
