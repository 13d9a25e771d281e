#include "doe/elimination.hpp"

#include <cmath>

#include "doe/error.hpp"
#include "doe/report.hpp"

namespace ricecal::doe {

std::vector<std::string> EliminationOptions::validate() const {
  std::vector<std::string> m;
  // Below 1e-6 the F quantile of the threshold is not finite in double precision.
  if (!(alpha_out >= 1e-6 && alpha_out <= 0.5))
    m.push_back("alpha_out = " + shortest_text(alpha_out) + " must be in [1e-06, 0.5], e.g. 0.05 or 0.10");
  for (auto& s : fit.validate()) m.push_back("fit." + s);
  return m;
}

Elimination backward_eliminate(const Model& full, const Eigen::MatrixXd& coded, const Eigen::VectorXd& y,
                               std::vector<Coding> coding, const EliminationOptions& options) {
  if (auto m = options.validate(); !m.empty()) throw Error("doe.fit.206", "elimination", m.front());
  Model model = full;
  Elimination out{fit_model(model, coded, y, coding, options.fit), {}};
  while (model.size() > 1) {
    std::size_t worst = 0;
    double worst_p = -1.0;
    for (std::size_t j = 1; j < model.size(); ++j) {
      const Term& t = model.terms[j];
      bool keep = false;
      for (const auto& k : options.always_keep) keep = keep || k == t;
      if (options.hierarchy)
        for (std::size_t i = 1; i < model.size(); ++i) keep = keep || (i != j && t.divides(model.terms[i]));
      const double p = out.fit.coefficients[j].p;
      if (!keep && std::isfinite(p) && p > worst_p) {
        worst_p = p;
        worst = j;
      }
    }
    if (worst == 0 || !(worst_p > options.alpha_out)) break;
    out.steps.push_back({model.terms[worst].label(), worst_p});
    model = model.without(worst);
    out.fit = fit_model(model, coded, y, coding, options.fit);
  }
  return out;
}

}  // namespace ricecal::doe
