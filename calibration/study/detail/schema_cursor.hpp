#pragma once
// A read position in a study file that knows its JSON pointer, so every schema
// error names the exact field ("/factors/2/high") with the study's error ids
// (study.schema.1xx, listed in calibration/study/study.hpp).
#include <nlohmann/json.hpp>

#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

namespace ricecal::calibration::detail {

class SchemaCursor {
 public:
  SchemaCursor(const nlohmann::json& json, std::string pointer) : json_(&json), pointer_(std::move(pointer)) {}

  const nlohmann::json& json() const { return *json_; }
  const std::string& pointer() const { return pointer_; }  // "" for the document root
  std::string where() const { return pointer_.empty() ? "/" : pointer_; }

  bool has(const std::string& key) const;
  SchemaCursor at(const std::string& key) const;  // study.schema.102 when missing
  std::optional<SchemaCursor> find(const std::string& key) const;
  std::size_t size() const;  // array length (study.schema.103 if not an array)
  SchemaCursor at(std::size_t index) const;

  // Rejects keys outside `allowed` (study.schema.101, listing them).
  void require_object(std::initializer_list<const char*> allowed) const;
  void require_object(const std::vector<std::string>& allowed) const;
  void require_array() const;
  bool is_array() const { return json_->is_array(); }
  bool is_object() const { return json_->is_object(); }
  bool is_string() const { return json_->is_string(); }

  double number() const;  // finite; "NaN"/"Inf" strings give study.schema.105
  double positive() const;
  std::string text() const;
  std::string one_of(std::initializer_list<const char*> choices) const;  // a string among choices
  bool boolean() const;
  long long integer(long long min, long long max) const;  // whole number in [min, max]
  std::vector<std::string> texts() const;                 // array of strings

  // Optional members with defaults.
  double number_or(const std::string& key, double fallback) const;
  long long integer_or(const std::string& key, long long fallback, long long min, long long max) const;
  bool boolean_or(const std::string& key, bool fallback) const;
  std::string text_or(const std::string& key, const std::string& fallback) const;

  [[noreturn]] void fail(const std::string& id, const std::string& message) const;

 private:
  const nlohmann::json* json_;
  std::string pointer_;
};

std::string escape_key(const std::string& key);

}  // namespace ricecal::calibration::detail
