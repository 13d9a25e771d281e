#pragma once
// Reading JSON input: every file a verb reads goes through these functions, so
// that every reader refuses the same things with the same words, naming the
// file, line and column (and the JSON pointer where there is one):
//  - text that is not JSON (RFC 8259): a syntax error, NaN or Infinity, a
//    comment, a trailing comma;
//  - a key given twice in one object (readers disagree on which one wins, so
//    a repeated setting would hide the other) — both places are named;
//  - nesting deeper than JsonReadOptions::max_depth (64), checked while
//    parsing, so a file nested 100 000 deep neither overflows the stack here
//    nor reaches code that walks the document recursively;
//  - more than JsonReadOptions::max_values values (a bound on the memory a
//    document can take: tens of bytes per value);
//  - a number beyond the range of a double (1e400);
//  - bytes that are not UTF-8, and UTF-16/UTF-32 text;
//  - by default (require_object), a document that is empty, null or not an
//    object: settings, studies and results are objects.
// A UTF-8 byte-order mark at the start is accepted and skipped (RFC 8259 §8.1
// lets a parser ignore it; Windows editors write one); columns do not count it.
// Files are refused when they are directories, unreadable or larger than
// kMaxInputFileBytes (64 MiB).
//
// The parse is nlohmann::json's SAX parser (an explicit stack, no recursion)
// driving a builder that checks as it goes; see base/detail/strict_json_builder.hpp.
#include "base/error.hpp"

#include <nlohmann/json.hpp>

#include <cstddef>
#include <string>

namespace ricecal {

// Deepest nesting of objects and arrays accepted by default ({"a": {"b": 1}} has
// depth 2; the deepest ricecal input has depth 6).
inline constexpr std::size_t kMaxJsonDepth = 64;
// Most values (objects, arrays, numbers, strings, true/false/null) in one
// document by default: an analyze-file of 100 000 runs and 12 factors holds 1.3 million.
inline constexpr std::size_t kMaxJsonValues = 10'000'000;
// Largest input file read by default (64 MiB; the largest ricecal input is a few MB).
inline constexpr std::size_t kMaxInputFileBytes = std::size_t{64} << 20;

struct JsonReadOptions {
  bool require_object = true;                   // refuse an empty document, null, or a top-level non-object
  std::size_t max_depth = kMaxJsonDepth;        // deepest nesting of objects and arrays
  std::size_t max_values = kMaxJsonValues;      // most values in the document
  std::size_t max_file_bytes = kMaxInputFileBytes;  // read_*_json_file only: largest file
};

// The whole file as bytes. Throws Error(error_id, path, ...) when it is missing,
// a directory, unreadable or longer than max_bytes (the bound is in the message).
// A pipe or device is read up to max_bytes + 1 bytes, never more.
std::string read_text_file(const std::string& path, const std::string& error_id,
                           std::size_t max_bytes = kMaxInputFileBytes);

// Parses JSON text; `source` names it in messages (a path, "argument -f").
// Throws Error(error_id, "source:line:column", ...) on anything listed at the
// top of this file; the column counts characters.
nlohmann::json parse_json(const std::string& text, const std::string& source, const std::string& error_id,
                          const JsonReadOptions& options = {});

// parse_json keeping the key order of the file (for term lists and results).
nlohmann::ordered_json parse_ordered_json(const std::string& text, const std::string& source,
                                          const std::string& error_id, const JsonReadOptions& options = {});

// read_text_file + parse_json; `path` is the source in messages.
nlohmann::json read_json_file(const std::string& path, const std::string& error_id,
                              const JsonReadOptions& options = {});

// read_text_file + parse_ordered_json.
nlohmann::ordered_json read_ordered_json_file(const std::string& path, const std::string& error_id,
                                              const JsonReadOptions& options = {});

}  // namespace ricecal
