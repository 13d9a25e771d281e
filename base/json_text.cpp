#include "base/json_text.hpp"

#include <fcntl.h>
#include <sys/stat.h>
#include <unistd.h>

#include <cctype>
#include <cerrno>
#include <cstdio>
#include <cstring>

#include "base/detail/source_text.hpp"
#include "base/detail/strict_json_builder.hpp"

namespace ricecal {

namespace {

std::string size_text(std::size_t bytes) {
  if (bytes < (std::size_t{1} << 20)) return std::to_string(bytes) + " bytes";
  char buf[32];
  std::snprintf(buf, sizeof buf, "%.1f MiB", static_cast<double>(bytes) / (1024.0 * 1024.0));
  return buf;
}

std::string limit_text(std::size_t bytes) {
  if (bytes % (std::size_t{1} << 20) == 0) return std::to_string(bytes >> 20) + " MiB";
  return std::to_string(bytes) + " bytes";
}

// Closes the descriptor on every path out of read_text_file.
struct Descriptor {
  int fd;
  ~Descriptor() {
    if (fd >= 0) ::close(fd);
  }
};

bool is_json_space(char c) { return c == ' ' || c == '\t' || c == '\n' || c == '\r'; }

// The first byte of the document (after a byte-order mark and white space).
std::size_t document_start(const std::string& text) {
  std::size_t i = text.compare(0, 3, "\xEF\xBB\xBF") == 0 ? 3 : 0;
  while (i < text.size() && is_json_space(text[i])) ++i;
  return i;
}

std::string hex_bytes(const std::string& text, std::size_t from, std::size_t to) {
  std::string out;
  for (std::size_t i = from; i <= to && i < text.size(); ++i) {
    char buf[8];
    std::snprintf(buf, sizeof buf, "%s0x%02X", out.empty() ? "" : " ", static_cast<unsigned>(static_cast<unsigned char>(text[i])));
    out += buf;
  }
  return out;
}

// The end of a long lexer token is where the error is; show that end.
std::string token_tail(const std::string& token) {
  constexpr std::size_t kShown = 40;
  if (token.size() <= kShown) return detail::printable(token, kShown);
  std::size_t from = token.size() - kShown;
  while (from < token.size() && (static_cast<unsigned char>(token[from]) & 0xC0) == 0x80) ++from;
  return "..." + detail::printable(std::string_view(token).substr(from), kShown);
}

// Encodings other than UTF-8 and documents without a value, refused before parsing.
void refuse_unusable_text(const std::string& text, const std::string& source, const std::string& error_id,
                          const JsonReadOptions& o) {
  const auto starts = [&](std::string_view prefix) { return text.compare(0, prefix.size(), prefix) == 0; };
  const char* utf = starts(std::string_view("\x00\x00\xFE\xFF", 4)) || starts(std::string_view("\xFF\xFE\x00\x00", 4))
                        ? "UTF-32"
                    : starts("\xFE\xFF") || starts("\xFF\xFE") ? "UTF-16"
                    : text.size() >= 2 && (text[0] == '\0' || text[1] == '\0') ? "UTF-16 or UTF-32"
                                                                               : nullptr;
  if (utf)
    throw Error(error_id, source + ":1:1",
                std::string("the text is ") + utf + ", not UTF-8; save the file as UTF-8 (JSON is UTF-8, RFC 8259 §8.1)");
  if (document_start(text) == text.size())
    throw Error(error_id, source + ":1:1",
                std::string("the document is empty; ") +
                    (o.require_object ? "a JSON object {...} is expected" : "a JSON value is expected"));
}

// The message for an error of the library's lexer at byte `at` (the last byte
// it read); moves `at` back to the first byte of a broken UTF-8 character.
std::string syntax_message(const detail::Stop& s, const std::string& text, std::size_t& at) {
  // nlohmann: "[json.exception.parse_error.101] parse error at line 1, column 2: syntax error while
  // parsing value - invalid literal; last read: 'N'". Keep the description; rebuild the rest safely.
  std::string what = s.library_text;
  if (const auto col = what.find("column "); col != std::string::npos) {
    if (const auto colon = what.find(": ", col); colon != std::string::npos) what = what.substr(colon + 2);
  } else if (const auto bracket = what.find("] "); bracket != std::string::npos) {
    what = what.substr(bracket + 2);
  }
  if (const auto last = what.find("; last read: "); last != std::string::npos) what.resize(last);

  const auto byte = [&](std::size_t i) { return i < text.size() ? static_cast<unsigned char>(text[i]) : 0u; };
  if (what.find("ill-formed UTF-8") != std::string::npos) {
    std::size_t lead = at;
    for (std::size_t back = 1; back <= 3 && back <= at; ++back)
      if (byte(at - back) >= 0xC0) {
        lead = at - back;
        break;
      } else if ((byte(at - back) & 0xC0) != 0x80) {
        break;
      }
    const std::string bytes = hex_bytes(text, lead, at);
    at = lead;
    return "not UTF-8: " + bytes +
           " in a string is not a UTF-8 character; save the file as UTF-8 (Latin-1 or Windows-1252 text looks "
           "like this)";
  }
  if (byte(at) >= 0x80) {
    const bool curly = byte(at) == 0xE2 && byte(at + 1) == 0x80 && byte(at + 2) >= 0x98 && byte(at + 2) <= 0x9D;
    return "not valid JSON: byte " + hex_bytes(text, at, at) + " outside a string" +
           (curly ? " (a typographic quote: write a straight \" instead)" : "; JSON outside strings is plain ASCII");
  }
  std::string msg = "not valid JSON (" + detail::printable(what, 200) + "; last read: '" + token_tail(s.last_token) + "')";
  // The word at the error ("NaN", "-Infinity", "inf"): the lexer's last token may begin earlier.
  std::size_t from = at, to = at;
  while (from > 0 && std::isalpha(byte(from - 1))) --from;
  while (to < text.size() && std::isalpha(byte(to))) ++to;
  std::string word = text.substr(from, to - from);
  for (char& c : word) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  const bool nan_or_inf = word == "nan" || word.compare(0, 3, "inf") == 0;
  if (nan_or_inf) msg += "; NaN and Infinity are not JSON numbers: write a finite value";
  return msg;
}

[[noreturn]] void throw_stop(const detail::Stop& s, const std::string& text, const std::string& source,
                             const std::string& error_id, const JsonReadOptions& o) {
  const auto at = [&](std::size_t offset) { return source + ":" + detail::place(text, offset); };
  switch (s.kind) {
    case detail::StopKind::duplicate_key: {
      const std::size_t first = detail::first_key_offset(text, s.path);
      throw Error(error_id, at(s.offset),
                  "duplicate key: " + detail::pointer_text(s.path) + " is given at " + detail::place(text, first) +
                      " and again at " + detail::place(text, s.offset) +
                      "; keep one of them (JSON readers differ in which one they take)");
    }
    case detail::StopKind::too_deep:
      throw Error(error_id, at(s.offset),
                  "objects and arrays are nested deeper than " + std::to_string(o.max_depth) + " levels (at " +
                      detail::pointer_text(s.path) + "); no ricecal input nests that deep");
    case detail::StopKind::too_many_values:
      throw Error(error_id, at(s.offset),
                  "the document holds more than " + std::to_string(o.max_values) +
                      " values; no ricecal input is that large (split it, or check that this is the right file)");
    case detail::StopKind::underflow:
      throw Error(error_id, at(s.offset),
                  detail::printable(s.last_token, 40) +
                      " is too small for a double (it would be read as 0); write 0, or a value of magnitude above "
                      "1e-308");
    case detail::StopKind::library:
      if (s.library_id == 406) {  // number overflow: the lexer read the whole literal
        const std::size_t start = s.offset >= s.last_token.size() ? s.offset - s.last_token.size() : 0;
        throw Error(error_id, at(start),
                    detail::printable(s.last_token, 40) + " is too large for a double; give a finite value");
      }
      {
        std::size_t last_read = s.offset > 0 ? s.offset - 1 : 0;
        const std::string message = syntax_message(s, text, last_read);
        throw Error(error_id, at(last_read), message);
      }
    case detail::StopKind::none:
      break;
  }
  throw Error(error_id, source, "not valid JSON");
}

const char* article(const std::string& type) {
  return type == "array" || type == "object" ? "an " : type == "null" ? "" : "a ";
}

template <class BasicJson>
BasicJson parse_strictly(const std::string& text, const std::string& source, const std::string& error_id,
                         const JsonReadOptions& o) {
  refuse_unusable_text(text, source, error_id, o);
  BasicJson root;
  const char* position = text.data();
  detail::StrictJsonBuilder<BasicJson> builder(root, text, &position, o.max_depth, o.max_values);
  const bool ok = BasicJson::sax_parse(detail::CountingIterator(text.data(), &position),
                                       detail::CountingIterator(text.data() + text.size(), &position), &builder);
  if (!ok) throw_stop(builder.stop(), text, source, error_id, o);
  if (o.require_object && !root.is_object()) {
    const std::string type = root.type_name();
    throw Error(error_id, source + ":" + detail::place(text, document_start(text)),
                "the document is " + std::string(article(type)) + type + ", not a JSON object {...}" +
                    (root.is_null() ? "; write {} for an object without entries" : ""));
  }
  return root;
}

}  // namespace

std::string read_text_file(const std::string& path, const std::string& error_id, std::size_t max_bytes) {
  if (path.empty()) throw Error(error_id, "(empty path)", "no file given; give the path of a file");
  // O_NONBLOCK: opening a pipe nobody writes to must not wait; cleared before reading.
  Descriptor d{::open(path.c_str(), O_RDONLY | O_CLOEXEC | O_NONBLOCK)};
  if (d.fd < 0) {
    const int e = errno;
    if (e == ENOENT) throw Error(error_id, path, "cannot open the file: it does not exist; check the path");
    if (e == EACCES) throw Error(error_id, path, "cannot open the file: permission denied; check its permissions");
    throw Error(error_id, path, std::string("cannot open the file: ") + std::strerror(e) + "; check the path");
  }
  struct stat st {};
  if (::fstat(d.fd, &st) != 0) throw Error(error_id, path, std::string("cannot read the file: ") + std::strerror(errno));
  if (S_ISDIR(st.st_mode)) throw Error(error_id, path, "is a directory, not a file; give the path of a file");
  if (S_ISREG(st.st_mode) && static_cast<std::size_t>(st.st_size) > max_bytes)
    throw Error(error_id, path,
                "the file is " + size_text(static_cast<std::size_t>(st.st_size)) + "; input files are limited to " +
                    limit_text(max_bytes) + " (is this the right file?)");
  ::fcntl(d.fd, F_SETFL, ::fcntl(d.fd, F_GETFL) & ~O_NONBLOCK);

  std::string text;
  if (S_ISREG(st.st_mode)) text.reserve(static_cast<std::size_t>(st.st_size));
  char buf[1 << 16];
  while (true) {
    const ssize_t n = ::read(d.fd, buf, sizeof buf);
    if (n == 0) break;
    if (n < 0) {
      if (errno == EINTR) continue;
      throw Error(error_id, path, std::string("cannot read the file: ") + std::strerror(errno));
    }
    if (text.size() + static_cast<std::size_t>(n) > max_bytes)
      throw Error(error_id, path,
                  "the input is longer than " + limit_text(max_bytes) + "; input files are limited to " +
                      limit_text(max_bytes) + " (is this the right file?)");
    text.append(buf, static_cast<std::size_t>(n));
  }
  return text;
}

nlohmann::json parse_json(const std::string& text, const std::string& source, const std::string& error_id,
                          const JsonReadOptions& options) {
  return parse_strictly<nlohmann::json>(text, source, error_id, options);
}

nlohmann::ordered_json parse_ordered_json(const std::string& text, const std::string& source,
                                          const std::string& error_id, const JsonReadOptions& options) {
  return parse_strictly<nlohmann::ordered_json>(text, source, error_id, options);
}

nlohmann::json read_json_file(const std::string& path, const std::string& error_id, const JsonReadOptions& options) {
  return parse_json(read_text_file(path, error_id, options.max_file_bytes), path, error_id, options);
}

nlohmann::ordered_json read_ordered_json_file(const std::string& path, const std::string& error_id,
                                              const JsonReadOptions& options) {
  return parse_ordered_json(read_text_file(path, error_id, options.max_file_bytes), path, error_id, options);
}

}  // namespace ricecal
