#pragma once
// The fitted equation in coded and in actual units. Actual-unit coefficients come from
// the exact expansion of the coded polynomial: substitute x_i = (z_i − c_i)/h_i and
// expand every term with the binomial theorem (never a refit on raw values; raw factor
// values around 1e12 lose nothing: each actual coefficient is a short sum of products
// b·binom·(−c)^j/h^p computed in long double).
#include <Eigen/Dense>
#include <string>
#include <vector>

#include "doe/coding.hpp"
#include "doe/term.hpp"

namespace ricecal::doe {

struct Fit;

struct Polynomial {
  std::vector<Term> terms;                          // monomials; the intercept first when present
  std::vector<double> coefficients;                 // one per term
  double evaluate(const Eigen::VectorXd& x) const;  // long-double accumulation
  // Coefficient of `t` (0 when absent).
  double coefficient(const Term& t) const;
};

Polynomial coded_equation(const Fit& fit);
Polynomial actual_equation(const Fit& fit);

// Exact expansion of a coded polynomial into actual units. Terms keep the order of
// `coded` first, then new monomials (from non-hierarchical models) in degree order.
// Throws doe.design.117 when coding.size() != the polynomial's factor count.
Polynomial to_actual_units(const Polynomial& coded, const std::vector<Coding>& coding);

}  // namespace ricecal::doe
