#include "calibration/analysis/text_report.hpp"

#include <sstream>

#include "doe/report.hpp"

namespace ricecal::calibration {

namespace {
void model_section(std::ostringstream& os, const doe::Fit& fit, const doe::Polynomial& coded,
                   const doe::Polynomial& actual, const AnalyzeFile& file, const std::string& response,
                   const std::string& what) {
  os << doe::format_anova(fit, response + " (" + what + ")");
  os << doe::format_warnings(fit) << "\n";
  os << doe::format_fit_statistics(fit) << "\n";
  os << doe::format_coefficients(fit) << "\n";
  std::vector<std::string> letters;
  for (std::size_t i = 0; i < file.factors.size(); ++i) letters.push_back(doe::factor_letter(i));
  os << "Final equation in terms of coded factors (" << what << "):\n  "
     << doe::format_equation(coded, letters, response);
  os << "Final equation in terms of actual factors (" << what << "):\n  "
     << doe::format_equation(actual, file.factor_names(), response) << "\n";
}
}  // namespace

std::string text_report(const AnalyzeFile& file, const Analysis& a) {
  std::ostringstream os;
  os << "== " << (file.title.empty() ? file.name : file.title) << "\n";
  if (!file.source.empty()) os << "   source: " << file.source << "\n";
  os << "   " << file.runs.size() << " runs, " << file.factors.size() << " factors:";
  for (std::size_t i = 0; i < file.factors.size(); ++i)
    os << " " << doe::factor_letter(i) << "=" << file.factors[i].name << " [" << shortest_text(file.factors[i].low)
       << ", " << shortest_text(file.factors[i].high) << "]"
       << (file.factors[i].unit.empty() ? "" : " " + file.factors[i].unit);
  os << "\n";
  for (const auto& n : a.notes) os << "   note: " << n << "\n";
  os << "\n";
  for (const auto& r : a.responses) {
    model_section(os, r.full, r.coded_full, r.actual_full, file, r.response, "full model");
    if (r.elimination) os << doe::format_elimination(*r.elimination) << "\n";
    if (r.reduced())
      model_section(os, r.elimination->fit, r.coded_final, r.actual_final, file, r.response, "reduced model");
  }
  if (a.optimum) {
    std::vector<doe::Fit> fits;
    for (std::size_t i : a.optimum->response_index) fits.push_back(a.responses[i].final_fit());
    os << "Optimisation (Derringer-Suich desirability):";
    for (const auto& g : a.optimum->goals)
      os << " " << g.response << " target " << doe::format_number(g.target) << " in [" << doe::format_number(g.lower)
         << ", " << doe::format_number(g.upper) << "]";
    os << "\n" << doe::format_solutions(a.optimum->solutions, fits, a.optimum->goals);
  }
  return os.str();
}

}  // namespace ricecal::calibration
