#pragma once
// A read position in a JSON document that knows its JSON pointer, so every
// schema error names the exact field ("/factors/2/high"). Internal to the
// analyze-file reader and the regression check.
#include <nlohmann/json.hpp>

#include <initializer_list>
#include <optional>
#include <string>
#include <vector>

namespace ricecal::calibration::detail {

using Json = nlohmann::ordered_json;  // keeps the key order of the file (term lists)

class JsonCursor {
 public:
  JsonCursor(const Json& json, std::string pointer) : json_(&json), pointer_(std::move(pointer)) {}

  const Json& json() const { return *json_; }
  const std::string& pointer() const { return pointer_; }  // "" for the document root

  // Object access. at() throws analyze.schema.102 when the key is missing.
  bool has(const std::string& key) const;
  JsonCursor at(const std::string& key) const;
  std::optional<JsonCursor> find(const std::string& key) const;
  // Array access; the cursor must be an array (analyze.schema.103).
  std::size_t size() const;
  JsonCursor at(std::size_t index) const;

  // Type checks. require_object() also rejects keys outside `allowed` (analyze.schema.101).
  void require_object(std::initializer_list<const char*> allowed) const;
  void require_array() const;
  bool is_null() const { return json_->is_null(); }

  double number() const;     // finite number; "NaN"/"Inf" strings give analyze.schema.105
  std::string text() const;  // a string
  bool boolean() const;
  long long integer(long long min, long long max) const;  // a whole number in [min, max], never wrapped
  std::vector<double> numbers() const;                    // array of finite numbers

  [[noreturn]] void fail(const std::string& id, const std::string& message) const;

 private:
  const Json* json_;
  std::string pointer_;
};

// Escape a key for use in a JSON pointer (RFC 6901: ~ → ~0, / → ~1).
std::string pointer_escape(const std::string& key);

// Parse text as JSON in the text's key order. The syntax is checked by base/json_text.hpp
// (`error_id` with source:line:column on an error, as every verb reports it); base holds
// objects in sorted key order, so the checked text is then parsed once more, ordered:
// printed tables and equations are listed as the source printed them.
// `what` names the input in messages (a file name).
// Errors are calibration::Error (the id and place from base).
Json parse_json(const std::string& text, const std::string& what, const std::string& error_id = "analyze.json.100");

// A whole input file through base/json_text.hpp (`error_id` when it cannot be read),
// as calibration::Error.
std::string read_text(const std::string& path, const std::string& error_id);

}  // namespace ricecal::calibration::detail
