#include "doe/report.hpp"

#include <algorithm>
#include <charconv>
#include <cmath>
#include <cstdlib>
#include <iomanip>
#include <sstream>

#include "doe/error.hpp"

namespace ricecal::doe {

std::string shortest_text(double v) {
  char buf[64];
  const auto r = std::to_chars(buf, buf + sizeof buf, v);
  return std::string(buf, r.ptr);
}

std::string rounded_text(double v, int significant) {
  if (!std::isfinite(v)) return "N/A";
  char buf[64];
  auto text = [&](double x, int digits) {
    const auto r = std::to_chars(buf, buf + sizeof buf, x, std::chars_format::general, digits);
    return std::string(buf, r.ptr);
  };
  const double rounded = std::strtod(text(v, significant).c_str(), nullptr);
  for (int p = 1; p < significant; ++p) {
    const std::string t = text(rounded, p);
    if (std::strtod(t.c_str(), nullptr) == rounded) return t;
  }
  return shortest_text(rounded);
}

std::string format_number(double v, int significant) {
  // An undefined statistic is NaN inside doe; it is never printed as "nan" or "inf".
  if (!std::isfinite(v)) return "N/A";
  std::ostringstream os;
  const double a = std::abs(v);
  if (a != 0.0 && (a < 1e-4 || a >= 1e6)) {
    os << std::scientific << std::setprecision(significant - 1) << v;
  } else {
    int digits = a == 0.0 ? 0 : static_cast<int>(std::floor(std::log10(a))) + 1;
    // rounding may carry into a new digit (0.99996 → 1.000): count digits of the rounded value
    const double scale = std::pow(10.0, std::max(0, significant - digits));
    const double rounded = std::round(a * scale) / scale;
    if (rounded > 0.0) digits = static_cast<int>(std::floor(std::log10(rounded))) + 1;
    os << std::fixed << std::setprecision(std::max(0, significant - digits)) << v;
  }
  return os.str();
}

namespace {
// Design-Expert prints p-values with 4 decimals; an undefined one is N/A like every other cell.
std::string p_text(double p) {
  if (!std::isfinite(p)) return "N/A";
  if (p < 1e-4) return "< 0.0001";
  std::ostringstream os;
  os << std::fixed << std::setprecision(4) << p;
  return os.str();
}

// Pads to w display columns (UTF-8 aware, so "R²" counts as two columns). A cell wider
// than its column still keeps one space from its neighbour ("8.988e+09 4.504e+15", never
// "8.988e+094.504e+15"): right-aligned cells get a space before, left-aligned ones after.
std::string pad(const std::string& s, std::size_t w, bool left = false) {
  std::size_t width = 0;
  for (unsigned char c : s) width += (c & 0xC0) != 0x80;
  std::string fill(width >= w ? (s.empty() ? 0 : 1) : w - width, ' ');
  if (left) return s + fill;
  fill += s;
  return fill;
}
}  // namespace

std::string format_anova(const Fit& fit, const std::string& title) {
  std::ostringstream os;
  os << "ANOVA for " << title << " (" << (fit.model.size() - 1) << "-term model + intercept)\n";
  os << pad("Source", 14, true) << pad("Sum of Squares", 16) << pad("df", 5) << pad("Mean Square", 14)
     << pad("F-value", 11) << pad("p-value", 11) << "\n";
  for (const auto& r : fit.anova.rows) {
    os << pad(r.source, 14, true) << pad(format_number(r.ss), 16) << pad(format_number(r.df, 1).substr(0, 6), 5)
       << pad(r.source == "Cor Total" ? "" : format_number(r.ms), 14) << pad(r.f ? format_number(*r.f) : "", 11)
       << pad(r.p ? p_text(*r.p) : "", 11);
    // Design-Expert words the Model and Lack of Fit rows only (5 % level).
    if (r.p && std::isfinite(*r.p) && (r.source == "Model" || r.source == "Lack of Fit"))
      os << (*r.p < 0.05 ? "  significant" : "  not significant");
    os << "\n";
  }
  if (!fit.anova.test_note.empty()) os << fit.anova.test_note << "\n";
  if (!fit.anova.lack_of_fit_note.empty()) os << "Lack of Fit: " << fit.anova.lack_of_fit_note << "\n";
  os << "Factor coding is Coded.\nSum of squares is "
     << (fit.anova.type == SumOfSquaresType::partial_type_iii ? "Type III - Partial" : "Type I - Sequential") << "\n";
  return os.str();
}

namespace {
// The printed name of a FitStatistics field.
std::string statistic_label(const std::string& field) {
  if (field == "std_dev") return "Std. Dev.";
  if (field == "mean") return "Mean";
  if (field == "cv_pct") return "C.V. %";
  if (field == "r2") return "R²";
  if (field == "adj_r2") return "Adjusted R²";
  if (field == "pred_r2") return "Predicted R²";
  if (field == "press") return "PRESS";
  if (field == "adeq_precision") return "Adeq Precision";
  return field;
}
}  // namespace

std::string format_fit_statistics(const Fit& fit) {
  const auto& s = fit.statistics;
  std::ostringstream os;
  os << pad("Std. Dev.", 16, true) << pad(format_number(s.std_dev), 12) << "    " << pad("R²", 19, true)
     << format_number(s.r2) << "\n"
     << pad("Mean", 16, true) << pad(format_number(s.mean), 12) << "    " << pad("Adjusted R²", 19, true)
     << format_number(s.adj_r2) << "\n"
     << pad("C.V. %", 16, true) << pad(format_number(s.cv_pct), 12) << "    " << pad("Predicted R²", 19, true)
     << format_number(s.pred_r2) << "\n"
     << pad("PRESS", 16, true) << pad(format_number(s.press), 12) << "    " << pad("Adeq Precision", 19, true)
     << format_number(s.adeq_precision) << "\n";
  // The reasons behind every N/A, each once, naming the statistics in the order above.
  const char* const order[] = {"std_dev", "mean", "cv_pct", "r2", "adj_r2", "pred_r2", "press", "adeq_precision"};
  std::vector<std::string> said;
  for (const char* field : order) {
    const auto it = s.undefined.find(field);
    if (it == s.undefined.end() || std::find(said.begin(), said.end(), it->second) != said.end()) continue;
    said.push_back(it->second);
    std::string names;
    for (const char* other : order)
      if (auto o = s.undefined.find(other); o != s.undefined.end() && o->second == it->second)
        names += (names.empty() ? "" : ", ") + statistic_label(other);
    os << "N/A (" << names << "): " << it->second << "\n";
  }
  return os.str();
}

std::string format_coefficients(const Fit& fit) {
  std::ostringstream os;
  os << pad("Factor", 14, true) << pad("Coefficient", 14) << pad("df", 4) << pad("Std Error", 12)
     << pad("95% CI Low", 12) << pad("95% CI High", 12) << pad("VIF", 8) << "\n";
  for (const auto& c : fit.coefficients) {
    os << pad(c.term, 14, true) << pad(format_number(c.estimate), 14) << pad("1", 4)
       << pad(format_number(c.std_error), 12) << pad(format_number(c.ci_low), 12) << pad(format_number(c.ci_high), 12)
       << pad(c.term == "Intercept" ? "" : format_number(c.vif), 8) << "\n";
  }
  // The table shows no t or p: the note matters only when a shown cell is N/A.
  bool shown_na = false;
  for (const auto& c : fit.coefficients)
    shown_na = shown_na || !std::isfinite(c.std_error) || !std::isfinite(c.ci_low) || !std::isfinite(c.vif);
  if (shown_na && !fit.inference_note.empty()) os << "N/A: " << fit.inference_note << "\n";
  return os.str();
}

std::string format_warnings(const Fit& fit) {
  std::string out;
  for (const auto& w : fit.warnings) out += "Warning: " + w + "\n";
  return out;
}

std::string format_equation(const Polynomial& eq, const std::vector<std::string>& names, const std::string& response) {
  std::ostringstream os;
  os << response << " =";
  for (std::size_t i = 0; i < eq.terms.size(); ++i) {
    // An equation has no "N/A": a coefficient that is not a number makes it no equation.
    if (!std::isfinite(eq.coefficients[i]))
      throw Error("doe.report.501", "term " + eq.terms[i].label(),
                  "the coefficient of " + (names.empty() ? eq.terms[i].label() : eq.terms[i].label(names)) +
                      " is not finite, so the equation is not printed");
    std::ostringstream c;
    c << std::setprecision(6) << std::abs(eq.coefficients[i]);
    os << (i == 0 ? (eq.coefficients[i] < 0 ? " -" : " ") : (eq.coefficients[i] < 0 ? " - " : " + ")) << c.str();
    if (!eq.terms[i].is_intercept()) os << "*" << (names.empty() ? eq.terms[i].label() : eq.terms[i].label(names));
  }
  return os.str() + "\n";
}

std::string format_elimination(const Elimination& e) {
  std::ostringstream os;
  if (e.steps.empty()) os << "Backward elimination: no term removed; the final model is the full model\n";
  for (const auto& s : e.steps) os << "Removed " << s.removed << " (p = " << format_number(s.p) << ")\n";
  return os.str();
}

std::string format_solutions(const std::vector<Solution>& sols, const std::vector<Fit>& fits,
                             const std::vector<ResponseGoal>& goals) {
  std::ostringstream os;
  if (sols.empty() || fits.empty()) return "No solutions\n";
  const auto names = fits.front().factor_names();
  os << pad("#", 4, true);
  for (const auto& n : names) os << pad(n, 14);
  for (const auto& g : goals) os << pad(g.response, 14) << pad("95% PI", 24);
  os << pad("Desirability", 14) << "\n";
  for (std::size_t i = 0; i < sols.size(); ++i) {
    os << pad(std::to_string(i + 1), 4, true);
    for (Eigen::Index j = 0; j < sols[i].actual.size(); ++j) os << pad(format_number(sols[i].actual(j)), 14);
    for (const auto& r : sols[i].responses) {
      std::ostringstream pi;
      pi << '[' << format_number(r.pi_low) << ", " << format_number(r.pi_high) << ']';
      os << pad(format_number(r.mean), 14) << pad(pi.str(), 24);
    }
    os << pad(format_number(sols[i].desirability, 3), 14) << "\n";
  }
  // The reason behind an N/A interval: the fit's own note on its intervals, once per response.
  for (std::size_t g = 0; g < goals.size() && g < fits.size(); ++g) {
    bool na = false;
    for (const auto& sol : sols)
      na = na || (g < sol.responses.size() &&
                  !(std::isfinite(sol.responses[g].pi_low) && std::isfinite(sol.responses[g].pi_high)));
    if (na && !fits[g].inference_note.empty())
      os << "N/A (95% PI of " << goals[g].response << "): " << fits[g].inference_note << "\n";
  }
  return os.str();
}

std::string format_fit_summary(const FitSummary& s) {
  std::ostringstream os;
  os << "Sequential Model Sum of Squares [Type I]\n"
     << pad("Source", 20, true) << pad("Sum of Squares", 16) << pad("df", 5) << pad("Mean Square", 14)
     << pad("F-value", 11) << pad("p-value", 11) << "\n";
  for (const auto& r : s.sequential) {
    os << pad(r.source, 20, true);
    if (r.aliased) {
      os << pad("Aliased", 16) << "\n";
      continue;
    }
    os << pad(format_number(r.ss), 16) << pad(format_number(r.df, 1), 5) << pad(format_number(r.ms), 14)
       << pad(r.f ? format_number(*r.f) : "", 11) << pad(r.p ? p_text(*r.p) : "", 11) << "\n";
  }
  os << "\nModel Summary Statistics\n"
     << pad("Source", 12, true) << pad("Std. Dev.", 12) << pad("R²", 10) << pad("Adjusted R²", 14)
     << pad("Predicted R²", 15) << pad("PRESS", 12) << pad("LoF p", 10) << "\n";
  for (const auto& o : s.orders) {
    os << pad(o.order, 12, true);
    if (o.aliased) {
      os << pad("Aliased", 12) << "\n";
      continue;
    }
    const auto& t = o.statistics;
    os << pad(format_number(t.std_dev), 12) << pad(format_number(t.r2), 10) << pad(format_number(t.adj_r2), 14)
       << pad(format_number(t.pred_r2), 15) << pad(format_number(t.press), 12)
       << pad(o.lack_of_fit_p ? p_text(*o.lack_of_fit_p) : "", 10) << "\n";
  }
  os << "Suggested: " << s.suggested << "\n";
  return os.str();
}

}  // namespace ricecal::doe
