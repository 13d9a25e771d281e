#include "calibration/study/detail/schema_cursor.hpp"

#include <cctype>
#include <cmath>

#include "base/json_number.hpp"
#include "calibration/error.hpp"

namespace ricecal::calibration::detail {

namespace {
bool is_non_finite_word(const std::string& s) {
  std::string l;
  for (char c : s) l += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return l == "nan" || l == "inf" || l == "-inf" || l == "+inf" || l == "infinity" || l == "-infinity";
}
std::string join(const std::vector<std::string>& v) {
  std::string s;
  for (const auto& x : v) s += (s.empty() ? "" : ", ") + x;
  return s;
}
}  // namespace

std::string escape_key(const std::string& key) {
  std::string out;
  for (char c : key) out += c == '~' ? std::string("~0") : c == '/' ? std::string("~1") : std::string(1, c);
  return out;
}

void SchemaCursor::fail(const std::string& id, const std::string& message) const { throw Error(id, where(), message); }

bool SchemaCursor::has(const std::string& key) const { return json_->is_object() && json_->contains(key); }

SchemaCursor SchemaCursor::at(const std::string& key) const {
  auto f = find(key);
  if (!f) fail("study.schema.102", "missing required key \"" + key + "\"");
  return *f;
}

std::optional<SchemaCursor> SchemaCursor::find(const std::string& key) const {
  if (!json_->is_object()) fail("study.schema.103", std::string("expected an object, found ") + json_->type_name());
  auto it = json_->find(key);
  if (it == json_->end()) return std::nullopt;
  return SchemaCursor(*it, pointer_ + "/" + escape_key(key));
}

std::size_t SchemaCursor::size() const {
  require_array();
  return json_->size();
}

SchemaCursor SchemaCursor::at(std::size_t index) const {
  require_array();
  return SchemaCursor((*json_)[index], pointer_ + "/" + std::to_string(index));
}

void SchemaCursor::require_object(std::initializer_list<const char*> allowed) const {
  std::vector<std::string> v;
  for (const char* a : allowed) v.emplace_back(a);
  require_object(v);
}

void SchemaCursor::require_object(const std::vector<std::string>& allowed) const {
  if (!json_->is_object()) fail("study.schema.103", std::string("expected an object, found ") + json_->type_name());
  for (auto it = json_->begin(); it != json_->end(); ++it) {
    bool ok = false;
    for (const auto& a : allowed) ok = ok || it.key() == a;
    if (!ok)
      throw Error("study.schema.101", pointer_ + "/" + escape_key(it.key()),
                  "unknown key \"" + it.key() + "\"; allowed here: " + join(allowed));
  }
}

void SchemaCursor::require_array() const {
  if (!json_->is_array()) fail("study.schema.103", std::string("expected an array, found ") + json_->type_name());
}

double SchemaCursor::number() const {
  if (json_->is_string() && is_non_finite_word(json_->get<std::string>()))
    fail("study.schema.105", "\"" + json_->get<std::string>() + "\" is not a finite number; give a finite value");
  if (!json_->is_number()) fail("study.schema.103", std::string("expected a number, found ") + json_->type_name());
  const double v = json_->get<double>();
  if (!std::isfinite(v)) fail("study.schema.105", "the number is not finite; give a finite value");
  return v;
}

double SchemaCursor::positive() const {
  const double v = number();
  if (!(v > 0)) fail("study.schema.104", json_->dump() + " must be greater than 0");
  return v;
}

std::string SchemaCursor::text() const {
  if (!json_->is_string()) fail("study.schema.103", std::string("expected a string, found ") + json_->type_name());
  return json_->get<std::string>();
}

std::string SchemaCursor::one_of(std::initializer_list<const char*> choices) const {
  const std::string s = text();
  std::vector<std::string> v;
  for (const char* c : choices) {
    if (s == c) return s;
    v.emplace_back(std::string("\"") + c + "\"");
  }
  fail("study.schema.104", "\"" + s + "\" is not one of " + join(v));
}

bool SchemaCursor::boolean() const {
  if (!json_->is_boolean())
    fail("study.schema.103", std::string("expected true or false, found ") + json_->type_name());
  return json_->get<bool>();
}

long long SchemaCursor::integer(long long min, long long max) const {
  (void)number();  // the words for NaN strings and non-numbers
  const auto c = ricecal::check_integer(*json_, pointer_, ricecal::IntegerRange{min, max});
  if (!c.ok()) fail(c.problem.find("whole") != std::string::npos ? "study.schema.103" : "study.schema.104", c.problem);
  return c.value;
}

std::vector<std::string> SchemaCursor::texts() const {
  std::vector<std::string> out;
  for (std::size_t i = 0; i < size(); ++i) out.push_back(at(i).text());
  return out;
}

double SchemaCursor::number_or(const std::string& key, double fallback) const {
  auto f = find(key);
  return f ? f->number() : fallback;
}
long long SchemaCursor::integer_or(const std::string& key, long long fallback, long long min, long long max) const {
  auto f = find(key);
  return f ? f->integer(min, max) : fallback;
}
bool SchemaCursor::boolean_or(const std::string& key, bool fallback) const {
  auto f = find(key);
  return f ? f->boolean() : fallback;
}
std::string SchemaCursor::text_or(const std::string& key, const std::string& fallback) const {
  auto f = find(key);
  return f ? f->text() : fallback;
}

}  // namespace ricecal::calibration::detail
