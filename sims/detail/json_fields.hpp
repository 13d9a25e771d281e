#pragma once
// Reading and writing options structs through one table of fields per struct
// (STYLE: parameters are data — the JSON reader, the writer and `ricecal sim
// --list` read the same table). Unknown keys and wrong types are errors that
// name the JSON path and list the known keys.
#include "sims/error.hpp"

#include <nlohmann/json.hpp>

#include <span>
#include <string>
#include <variant>
#include <vector>

namespace ricecal::sims::detail {

template <class T>
struct Field {
  const char* key;  // JSON key (SI unit in the name: _m, _s, _Pa, _deg)
  std::variant<double T::*, int T::*, bool T::*, std::string T::*, std::vector<double> T::*> member;
  const char* help;  // one line, shown by `ricecal sim --list`
};

inline std::string known_keys(const std::vector<std::string>& keys) {
  std::string s;
  for (const auto& k : keys) s += (s.empty() ? "" : ", ") + k;
  return s;
}

// An object whose keys must all be in `allowed` (or "note").
inline void check_keys(const nlohmann::json& j, const std::string& path, const std::vector<std::string>& allowed) {
  if (!j.is_object())
    throw Error("sims.settings.101", path.empty() ? "/" : path,
                "expected a JSON object, got " + std::string(j.type_name()));
  for (auto it = j.begin(); it != j.end(); ++it) {
    bool ok = it.key() == "note";
    for (const auto& a : allowed) ok = ok || a == it.key();
    if (!ok)
      throw Error("sims.settings.102", path + "/" + it.key(),
                  "unknown key '" + it.key() + "'; known keys: " + known_keys(allowed));
  }
}

// Reads `j` (an object) into `out`. Keys listed in `nested` are left to the
// caller; the key "note" (a free comment) is always accepted and ignored.
template <class T>
void read_fields(const nlohmann::json& j, const std::string& path, std::span<const Field<T>> fields, T& out,
                 const std::vector<std::string>& nested = {}) {
  if (!j.is_object())
    throw Error("sims.settings.101", path.empty() ? "/" : path,
                "expected a JSON object, got " + std::string(j.type_name()));
  for (auto it = j.begin(); it != j.end(); ++it) {
    const std::string& key = it.key();
    const std::string where = path + "/" + key;
    if (key == "note") continue;
    bool is_nested = false;
    for (const auto& n : nested) is_nested = is_nested || n == key;
    if (is_nested) continue;
    const Field<T>* f = nullptr;
    for (const auto& cand : fields)
      if (key == cand.key) f = &cand;
    if (!f) {
      std::vector<std::string> keys;
      for (const auto& cand : fields) keys.emplace_back(cand.key);
      for (const auto& n : nested) keys.push_back(n);
      throw Error("sims.settings.102", where, "unknown key '" + key + "'; known keys: " + known_keys(keys));
    }
    const nlohmann::json& v = it.value();
    auto type_error = [&](const char* want) {
      throw Error("sims.settings.103", where,
                  std::string("expected ") + want + ", got " + v.type_name() + " " + v.dump());
    };
    std::visit(
        [&](auto member) {
          using M = std::remove_reference_t<decltype(out.*member)>;
          if constexpr (std::is_same_v<M, double>) {
            if (!v.is_number()) type_error("a number");
            out.*member = v.get<double>();
          } else if constexpr (std::is_same_v<M, int>) {
            if (!v.is_number_integer()) type_error("an integer");
            out.*member = v.get<int>();
          } else if constexpr (std::is_same_v<M, bool>) {
            if (!v.is_boolean()) type_error("true or false");
            out.*member = v.get<bool>();
          } else if constexpr (std::is_same_v<M, std::string>) {
            if (!v.is_string()) type_error("a string");
            out.*member = v.get<std::string>();
          } else {
            if (!v.is_array()) type_error("an array of numbers");
            std::vector<double> xs;
            for (const auto& x : v) {
              if (!x.is_number()) type_error("an array of numbers");
              xs.push_back(x.get<double>());
            }
            out.*member = xs;
          }
        },
        f->member);
  }
}

template <class T>
nlohmann::json write_fields(const T& in, std::span<const Field<T>> fields) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& f : fields) std::visit([&](auto member) { j[f.key] = in.*member; }, f.member);
  return j;
}

// Field descriptions for `ricecal sim --list`: "key: help".
template <class T>
std::vector<std::string> describe_fields(std::span<const Field<T>> fields) {
  std::vector<std::string> out;
  for (const auto& f : fields) out.push_back(std::string(f.key) + ": " + f.help);
  return out;
}

}  // namespace ricecal::sims::detail
