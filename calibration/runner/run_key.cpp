#include "calibration/runner/run_key.hpp"

#include "calibration/error.hpp"

#include <xxhash.h>

#include <charconv>
#include <cmath>
#include <cstdio>
#include <fstream>
#include <vector>

namespace ricecal::calibration {
namespace {

// JSON pointer escaping of one key (RFC 6901: ~ -> ~0, / -> ~1).
std::string pointer_token(const std::string& key) {
  if (key.find_first_of("~/") == std::string::npos) return key;
  std::string t;
  for (char c : key) {
    if (c == '~')
      t += "~0";
    else if (c == '/')
      t += "~1";
    else
      t += c;
  }
  return t;
}

void write_double(double v, std::string& out, const std::string& path) {
  if (!std::isfinite(v))
    throw Error("runner.settings.311", path.empty() ? "/" : path,
                "the number is NaN or infinite; settings must be finite numbers (JSON has no NaN)");
  char buf[64];
  const auto [end, ec] = std::to_chars(buf, buf + sizeof buf, v);
  std::string_view text(buf, static_cast<std::size_t>(end - buf));
  out += text;
  if (text.find_first_of(".eE") == std::string_view::npos) out += ".0";
}

// A string as nlohmann writes it; plain printable ASCII (nearly every key)
// without going through the library.
void write_string(const std::string& s, std::string& out) {
  for (const char c : s)
    if (c < 0x20 || c == '"' || c == '\\' || static_cast<unsigned char>(c) >= 0x7f) {
      out += nlohmann::json(s).dump();
      return;
    }
  out += '"';
  out += s;
  out += '"';
}

// `path` is the JSON pointer of `v`, grown and shrunk in place (it only
// appears in an error message).
void write(const nlohmann::json& v, std::string& out, std::string& path) {
  using T = nlohmann::json::value_t;
  const std::size_t mark = path.size();
  switch (v.type()) {
    case T::object: {
      // nlohmann's default object is a std::map: iteration is in key order.
      out += '{';
      bool first = true;
      for (const auto& [k, x] : v.get_ref<const nlohmann::json::object_t&>()) {
        if (!first) out += ',';
        first = false;
        write_string(k, out);
        out += ':';
        path += '/';
        path += pointer_token(k);
        write(x, out, path);
        path.resize(mark);
      }
      out += '}';
      break;
    }
    case T::array: {
      out += '[';
      for (std::size_t i = 0; i < v.size(); ++i) {
        if (i) out += ',';
        path += '/';
        path += std::to_string(i);
        write(v[i], out, path);
        path.resize(mark);
      }
      out += ']';
      break;
    }
    case T::number_float: write_double(v.get<double>(), out, path); break;
    case T::number_integer: out += std::to_string(v.get<std::int64_t>()); break;
    case T::number_unsigned: out += std::to_string(v.get<std::uint64_t>()); break;
    case T::string: write_string(v.get_ref<const std::string&>(), out); break;
    case T::discarded:
    case T::binary:
      throw Error("runner.settings.311", path.empty() ? "/" : path, "not a JSON value that settings can hold");
    default: out += v.dump(); break;  // null, booleans
  }
}

std::string hex128(XXH128_hash_t h) {
  char buf[33];
  std::snprintf(buf, sizeof buf, "%016llx%016llx", static_cast<unsigned long long>(h.high64),
                static_cast<unsigned long long>(h.low64));
  return buf;
}

}  // namespace

std::string canonical_json(const nlohmann::json& value, const std::string& path) {
  std::string out, where = path;
  out.reserve(1024);
  write(value, out, where);
  return out;
}

std::string content_hash(std::string_view bytes) { return hex128(XXH3_128bits(bytes.data(), bytes.size())); }

std::optional<std::string> file_content_hash(const std::filesystem::path& file) {
  std::error_code ec;
  if (!std::filesystem::is_regular_file(file, ec)) return std::nullopt;
  std::ifstream in(file, std::ios::binary);
  if (!in) return std::nullopt;
  XXH3_state_t* state = XXH3_createState();
  XXH3_128bits_reset(state);
  std::vector<char> buf(1 << 16);
  while (in) {
    in.read(buf.data(), static_cast<std::streamsize>(buf.size()));
    XXH3_128bits_update(state, buf.data(), static_cast<std::size_t>(in.gcount()));
  }
  const bool bad = in.bad();
  const XXH128_hash_t h = XXH3_128bits_digest(state);
  XXH3_freeState(state);
  if (bad) return std::nullopt;
  return hex128(h);
}

std::string run_key(const std::string& identity, const std::string& canonical_settings, std::uint64_t seed) {
  std::string text = "ricecal-run/1\n";
  text += std::to_string(identity.size()) + ":" + identity + "\n";
  text += std::to_string(canonical_settings.size()) + ":" + canonical_settings + "\n";
  text += std::to_string(seed);
  return content_hash(text);
}

}  // namespace ricecal::calibration
