#pragma once
// Parameters as data: every settings struct of sims/ has one table of fields,
// and the JSON reader, validate(), the JSON writer (`ricecal sim TEST
// --defaults`) and the `ricecal sim --list` text all read that table. A row
// holds the JSON key, the member it fills, the SI unit, the physical range
// and a one-line help, so adding a parameter is one member and one row.
//
// Numbers must be finite and inside their range (each bound inclusive or
// not); integers are read as integers and checked against their bounds before
// they are stored (a JSON 4294967297 is refused, never wrapped); text fields
// may list their allowed values. Unknown keys and wrong types are errors that
// name the JSON path.
#include "sims/error.hpp"

#include <nlohmann/json.hpp>

#include <cmath>
#include <cstdint>
#include <limits>
#include <span>
#include <string>
#include <type_traits>
#include <variant>
#include <vector>

namespace ricecal::sims {

// The allowed values of a field: a numeric interval (for a number, and for
// each element of a list of numbers) or, for text, the '|'-separated choices
// (nullptr: any text).
struct Limits {
  double min = -std::numeric_limits<double>::max();
  double max = std::numeric_limits<double>::max();
  bool min_open = false, max_open = false;
  const char* choices = nullptr;
  bool contains(double x) const { return (min_open ? x > min : x >= min) && (max_open ? x < max : x <= max); }
  std::string text() const;  // "(0, 0.5]", "[1, 1e+06]" or "none|local"
};
constexpr Limits closed(double lo, double hi) { return {lo, hi, false, false, nullptr}; }  // [lo, hi]
constexpr Limits above(double lo, double hi) { return {lo, hi, true, false, nullptr}; }    // (lo, hi]
constexpr Limits below(double lo, double hi) { return {lo, hi, false, true, nullptr}; }    // [lo, hi)
constexpr Limits one_of(const char* choices) {
  Limits l;
  l.choices = choices;
  return l;
}
constexpr Limits any_text() { return {}; }
constexpr Limits yes_no() { return {}; }

template <class T>
using FieldMember =
    std::variant<double T::*, int T::*, std::int64_t T::*, bool T::*, std::string T::*, std::vector<double> T::*>;

template <class T>
struct Field {
  const char* key;  // JSON key (the SI unit in the name: _m, _s, _Pa, _deg)
  FieldMember<T> member;
  const char* unit;  // SI unit of the value; "" for counts, ratios, flags and text
  Limits limits;
  const char* help;  // one line for `ricecal sim --list`
};

// A number as messages print it (6 significant digits).
std::string format_number(double x);
// The message of a value outside its limits: what bound it breaks, the range and what the field is.
std::string limits_message(double value, const char* unit, const Limits& limits, const char* help);
std::string not_finite_message(double value, const char* unit, const Limits& limits);
// Whether `value` is one of the limits' choices, and the message when it is not.
bool is_choice(const Limits& limits, const std::string& value);
std::string choice_message(const std::string& value, const Limits& limits, const char* help);
// An object whose keys must all be in `allowed` (or "note", a free comment).
void check_keys(const nlohmann::json& j, const std::string& path, const std::vector<std::string>& allowed);
// "key  unit  range  help", aligned, for `ricecal sim --list`.
std::string describe_field(const char* key, const char* unit, const Limits& limits, const char* help);

// Reads `j` (an object) into `out`: only the keys present change. Keys in
// `nested` are left to the caller; "note" is accepted and ignored.
template <class T>
void read_fields(const nlohmann::json& j, const std::string& path, std::span<const Field<T>> fields, T& out,
                 const std::vector<std::string>& nested = {}) {
  std::vector<std::string> keys;
  for (const auto& f : fields) keys.emplace_back(f.key);
  keys.insert(keys.end(), nested.begin(), nested.end());
  check_keys(j, path, keys);
  for (auto it = j.begin(); it != j.end(); ++it) {
    const Field<T>* f = nullptr;
    for (const auto& candidate : fields)
      if (it.key() == candidate.key) f = &candidate;
    if (!f) continue;  // "note" or a nested block
    const std::string where = path + "/" + it.key();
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
          } else if constexpr (std::is_same_v<M, int> || std::is_same_v<M, std::int64_t>) {
            // JSON has one number type: 1e9 and 1000000000.0 are the integer 10^9 (as in
            // base/json_number.hpp). A value that is not whole is no integer; a whole one outside
            // the limits is out of range, checked on the value as given before it is stored, so
            // that it is never wrapped into the member.
            if (!v.is_number()) type_error("an integer");
            const double x = v.is_number_unsigned()  ? static_cast<double>(v.get<std::uint64_t>())
                             : v.is_number_integer() ? static_cast<double>(v.get<std::int64_t>())
                                                     : v.get<double>();
            if (v.is_number_float() && !(std::isfinite(x) && std::floor(x) == x)) type_error("an integer");
            if (!f->limits.contains(x))
              throw Error("sims.settings.113", where, limits_message(x, f->unit, f->limits, f->help));
            if (!(x >= static_cast<double>(std::numeric_limits<M>::min()) &&
                  x <= static_cast<double>(std::numeric_limits<M>::max())))
              throw Error("sims.settings.113", where,
                          format_number(x) + " is out of range: an integer setting holds at most " +
                              format_number(static_cast<double>(std::numeric_limits<M>::max())));
            out.*member = v.is_number_float() ? static_cast<M>(x) : static_cast<M>(v.get<std::int64_t>());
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

// Every field of `in` against its limits: not finite (sims.settings.110),
// outside the range (113), not one of the choices (115).
template <class T>
std::vector<Problem> validate_fields(const T& in, const std::string& path, std::span<const Field<T>> fields) {
  std::vector<Problem> out;
  auto number = [&](const std::string& where, double x, const Field<T>& f) {
    if (!std::isfinite(x))
      out.push_back({"sims.settings.110", where, not_finite_message(x, f.unit, f.limits)});
    else if (!f.limits.contains(x))
      out.push_back({"sims.settings.113", where, limits_message(x, f.unit, f.limits, f.help)});
  };
  for (const auto& f : fields) {
    const std::string where = path + "/" + f.key;
    std::visit(
        [&](auto member) {
          using M = std::remove_cvref_t<decltype(in.*member)>;
          if constexpr (std::is_same_v<M, double> || std::is_same_v<M, int> || std::is_same_v<M, std::int64_t>) {
            number(where, static_cast<double>(in.*member), f);
          } else if constexpr (std::is_same_v<M, std::string>) {
            if (f.limits.choices && !is_choice(f.limits, in.*member))
              out.push_back({"sims.settings.115", where, choice_message(in.*member, f.limits, f.help)});
          } else if constexpr (std::is_same_v<M, std::vector<double>>) {
            const auto& xs = in.*member;
            for (std::size_t i = 0; i < xs.size(); ++i) number(where + "/" + std::to_string(i), xs[i], f);
          }
        },
        f.member);
  }
  return out;
}

template <class T>
nlohmann::json write_fields(const T& in, std::span<const Field<T>> fields) {
  nlohmann::json j = nlohmann::json::object();
  for (const auto& f : fields) std::visit([&](auto member) { j[f.key] = in.*member; }, f.member);
  return j;
}

template <class T>
std::vector<std::string> describe_fields(std::span<const Field<T>> fields) {
  std::vector<std::string> out;
  for (const auto& f : fields) {
    const bool flag = std::holds_alternative<bool T::*>(f.member);
    const bool text = std::holds_alternative<std::string T::*>(f.member);
    const Limits shown = flag ? one_of("true|false") : f.limits;
    out.push_back(describe_field(f.key, f.unit, text && !f.limits.choices ? one_of("text") : shown, f.help));
  }
  return out;
}

}  // namespace ricecal::sims
