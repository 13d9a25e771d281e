#include "calibration/analysis/analysis.hpp"

#include <algorithm>
#include <cmath>

#include "calibration/analysis/term_label.hpp"
#include "calibration/error.hpp"
#include "doe/error.hpp"
#include "doe/report.hpp"

namespace ricecal::calibration {

std::vector<doe::Coding> file_coding(const AnalyzeFile& file) {
  std::vector<doe::Coding> coding;
  for (const auto& f : file.factors)
    coding.push_back(f.centre ? doe::coding_from_levels(f.name, f.unit, f.low, *f.centre, f.high)
                              : doe::coding_from_range(f.name, f.unit, f.low, f.high));
  return coding;
}

doe::Model file_model(const AnalyzeFile& file) {
  const std::size_t k = file.factors.size();
  if (file.model.kind == "linear") return doe::Model::linear(k);
  if (file.model.kind == "2fi") return doe::Model::two_factor_interaction(k);
  if (file.model.kind == "quadratic") return doe::Model::quadratic(k);
  std::vector<doe::Term> terms;
  for (std::size_t i = 0; i < file.model.terms.size(); ++i) {
    auto t = resolve_term_label(file.model.terms[i], file.factors);
    if (!t)
      throw Error("analyze.schema.107", "/model/" + std::to_string(i),
                  "term \"" + file.model.terms[i] + "\" names no factor");
    terms.push_back(*t);
  }
  try {
    return doe::Model::from_terms(k, std::move(terms));
  } catch (const doe::Error& e) {
    throw Error("analyze.schema.107", "/model", e.what());
  }
}

namespace {
// A coefficient in actual units is the coded one over the half-ranges of its factors raised
// to their powers (Design-Expert's uncoding): a range far below the unit's scale overflows
// it. Named by the factor of the term with the smallest half-range, the input to change.
void require_finite_equation(const doe::Polynomial& actual, const std::vector<doe::Coding>& coding,
                             const AnalyzeFile& file, std::size_t response) {
  for (std::size_t t = 0; t < actual.terms.size(); ++t) {
    if (std::isfinite(actual.coefficients[t])) continue;
    const doe::Term& term = actual.terms[t];
    std::size_t f = 0;
    for (std::size_t i = 0; i < term.powers.size(); ++i)
      if (term.powers[i] > 0 && (term.powers[f] == 0 || coding[i].half_range < coding[f].half_range)) f = i;
    throw Error("analyze.fit.202", "/factors/" + std::to_string(f),
                "the coefficient of " + term.label(file.factor_names()) + " for response " +
                    file.responses[response].name +
                    " in actual units is not finite: the coded coefficient divided by the half-range " +
                    doe::shortest_text(coding[f].half_range) + " of " + file.factors[f].name +
                    " to the power of the term overflows a double; give " + file.factors[f].name +
                    " in a smaller unit so that its range is larger");
  }
}

doe::ResponseGoal make_goal(const GoalSpec& g, const ResponseSpec& r) {
  doe::ResponseGoal goal;
  goal.response = r.name;
  goal.goal = g.goal;
  const auto [mn, mx] = std::minmax_element(r.values.begin(), r.values.end());
  goal.lower = g.low.value_or(*mn);
  goal.upper = g.high.value_or(*mx);
  // Design-Expert's default limits are the observed range; a target outside it widens them.
  if (g.target) {
    goal.target = *g.target;
    if (!g.low) goal.lower = std::min(goal.lower, *g.target);
    if (!g.high) goal.upper = std::max(goal.upper, *g.target);
  }
  goal.weight_lower = g.weight_lower;
  goal.weight_upper = g.weight_upper;
  goal.importance = g.importance;
  return goal;
}
}  // namespace

Analysis analyze(const AnalyzeFile& file) {
  Analysis a;
  std::string where = file.name;
  try {
    a.coding = file_coding(file);
  } catch (const doe::Error& e) {
    throw Error("analyze.schema.104", "/factors", e.what());
  }
  for (const auto& c : a.coding)
    if (c.asymmetric()) a.notes.push_back(c.asymmetry_note());
  const std::size_t n = file.runs.size(), k = file.factors.size();
  Eigen::MatrixXd levels(static_cast<Eigen::Index>(n), static_cast<Eigen::Index>(k));
  for (std::size_t r = 0; r < n; ++r)
    for (std::size_t f = 0; f < k; ++f)
      levels(static_cast<Eigen::Index>(r), static_cast<Eigen::Index>(f)) = file.runs[r][f];
  a.coded = file.runs_coded ? levels : doe::to_coded(levels, a.coding);
  const doe::Model model = file_model(file);

  const doe::FitOptions& fit_options = file.options.fit();
  for (std::size_t i = 0; i < file.responses.size(); ++i) {
    const ResponseSpec& r = file.responses[i];
    const Eigen::VectorXd y =
        Eigen::Map<const Eigen::VectorXd>(r.values.data(), static_cast<Eigen::Index>(r.values.size()));
    try {
      ResponseAnalysis ra{r.name, doe::fit_model(model, a.coded, y, a.coding, fit_options), std::nullopt, {}, {}, {},
                          {}};
      if (file.options.eliminate) {
        ra.elimination = doe::backward_eliminate(model, a.coded, y, a.coding, file.options.elimination);
      }
      ra.coded_full = doe::coded_equation(ra.full);
      ra.actual_full = doe::actual_equation(ra.full);
      ra.coded_final = doe::coded_equation(ra.final_fit());
      ra.actual_final = doe::actual_equation(ra.final_fit());
      require_finite_equation(ra.actual_full, a.coding, file, i);
      require_finite_equation(ra.actual_final, a.coding, file, i);
      a.responses.push_back(std::move(ra));
    } catch (const doe::Error& e) {
      throw Error("analyze.fit.201", where + " /responses/" + std::to_string(i) + " (" + r.name + ")", e.what());
    }
  }

  if (!file.goals.empty()) {
    OptimumResult o;
    std::vector<doe::Fit> fits;
    for (const auto& g : file.goals) {
      const std::size_t ri = file.response_index(g.response);
      o.goals.push_back(make_goal(g, file.responses[ri]));
      o.response_index.push_back(ri);
      fits.push_back(a.responses[ri].final_fit());
    }
    doe::OptimizeOptions oo;
    oo.seed = file.optimizer.seed;
    oo.random_starts = file.optimizer.random_starts;
    oo.max_solutions = file.optimizer.max_solutions;
    oo.confidence = fit_options.confidence;
    try {
      o.solutions = doe::optimize(fits, o.goals, oo);
    } catch (const doe::Error& e) {
      throw Error("analyze.schema.104", where + " /goals", e.what());
    }
    a.optimum = std::move(o);
  }
  return a;
}

}  // namespace ricecal::calibration
