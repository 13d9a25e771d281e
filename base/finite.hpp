#pragma once
// No NaN or infinity in any output. nlohmann::json writes a non-finite double
// as null without a word, so a writer that let one through would hide it;
// writers call require_finite (refuse, naming the place) or, for a statistic
// that is undefined, put finite_or_null's null beside a reason of their own.
// The walk uses an explicit stack: the depth of a document costs no stack.
#include "base/error.hpp"

#include <nlohmann/json.hpp>

#include <optional>
#include <string>

namespace ricecal {

struct NonFiniteNumber {
  std::string pointer;       // JSON pointer of the value ("/anova/3/f"; "/" for the whole document)
  double value = 0;          // NaN, +inf or -inf
  std::string text() const;  // "NaN", "Infinity" or "-Infinity"
};

// The first non-finite number in document order (object keys in stored order), or nothing.
std::optional<NonFiniteNumber> find_non_finite(const nlohmann::json& doc);
std::optional<NonFiniteNumber> find_non_finite(const nlohmann::ordered_json& doc);

// Throws Error(error_id, pointer, "<what> would hold NaN here; ...") for the
// first non-finite number; `what` names the output ("the result", "curve.csv").
void require_finite(const nlohmann::json& doc, const std::string& what, const std::string& error_id);
void require_finite(const nlohmann::ordered_json& doc, const std::string& what, const std::string& error_id);

// doc.dump(indent) + "\n" once require_finite(doc, what, error_id) has passed: the text of a
// JSON document a verb prints or writes, so that no output holds a null where a number was.
std::string finite_json_text(const nlohmann::json& doc, int indent, const std::string& what,
                             const std::string& error_id);
std::string finite_json_text(const nlohmann::ordered_json& doc, int indent, const std::string& what,
                             const std::string& error_id);

// v itself when finite, else null: for a value that is undefined, written with its reason.
inline nlohmann::json finite_or_null(double v) {
  return v - v == 0 ? nlohmann::json(v) : nlohmann::json(nullptr);  // v - v is NaN exactly when v is not finite
}

}  // namespace ricecal
