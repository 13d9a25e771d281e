#pragma once
// Backward elimination by p-value: refit, remove the removable term with the largest
// p-value if it exceeds alpha_out, repeat. With hierarchy on, a term that divides a kept
// higher-order term (A for AB or A^2) is never removable. The intercept is never removed.
// alpha_out defaults to 0.10, the level commonly used for p-value backward selection (the
// Design-Expert documentation consulted does not state its default; doe_anchors §1.7).
#include <string>
#include <vector>

#include "doe/fit.hpp"

namespace ricecal::doe {

struct EliminationOptions {
  double alpha_out = 0.10;        // remove a term while its p-value > alpha_out, in (0, 1)
  bool hierarchy = true;          // keep parents of kept higher-order terms
  std::vector<Term> always_keep;  // terms never removed (besides the intercept)
  FitOptions fit;                 // options for every refit
  // Messages begin with the field's name ("alpha_out = 1.5 ...", "fit.confidence = ...").
  std::vector<std::string> validate() const;
};

struct EliminationStep {
  std::string removed;  // DX label of the removed term
  double p = 0.0;       // its p-value when removed
};

struct Elimination {
  Fit fit;                             // final reduced fit
  std::vector<EliminationStep> steps;  // in removal order
};

Elimination backward_eliminate(const Model& full, const Eigen::MatrixXd& coded, const Eigen::VectorXd& y,
                               std::vector<Coding> coding = {}, const EliminationOptions& options = {});

}  // namespace ricecal::doe
