#include "base/detail/source_text.hpp"

#include <algorithm>
#include <cstdio>

namespace ricecal::detail {

namespace {
constexpr std::string_view kUtf8Bom = "\xEF\xBB\xBF";
bool is_continuation(unsigned char c) { return (c & 0xC0) == 0x80; }
}  // namespace

LineColumn line_column(std::string_view text, std::size_t offset) {
  offset = std::min(offset, text.size());
  LineColumn lc;
  std::size_t i = text.substr(0, 3) == kUtf8Bom && offset >= 3 ? 3 : 0;
  for (; i < offset; ++i) {
    const auto c = static_cast<unsigned char>(text[i]);
    if (c == '\n') {
      ++lc.line;
      lc.column = 1;
    } else if (!is_continuation(c)) {
      ++lc.column;
    }
  }
  return lc;
}

std::string place(std::string_view text, std::size_t offset) {
  const LineColumn lc = line_column(text, offset);
  return std::to_string(lc.line) + ":" + std::to_string(lc.column);
}

std::size_t utf8_sequence_length(std::string_view text, std::size_t at) {
  if (at >= text.size()) return 0;
  const auto b = [&](std::size_t k) { return static_cast<unsigned char>(text[at + k]); };
  const unsigned char c = b(0);
  if (c < 0x80) return 1;
  std::size_t n = 0;
  unsigned char lo = 0x80, hi = 0xBF;  // allowed range of the second byte
  if (c >= 0xC2 && c <= 0xDF) {
    n = 2;
  } else if (c >= 0xE0 && c <= 0xEF) {
    n = 3;
    if (c == 0xE0) lo = 0xA0;  // no overlong forms
    if (c == 0xED) hi = 0x9F;  // no UTF-16 surrogates
  } else if (c >= 0xF0 && c <= 0xF4) {
    n = 4;
    if (c == 0xF0) lo = 0x90;  // no overlong forms
    if (c == 0xF4) hi = 0x8F;  // nothing above U+10FFFF
  } else {
    return 0;
  }
  if (at + n > text.size()) return 0;
  if (b(1) < lo || b(1) > hi) return 0;
  for (std::size_t k = 2; k < n; ++k)
    if (!is_continuation(b(k))) return 0;
  return n;
}

std::string printable(std::string_view text, std::size_t max_chars) {
  std::string out;
  std::size_t chars = 0;
  for (std::size_t i = 0; i < text.size();) {
    if (chars == max_chars) {
      out += "...";
      break;
    }
    const auto c = static_cast<unsigned char>(text[i]);
    char buf[8];
    if (c == '\n') {
      out += "\\n";
      ++i;
    } else if (c == '\t') {
      out += "\\t";
      ++i;
    } else if (c < 0x20 || c == 0x7F) {
      std::snprintf(buf, sizeof buf, "\\u%04X", static_cast<unsigned>(c));
      out += buf;
      ++i;
    } else if (const std::size_t n = utf8_sequence_length(text, i); n > 0) {
      out.append(text.substr(i, n));
      i += n;
    } else {
      std::snprintf(buf, sizeof buf, "\\x%02X", static_cast<unsigned>(c));
      out += buf;
      ++i;
    }
    ++chars;
  }
  return out;
}

std::string pointer_text(const std::vector<PointerStep>& path) {
  if (path.empty()) return "/";
  std::string out;
  for (const PointerStep& step : path) {
    out += '/';
    if (step.is_index) {
      out += std::to_string(step.index);
      continue;
    }
    std::string key;
    for (const char c : step.key) {
      if (c == '~')
        key += "~0";
      else if (c == '/')
        key += "~1";
      else
        key += c;
    }
    out += printable(key, 40);
  }
  return out;
}

}  // namespace ricecal::detail
