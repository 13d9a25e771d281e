#pragma once
// A Term is a product of factor powers, x_1^p_1 · ... · x_k^p_k (all p = 0: the intercept).
// Labels: Design-Expert letters ("A", "AB", "A^2", "A^2B") or, given factor names,
// names joined by '*' ("x1*x2", "x1^2").
#include <Eigen/Dense>
#include <string>
#include <string_view>
#include <vector>

namespace ricecal::doe {

struct Term {
  std::vector<int> powers;  // exponent per factor (size = number of factors), each >= 0

  int degree() const;         // Σ p_i
  bool is_intercept() const;  // degree() == 0
  // True when this term divides `other` (every power <=): this is a parent of `other`
  // in the hierarchy sense (A and B are parents of AB; A of A^2).
  bool divides(const Term& other) const;
  double evaluate(const Eigen::VectorXd& x) const;                 // Π x_i^p_i
  std::string label() const;                                       // letters; "Intercept" for the intercept
  std::string label(const std::vector<std::string>& names) const;  // "x1*x2^2"; "Intercept"
  friend bool operator==(const Term&, const Term&) = default;
};

// Term with power 1 on each listed factor (0-based), e.g. product_term(3, {0, 1}) = AB.
Term product_term(std::size_t factors, const std::vector<std::size_t>& indices);

// Parse "A", "AB", "A^2", "A^2B", "x1", "x1*x2", "x1^2", "x1*x1", "Intercept"/"1".
// A token is first matched against factor names, then against DX letters.
// Throws doe.model.121 (unknown factor name, listing the known names) and
// doe.model.122 (malformed text, e.g. "A^", "x1**x2", bad power).
Term parse_term(std::string_view text, const std::vector<std::string>& factor_names);

}  // namespace ricecal::doe
