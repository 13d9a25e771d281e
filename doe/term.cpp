#include "doe/term.hpp"

#include <algorithm>
#include <cctype>
#include <numeric>

#include "doe/coding.hpp"
#include "doe/error.hpp"

namespace ricecal::doe {

int Term::degree() const { return std::accumulate(powers.begin(), powers.end(), 0); }

bool Term::is_intercept() const { return degree() == 0; }

bool Term::divides(const Term& other) const {
  if (other.powers.size() != powers.size()) return false;
  for (std::size_t i = 0; i < powers.size(); ++i)
    if (powers[i] > other.powers[i]) return false;
  return true;
}

double Term::evaluate(const Eigen::VectorXd& x) const {
  double v = 1.0;
  for (std::size_t i = 0; i < powers.size(); ++i)
    for (int p = 0; p < powers[i]; ++p) v *= x(static_cast<Eigen::Index>(i));
  return v;
}

std::string Term::label() const {
  if (is_intercept()) return "Intercept";
  std::string s;
  for (std::size_t i = 0; i < powers.size(); ++i) {
    if (powers[i] == 0) continue;
    s += factor_letter(i);
    if (powers[i] > 1) s += "^" + std::to_string(powers[i]);
  }
  return s;
}

std::string Term::label(const std::vector<std::string>& names) const {
  if (is_intercept()) return "Intercept";
  std::string s;
  for (std::size_t i = 0; i < powers.size(); ++i) {
    if (powers[i] == 0) continue;
    if (!s.empty()) s += "*";
    s += i < names.size() ? names[i] : factor_letter(i);
    if (powers[i] > 1) s += "^" + std::to_string(powers[i]);
  }
  return s;
}

Term product_term(std::size_t factors, const std::vector<std::size_t>& indices) {
  Term t{std::vector<int>(factors, 0)};
  for (auto i : indices) t.powers.at(i) += 1;
  return t;
}

namespace {

std::string trim(std::string_view s) {
  const auto b = s.find_first_not_of(" \t");
  const auto e = s.find_last_not_of(" \t");
  return b == std::string_view::npos ? std::string() : std::string(s.substr(b, e - b + 1));
}

std::string known_names(const std::vector<std::string>& names) {
  std::string s;
  for (std::size_t i = 0; i < names.size(); ++i) s += (i ? ", " : "") + names[i] + " (" + factor_letter(i) + ")";
  return s.empty() ? "none" : s;
}

// Index of a factor by name, then by DX letter; names.size() when unknown.
std::size_t find_factor(const std::string& token, const std::vector<std::string>& names) {
  for (std::size_t i = 0; i < names.size(); ++i)
    if (names[i] == token) return i;
  for (std::size_t i = 0; i < names.size(); ++i)
    if (factor_letter(i) == token) return i;
  return names.size();
}

int parse_power(const std::string& digits, std::string_view text) {
  if (digits.empty() || digits.size() > 2 ||
      !std::all_of(digits.begin(), digits.end(), [](unsigned char c) { return std::isdigit(c); }) ||
      std::stoi(digits) < 1) {
    throw Error("doe.model.122", "term '" + std::string(text) + "'",
                "power '" + digits + "' must be a whole number 1..99, e.g. A^2 or x1^2");
  }
  return std::stoi(digits);
}

// "name" or "name^p" → (factor, p); returns false when the name is unknown.
bool parse_factor_power(const std::string& token, const std::vector<std::string>& names, std::string_view text,
                        std::size_t& factor, int& power) {
  const auto caret = token.rfind('^');
  std::string name = token;
  power = 1;
  if (caret != std::string::npos) {
    name = trim(token.substr(0, caret));
    const std::string digits = trim(token.substr(caret + 1));
    // "A^2C" is a letter string, not name^power: let the letter parser try it
    if (!digits.empty() && !std::isdigit(static_cast<unsigned char>(digits.back()))) return false;
    power = parse_power(digits, text);
  }
  if (name.empty()) throw Error("doe.model.122", "term '" + std::string(text) + "'", "a factor name is missing");
  factor = find_factor(name, names);
  return factor < names.size();
}

// Letter string "AB", "A^2B", "A'B": product of DX letters; false if it is not one.
bool parse_letters(const std::string& s, const std::vector<std::string>& names, std::string_view text, Term& t) {
  std::size_t i = 0;
  while (i < s.size()) {
    if (!std::isupper(static_cast<unsigned char>(s[i]))) return false;
    std::size_t j = i + 1;
    while (j < s.size() && s[j] == '\'') ++j;
    std::size_t factor = names.size();
    for (std::size_t q = 0; q < names.size(); ++q)
      if (factor_letter(q) == s.substr(i, j - i)) factor = q;
    if (factor >= names.size()) return false;
    int power = 1;
    if (j < s.size() && s[j] == '^') {
      std::size_t e = j + 1;
      while (e < s.size() && std::isdigit(static_cast<unsigned char>(s[e]))) ++e;
      power = parse_power(s.substr(j + 1, e - j - 1), text);
      j = e;
    }
    t.powers[factor] += power;
    i = j;
  }
  return true;
}

}  // namespace

Term parse_term(std::string_view text, const std::vector<std::string>& factor_names) {
  const std::string s = trim(text);
  Term t{std::vector<int>(factor_names.size(), 0)};
  if (s.empty()) throw Error("doe.model.122", "term ''", "empty term text");
  if (s == "1" || s == "Intercept" || s == "intercept") return t;
  const std::string where = "term '" + s + "'";
  std::vector<std::string> tokens;
  std::size_t start = 0;
  for (std::size_t i = 0; i <= s.size(); ++i) {
    if (i == s.size() || s[i] == '*') {
      tokens.push_back(trim(s.substr(start, i - start)));
      start = i + 1;
    }
  }
  for (const auto& token : tokens) {
    if (token.empty()) throw Error("doe.model.122", where, "empty factor between '*' signs; write e.g. x1*x2");
    std::size_t factor = 0;
    int power = 1;
    if (parse_factor_power(token, factor_names, s, factor, power)) {
      t.powers[factor] += power;
      continue;
    }
    Term letters{std::vector<int>(factor_names.size(), 0)};
    if (tokens.size() == 1 && parse_letters(token, factor_names, s, letters)) return letters;
    const auto caret = token.rfind('^');
    throw Error("doe.model.121", where,
                "unknown factor '" + (caret == std::string::npos ? token : trim(token.substr(0, caret))) +
                    "'; known factors: " + known_names(factor_names));
  }
  return t;
}

}  // namespace ricecal::doe
