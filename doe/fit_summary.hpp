#pragma once
// Design-Expert's "Fit Summary": the polynomial orders Mean, Linear, 2FI, Quadratic, Cubic
// compared on the same data (doe_anchors §1.1, https://statease.com/docs/v22.0/contents/analysis/fit-summary/).
//   Sequential model sum of squares: SS(order | previous order) = SS_res(previous) − SS_res(order),
//   F = (SS/df) / MS_res(order), p from the F distribution.
//   Model summary statistics per order: std dev, R², adjusted R², predicted R², PRESS, and the
//   lack-of-fit p-value when replicates exist.
// An order whose model matrix is rank deficient is "Aliased" (no numbers). The suggestion follows
// the classic rule (not DX's newer Whitcomb score): the highest non-aliased order whose sequential
// p < alpha, preferring lower orders when a higher one adds nothing significant.
#include <Eigen/Dense>
#include <optional>
#include <string>
#include <vector>

#include "doe/coding.hpp"
#include "doe/fit.hpp"

namespace ricecal::doe {

struct SequentialRow {
  std::string source;  // "Mean vs Total", "Linear vs Mean", "2FI vs Linear", "Quadratic vs 2FI", "Cubic vs Quadratic"
  double ss = 0.0;
  double df = 0.0;
  double ms = 0.0;
  std::optional<double> f, p;
  bool aliased = false;  // the larger model is rank deficient (or has no residual df)
};

struct OrderSummary {
  std::string order;  // "Linear", "2FI", "Quadratic", "Cubic"
  bool aliased = false;
  FitStatistics statistics;             // when not aliased
  std::optional<double> lack_of_fit_p;  // when computable
};

struct FitSummary {
  std::vector<SequentialRow> sequential;
  std::vector<OrderSummary> orders;
  std::string suggested;  // order name, e.g. "Quadratic"
};

// Polynomial model of a given order: 0 mean, 1 linear, 2 two-factor interaction,
// 3 quadratic, 4 cubic (all monomials of degree <= 3).
Model polynomial_order(std::size_t k, int order);

FitSummary fit_summary(const Eigen::MatrixXd& coded, const Eigen::VectorXd& y, std::vector<Coding> coding = {},
                       const FitOptions& options = {}, double alpha = 0.05);

}  // namespace ricecal::doe
