#pragma once
// Turning places in input text into words people can act on: a byte offset
// into "line:column", an untrusted piece of text into something safe to print
// in a one-line message, a path inside a JSON document into a JSON pointer
// (RFC 6901). Used by the JSON reader and the number checks.
#include <cstddef>
#include <string>
#include <string_view>
#include <vector>

namespace ricecal::detail {

struct LineColumn {
  std::size_t line = 1;    // 1-based
  std::size_t column = 1;  // 1-based, in characters (UTF-8 sequences), as editors count
};

// The line and column of the byte at `offset` (clamped to the end of the text).
// A UTF-8 byte-order mark at the start is not counted: editors do not show it.
LineColumn line_column(std::string_view text, std::size_t offset);

// "line:column" of the byte at `offset`.
std::string place(std::string_view text, std::size_t offset);

// The length (1..4) of the well-formed UTF-8 sequence starting at text[at]
// (RFC 3629 table 3-7: no overlong forms, no surrogates, nothing above
// U+10FFFF), or 0 when the bytes there are not UTF-8.
std::size_t utf8_sequence_length(std::string_view text, std::size_t at);

// `text` made safe for a one-line message: control characters become \n, \t,
// \u00XX; bytes that are not UTF-8 become \xNN; after `max_chars` characters
// the rest is cut and "..." appended, so a 300 000-character name stays a
// short message.
std::string printable(std::string_view text, std::size_t max_chars = 60);

// One step of a path into a JSON document: an object key or an array index.
struct PointerStep {
  bool is_index = false;
  std::size_t index = 0;
  std::string key;
};

// The JSON pointer of a path ("/bending/span_m", "/factors/2/high"; "~" and "/"
// inside keys escaped as ~0 and ~1), each key passed through printable() with
// a bound, so that a pointer is always a short, printable string. The empty
// path is the whole document, written "/" as in every ricecal message.
std::string pointer_text(const std::vector<PointerStep>& path);

}  // namespace ricecal::detail
