#pragma once
// A Model is a list of terms; the intercept is always the first term.
// Builders give Design-Expert's order: intercept, A, B, ..., AB, AC, ..., BC, ..., A^2, B^2, ...
// (this order is also the sequential order for Type I sums of squares).
#include <Eigen/Dense>
#include <string>
#include <vector>

#include "doe/term.hpp"

namespace ricecal::doe {

struct Model {
  std::size_t factors = 0;  // number of factors every term refers to
  std::vector<Term> terms;  // terms[0] is the intercept

  static Model linear(std::size_t k);
  static Model two_factor_interaction(std::size_t k);  // linear + all pairs
  static Model quadratic(std::size_t k);               // 2FI + all squares
  // Custom model from term texts (see parse_term); the intercept is added first if absent.
  // Throws doe.model.121/122, and doe.model.123 for a duplicate term.
  static Model parse(const std::vector<std::string>& terms, const std::vector<std::string>& factor_names);
  // Custom model from terms; intercept added if absent; doe.model.123 on duplicates.
  static Model from_terms(std::size_t k, std::vector<Term> terms);

  std::size_t size() const { return terms.size(); }
  // Index of `t` in terms, or size() when absent.
  std::size_t index_of(const Term& t) const;
  Model without(std::size_t index) const;   // copy with terms[index] removed (index > 0)
  std::vector<std::string> labels() const;  // DX letters
  std::vector<std::string> labels(const std::vector<std::string>& names) const;  // with names
  // Runs × terms model matrix X for coded settings (runs × factors); doe.fit.204 on a mismatch.
  Eigen::MatrixXd matrix(const Eigen::MatrixXd& coded) const;
  Eigen::VectorXd row(const Eigen::VectorXd& coded_point) const;  // one row of X
  // True when every parent (divisor) of every term is in the model.
  bool hierarchical() const;
};

}  // namespace ricecal::doe
