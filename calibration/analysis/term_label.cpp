#include "calibration/analysis/term_label.hpp"

#include <algorithm>
#include <cctype>

#include "calibration/analysis/analyze_file.hpp"
#include "doe/coding.hpp"

namespace ricecal::calibration {

namespace {
std::string lower(std::string s) {
  for (char& c : s) c = static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  return s;
}

// Greedy tokenisation against `names` (index = factor); false when a token matches nothing.
bool tokenise(const std::string& text, const std::vector<std::vector<std::string>>& names, bool letters,
              std::vector<int>& powers) {
  std::size_t i = 0;
  while (i < text.size()) {
    const char c = text[i];
    if (c == '*' || c == ' ' || c == '.' || c == '\xc2' || c == '\xb7') {
      ++i;
      continue;
    }
    std::size_t best_len = 0, best_factor = 0;
    for (std::size_t f = 0; f < names.size(); ++f)
      for (const auto& n : names[f])
        if (!n.empty() && n.size() > best_len && text.compare(i, n.size(), n) == 0) {
          best_len = n.size();
          best_factor = f;
        }
    if (best_len == 0) return false;
    i += best_len;
    int power = 1;
    if (i < text.size() && text[i] == '^') {
      ++i;
      if (i >= text.size() || !std::isdigit(static_cast<unsigned char>(text[i]))) return false;
      power = 0;
      while (i < text.size() && std::isdigit(static_cast<unsigned char>(text[i])))
        power = power * 10 + (text[i++] - '0');
    } else if (letters && i < text.size() && std::isdigit(static_cast<unsigned char>(text[i]))) {
      power = text[i++] - '0';  // "A2" = A^2 in letter labels
    }
    if (power < 1) return false;
    powers[best_factor] += power;
  }
  return true;
}
}  // namespace

std::optional<doe::Term> resolve_term_label(const std::string& label, const std::vector<FactorSpec>& factors) {
  const std::string l = lower(label);
  doe::Term term;
  term.powers.assign(factors.size(), 0);
  if (l == "intercept" || l == "1" || l == "b0" || l == "constant") return term;
  std::vector<std::vector<std::string>> names(factors.size());
  for (std::size_t f = 0; f < factors.size(); ++f) {
    names[f].push_back(factors[f].name);
    for (const auto& a : factors[f].aliases) names[f].push_back(a);
  }
  if (tokenise(label, names, false, term.powers) && term.degree() > 0) return term;
  std::vector<std::vector<std::string>> letters(factors.size());
  for (std::size_t f = 0; f < factors.size(); ++f) letters[f].push_back(doe::factor_letter(f));
  term.powers.assign(factors.size(), 0);
  if (tokenise(label, letters, true, term.powers) && term.degree() > 0) return term;
  return std::nullopt;
}

std::string term_name(const doe::Term& term, const std::vector<FactorSpec>& factors) {
  if (term.is_intercept()) return "Intercept";
  std::string out;
  for (std::size_t f = 0; f < term.powers.size(); ++f) {
    if (term.powers[f] == 0) continue;
    if (!out.empty()) out += "*";
    out += f < factors.size() ? factors[f].name : doe::factor_letter(f);
    if (term.powers[f] > 1) out += "^" + std::to_string(term.powers[f]);
  }
  return out;
}

}  // namespace ricecal::calibration
