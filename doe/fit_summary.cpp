#include "doe/fit_summary.hpp"

#include <cmath>

#include "doe/detail/distributions.hpp"
#include "doe/error.hpp"

namespace ricecal::doe {

Model polynomial_order(std::size_t k, int order) {
  switch (order) {
    case 0: return Model::from_terms(k, {});
    case 1: return Model::linear(k);
    case 2: return Model::two_factor_interaction(k);
    case 3: return Model::quadratic(k);
    default: break;
  }
  Model m = Model::quadratic(k);
  std::vector<Term> cubic;
  for (std::size_t i = 0; i < k; ++i)
    for (std::size_t j = i; j < k; ++j)
      for (std::size_t l = j; l < k; ++l) cubic.push_back(product_term(k, {i, j, l}));
  for (auto& t : cubic) m.terms.push_back(t);
  return m;
}

FitSummary fit_summary(const Eigen::MatrixXd& coded, const Eigen::VectorXd& y, std::vector<Coding> coding,
                       const FitOptions& options, double alpha) {
  const auto k = static_cast<std::size_t>(coded.cols());
  if (coding.empty()) coding = default_coding(k);
  const char* names[5] = {"Mean", "Linear", "2FI", "Quadratic", "Cubic"};
  FitSummary out;
  std::optional<Fit> previous;
  bool previous_aliased = false;
  int suggested = -1;
  for (int order = 0; order <= 4; ++order) {
    std::optional<Fit> fit;
    try {
      fit = fit_model(polynomial_order(k, order), coded, y, coding, options);
      if (fit->df_residual == 0) fit.reset();
    } catch (const Error& e) {
      // aliased or too few runs: the order cannot be fitted; other errors are the caller's
      if (e.id() != "doe.fit.201" && e.id() != "doe.fit.202") throw;
    }
    const double ss_res = fit ? fit->diagnostics.residual.squaredNorm() : 0.0;
    SequentialRow row;
    row.source = order == 0 ? std::string("Mean vs Total") : std::string(names[order]) + " vs " + names[order - 1];
    if (order == 0 && fit) {
      row.ss = y.size() * fit->beta(0) * fit->beta(0);
      row.df = 1;
      row.ms = row.ss;
    } else if (fit && previous && !previous_aliased) {
      const double ss_prev = previous->diagnostics.residual.squaredNorm();
      row.ss = ss_prev - ss_res;
      row.df = static_cast<double>(fit->model.size() - previous->model.size());
      row.ms = row.df > 0 ? row.ss / row.df : 0.0;
      if (row.df > 0 && fit->anova.test_note.empty()) {  // F is defined (see AnovaTable::test_note)
        row.f = row.ms / fit->ms_residual;
        row.p = detail::f_upper_p(*row.f, row.df, static_cast<double>(fit->df_residual));
        if (*row.p < alpha) suggested = order;
      }
    } else {
      row.aliased = true;
    }
    out.sequential.push_back(row);
    if (order > 0) {
      OrderSummary s;
      s.order = names[order];
      s.aliased = !fit.has_value();
      if (fit) {
        s.statistics = fit->statistics;
        if (const AnovaRow* lof = fit->anova.row("Lack of Fit"); lof && lof->p) s.lack_of_fit_p = *lof->p;
      }
      out.orders.push_back(s);
    }
    previous_aliased = !fit.has_value();
    if (fit) previous = std::move(fit);
  }
  out.suggested = suggested < 0 ? "Mean" : names[suggested];
  return out;
}

}  // namespace ricecal::doe
