#include "calibration/analysis/detail/json_cursor.hpp"

#include "base/json_number.hpp"

#include <cmath>

#include "base/json_text.hpp"
#include "calibration/error.hpp"

namespace ricecal::calibration::detail {

namespace {
std::string type_name(const Json& j) { return j.type_name(); }
std::string where(const std::string& pointer) { return pointer.empty() ? "/" : pointer; }

bool is_non_finite_word(const std::string& s) {
  std::string l;
  for (char c : s) l += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return l == "nan" || l == "inf" || l == "-inf" || l == "+inf" || l == "infinity" || l == "-infinity";
}
}  // namespace

std::string pointer_escape(const std::string& key) {
  std::string out;
  for (char c : key) {
    if (c == '~')
      out += "~0";
    else if (c == '/')
      out += "~1";
    else
      out += c;
  }
  return out;
}

void JsonCursor::fail(const std::string& id, const std::string& message) const {
  throw Error(id, where(pointer_), message);
}

bool JsonCursor::has(const std::string& key) const { return json_->is_object() && json_->contains(key); }

JsonCursor JsonCursor::at(const std::string& key) const {
  if (!json_->is_object()) fail("analyze.schema.103", "expected an object, found " + type_name(*json_));
  auto it = json_->find(key);
  if (it == json_->end()) fail("analyze.schema.102", "missing required key \"" + key + "\"");
  return JsonCursor(*it, pointer_ + "/" + pointer_escape(key));
}

std::optional<JsonCursor> JsonCursor::find(const std::string& key) const {
  if (!json_->is_object()) fail("analyze.schema.103", "expected an object, found " + type_name(*json_));
  auto it = json_->find(key);
  if (it == json_->end()) return std::nullopt;
  return JsonCursor(*it, pointer_ + "/" + pointer_escape(key));
}

std::size_t JsonCursor::size() const {
  require_array();
  return json_->size();
}

JsonCursor JsonCursor::at(std::size_t index) const {
  require_array();
  return JsonCursor((*json_)[index], pointer_ + "/" + std::to_string(index));
}

void JsonCursor::require_object(std::initializer_list<const char*> allowed) const {
  if (!json_->is_object()) fail("analyze.schema.103", "expected an object, found " + type_name(*json_));
  for (auto it = json_->begin(); it != json_->end(); ++it) {
    bool ok = false;
    for (const char* a : allowed) ok = ok || it.key() == a;
    if (!ok) {
      std::string list;
      for (const char* a : allowed) list += std::string(list.empty() ? "" : ", ") + a;
      throw Error("analyze.schema.101", where(pointer_ + "/" + pointer_escape(it.key())),
                  "unknown key \"" + it.key() + "\"; allowed here: " + list);
    }
  }
}

void JsonCursor::require_array() const {
  if (!json_->is_array()) fail("analyze.schema.103", "expected an array, found " + type_name(*json_));
}

double JsonCursor::number() const {
  if (json_->is_string() && is_non_finite_word(json_->get<std::string>()))
    fail("analyze.schema.105", "\"" + json_->get<std::string>() + "\" is not a finite number; give a finite value");
  if (!json_->is_number()) fail("analyze.schema.103", "expected a number, found " + type_name(*json_));
  const double v = json_->get<double>();
  if (!std::isfinite(v)) fail("analyze.schema.105", "the number is not finite");
  return v;
}

std::string JsonCursor::text() const {
  if (!json_->is_string()) fail("analyze.schema.103", "expected a string, found " + type_name(*json_));
  return json_->get<std::string>();
}

bool JsonCursor::boolean() const {
  if (!json_->is_boolean()) fail("analyze.schema.103", "expected true or false, found " + type_name(*json_));
  return json_->get<bool>();
}

long long JsonCursor::integer(long long min, long long max) const {
  (void)number();  // the words for NaN strings and non-numbers
  const auto c = ricecal::check_integer(*json_, pointer_, ricecal::IntegerRange{min, max});
  if (!c.ok())
    fail(c.problem.find("whole") != std::string::npos ? "analyze.schema.103" : "analyze.schema.104", c.problem);
  return c.value;
}

std::vector<double> JsonCursor::numbers() const {
  std::vector<double> out;
  for (std::size_t i = 0; i < size(); ++i) out.push_back(at(i).number());
  return out;
}

Json parse_json(const std::string& text, const std::string& what, const std::string& error_id) {
  try {
    ricecal::parse_json(text, what, error_id);
  } catch (const ricecal::Error& e) {
    throw Error(e.id(), e.location(), e.message());
  }
  return Json::parse(text);
}

std::string read_text(const std::string& path, const std::string& error_id) {
  try {
    return ricecal::read_text_file(path, error_id);
  } catch (const ricecal::Error& e) {
    throw Error(e.id(), e.location(), e.message());
  }
}

}  // namespace ricecal::calibration::detail
