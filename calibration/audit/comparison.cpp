#include "calibration/audit/comparison.hpp"

#include <algorithm>
#include <cctype>
#include <cmath>
#include <numbers>
#include <numeric>
#include <sstream>

#include "calibration/analysis/term_label.hpp"
#include "doe/report.hpp"
#include "doe/steepest_path.hpp"

namespace ricecal::calibration {

std::size_t BlockComparison::agreeing() const {
  return static_cast<std::size_t>(std::count_if(cells.begin(), cells.end(), [](const auto& c) { return c.agrees; }));
}

std::string special_anova_row(const std::string& label) {
  std::string l;
  for (char c : label)
    if (std::isalnum(static_cast<unsigned char>(c)))
      l += static_cast<char>(std::tolower(static_cast<unsigned char>(c)));
  if (l == "model") return "Model";
  if (l == "residual" || l == "residuals") return "Residual";
  if (l == "lackoffit" || l == "lackoffitterms" || l == "lof") return "Lack of Fit";
  if (l == "pureerror" || l == "error") return "Pure Error";
  if (l == "cortotal" || l == "total") return "Cor Total";
  return "";
}

const doe::Fit& block_fit(const PrintedBlock& b, const AnalyzeFile& file, const Analysis& a) {
  const auto& r = a.responses[file.response_index(b.response)];
  return b.reduced ? r.final_fit() : r.full;
}

std::pair<double, double> prediction_span(const doe::Fit&, const std::vector<doe::Coding>&,
                                          const std::vector<std::pair<std::size_t, PrintedValue>>&,
                                          const Eigen::VectorXd&);

namespace {

const char* const kColumns[5] = {"SS", "df", "MS", "F", "p"};

std::optional<double> anova_cell(const doe::AnovaRow& r, int column) {
  switch (column) {
    case 0: return r.ss;
    case 1: return r.df;
    case 2: return r.ms;
    case 3: return r.f;
    case 4: return r.p;
  }
  return std::nullopt;
}

CellComparison make(std::string row, std::string column, const PrintedValue& p, std::optional<double> computed) {
  CellComparison c{std::move(row), std::move(column), p, computed, std::nullopt, false, -1};
  c.agrees = computed && p.agrees(*computed);
  return c;
}

void compare_anova(const PrintedBlock& b, const AnalyzeFile& file, const doe::Fit& fit, BlockComparison& out) {
  for (const auto& row : b.rows) {
    const doe::AnovaRow* computed = nullptr;
    std::optional<doe::Term> term;
    const std::string special = special_anova_row(row.label);
    if (!special.empty()) {
      computed = fit.anova.row(special);
    } else if ((term = resolve_term_label(row.label, file.factors))) {
      computed = fit.anova.row(term->label());
    }
    for (int k = 0; k < 5; ++k) {
      if (!row.cells[k]) continue;
      auto c = make(row.label, kColumns[k], *row.cells[k], computed ? anova_cell(*computed, k) : std::nullopt);
      c.term = term;
      out.cells.push_back(std::move(c));
    }
  }
}

std::optional<double> statistic(const doe::FitStatistics& s, const std::string& key) {
  if (key == "std_dev") return s.std_dev;
  if (key == "mean") return s.mean;
  if (key == "cv_pct") return s.cv_pct;
  if (key == "r") return std::sqrt(std::max(0.0, s.r2));
  if (key == "r2") return s.r2;
  if (key == "adj_r2") return s.adj_r2;
  if (key == "pred_r2") return s.pred_r2;
  if (key == "press") return s.press;
  if (key == "adeq_precision") return s.adeq_precision;
  return std::nullopt;
}

void compare_optimum(const PrintedBlock& b, const AnalyzeFile& file, const Analysis& a, BlockComparison& out) {
  const doe::Fit& fit = block_fit(b, file, a);
  std::vector<std::pair<std::size_t, PrintedValue>> settings;
  Eigen::VectorXd centre(static_cast<Eigen::Index>(file.factors.size()));
  for (std::size_t f = 0; f < file.factors.size(); ++f) centre(static_cast<Eigen::Index>(f)) = a.coding[f].centre;
  for (const auto& e : b.entries) settings.emplace_back(file.factor_index(e.key), e.value);
  const auto [lo, hi] = prediction_span(fit, a.coding, settings, centre);
  std::optional<double> target;
  for (const auto& g : file.goals)
    if (g.response == b.response && g.target) target = g.target;
  std::ostringstream os;
  os << "computed model at the printed settings: y = " << doe::format_number(lo, 6) << " .. "
     << doe::format_number(hi, 6) << " over the rounding of the settings";
  for (const auto& [f, p] : settings)
    os << "; " << file.factors[f].name << " = " << p.text << " (coded "
       << doe::format_number(a.coding[f].to_coded(p.value), 4) << ")";
  out.notes.push_back(os.str());
  if (target) {
    PrintedValue t = printed_from_double(*target);
    t.text = "target " + t.text;
    // Agreement: the target lies inside the span of ŷ (or within the target's own precision of it).
    const double nearest = std::clamp(*target, lo, hi);
    auto c = make("y at printed optimum", "value", t, nearest);
    out.cells.push_back(std::move(c));
  }
  if (b.predicted) out.cells.push_back(make("predicted y at optimum", "value", *b.predicted, 0.5 * (lo + hi)));
  if (!b.verification.empty()) {
    const double mean =
        std::accumulate(b.verification.begin(), b.verification.end(), 0.0) / static_cast<double>(b.verification.size());
    if (b.verification_mean) out.cells.push_back(make("verification mean", "value", *b.verification_mean, mean));
    if (b.rel_error_pct && target)
      out.cells.push_back(make("relative error % = |mean - target|/target", "value", *b.rel_error_pct,
                               100.0 * std::abs(mean - *target) / std::abs(*target)));
  }
}

void compare_path(const PrintedBlock& b, const AnalyzeFile& file, const Analysis& a, BlockComparison& out) {
  const std::size_t n = b.steps.size();
  if (n >= 3) {
    for (std::size_t s = 1; s + 1 < n; ++s)
      for (std::size_t k = 0; k < b.factors.size(); ++k) {
        const double first = b.steps.front()[k].value, last = b.steps.back()[k].value;
        const double expected = first + (last - first) * static_cast<double>(s) / static_cast<double>(n - 1);
        out.cells.push_back(make("step " + std::to_string(s + 1), b.factors[k], b.steps[s][k], expected));
      }
  }
  if (b.target && !b.values.empty() && b.chosen_step) {
    std::size_t best = 0;
    for (std::size_t s = 1; s < b.values.size(); ++s)
      if (std::abs(b.values[s] - *b.target) < std::abs(b.values[best] - *b.target)) best = s;
    PrintedValue p = printed_from_double(*b.chosen_step);
    out.cells.push_back(make("chosen step (response nearest the target)", "step", p, static_cast<double>(best + 1)));
  }
  // Direction of the printed path in coded units against the steepest-ascent direction of the fit.
  if (n >= 2) {
    const doe::Fit& fit = a.responses[file.response_index(b.response)].full;
    double dot = 0, nb = 0, nd = 0;
    std::ostringstream coded_step;
    for (std::size_t k = 0; k < b.factors.size(); ++k) {
      const std::size_t f = file.factor_index(b.factors[k]);
      const double d =
          (b.steps.back()[k].value - b.steps.front()[k].value) / a.coding[f].half_range / static_cast<double>(n - 1);
      doe::Term t;
      t.powers.assign(file.factors.size(), 0);
      t.powers[f] = 1;
      const std::size_t idx = fit.model.index_of(t);
      const double bj = idx < fit.model.size() ? fit.beta(static_cast<Eigen::Index>(idx)) : 0.0;
      dot += d * bj;
      nb += bj * bj;
      nd += d * d;
      coded_step << (k ? ", " : "") << b.factors[k] << " " << doe::format_number(d, 4);
    }
    if (nb > 0 && nd > 0) {
      // The true steepest path (doe::steepest_path) over the same factors, the others at their
      // centres: steps ∝ the coded coefficients, the largest moving as far per step as on the
      // printed path (in the printed direction: ascent or descent).
      Eigen::VectorXd b_path = Eigen::VectorXd::Zero(static_cast<Eigen::Index>(file.factors.size()));
      double base_move = 0;
      std::size_t base = 0;
      for (std::size_t k = 0; k < b.factors.size(); ++k) {
        const std::size_t f = file.factor_index(b.factors[k]);
        doe::Term t;
        t.powers.assign(file.factors.size(), 0);
        t.powers[f] = 1;
        const std::size_t idx = fit.model.index_of(t);
        b_path(static_cast<Eigen::Index>(f)) = idx < fit.model.size() ? fit.beta(static_cast<Eigen::Index>(idx)) : 0.0;
        if (std::abs(b_path(static_cast<Eigen::Index>(f))) > std::abs(b_path(static_cast<Eigen::Index>(base))))
          base = f;
      }
      for (std::size_t k = 0; k < b.factors.size(); ++k)
        if (file.factor_index(b.factors[k]) == base)
          base_move = std::abs(b.steps.back()[k].value - b.steps.front()[k].value) / a.coding[base].half_range /
                      static_cast<double>(n - 1);
      if (base_move > 0) {
        doe::SteepestPathOptions so;
        so.base_factor = base;
        so.base_step = base_move;
        so.steps = n - 1;
        so.descent = dot < 0;
        so.include_origin = true;
        try {
          const doe::Design path = doe::steepest_path(b_path, a.coding, so);
          const Eigen::MatrixXd act = path.actual();
          std::ostringstream sp;
          sp << "steepest " << (so.descent ? "descent" : "ascent") << " from the centre with the same step of "
             << file.factors[base].name << " (actual):";
          for (Eigen::Index r = 0; r < act.rows(); ++r) {
            sp << (r ? "; " : " ");
            for (std::size_t k = 0; k < b.factors.size(); ++k)
              sp << (k ? ", " : "")
                 << doe::format_number(act(r, static_cast<Eigen::Index>(file.factor_index(b.factors[k]))), 5);
          }
          out.notes.push_back(sp.str());
        } catch (const std::exception&) {
          // a degenerate path (zero coefficients) has no steepest direction; the angle note suffices
        }
      }
      const double cosine = dot / std::sqrt(nb * nd);
      const double angle = std::acos(std::clamp(cosine, -1.0, 1.0)) * 180.0 / std::numbers::pi;
      std::ostringstream os;
      os << "coded step per path step (file coding): " << coded_step.str() << "; angle to the steepest-"
         << (cosine >= 0 ? "ascent" : "descent")
         << " direction of the fitted coefficients: " << doe::format_number(cosine >= 0 ? angle : 180.0 - angle, 3)
         << " deg";
      out.notes.push_back(os.str());
    }
  }
}

}  // namespace

std::pair<double, double> prediction_span(const doe::Fit& fit, const std::vector<doe::Coding>& coding,
                                          const std::vector<std::pair<std::size_t, PrintedValue>>& settings,
                                          const Eigen::VectorXd& centre_actual) {
  const std::size_t m = settings.size();
  double lo = INFINITY, hi = -INFINITY;
  for (std::size_t mask = 0; mask < (std::size_t{1} << m); ++mask) {
    Eigen::VectorXd x = centre_actual;
    for (std::size_t i = 0; i < m; ++i) {
      const auto& [f, p] = settings[i];
      x(static_cast<Eigen::Index>(f)) = p.value + ((mask >> i) & 1 ? p.half_unit : -p.half_unit);
    }
    Eigen::VectorXd coded(x.size());
    for (Eigen::Index f = 0; f < x.size(); ++f) coded(f) = coding[static_cast<std::size_t>(f)].to_coded(x(f));
    const double y = fit.predict(coded);
    lo = std::min(lo, y);
    hi = std::max(hi, y);
  }
  return {lo, hi};
}

std::vector<BlockComparison> compare_printed(const AnalyzeFile& file, const Analysis& a) {
  std::vector<BlockComparison> out;
  for (const auto& b : file.printed) {
    BlockComparison bc;
    bc.block = &b;
    bc.title = b.source + ": " + kind_name(b.kind);
    if (b.kind == PrintedBlock::Kind::anova || b.kind == PrintedBlock::Kind::fit ||
        b.kind == PrintedBlock::Kind::coefficients)
      bc.title += b.reduced ? " (reduced model)" : " (full model)";
    if (b.kind == PrintedBlock::Kind::coefficients) bc.title += b.actual_units ? ", actual units" : ", coded units";
    const auto& r = a.responses[file.response_index(b.response)];
    switch (b.kind) {
      case PrintedBlock::Kind::anova: compare_anova(b, file, block_fit(b, file, a), bc); break;
      case PrintedBlock::Kind::fit:
        for (const auto& e : b.entries)
          bc.cells.push_back(make(e.key, "value", e.value, statistic(block_fit(b, file, a).statistics, e.key)));
        break;
      case PrintedBlock::Kind::coefficients: {
        const doe::Polynomial& p = b.reduced ? (b.actual_units ? r.actual_final : r.coded_final)
                                             : (b.actual_units ? r.actual_full : r.coded_full);
        for (const auto& e : b.entries) {
          auto t = resolve_term_label(e.key, file.factors);
          std::optional<double> v;
          if (t && std::find(p.terms.begin(), p.terms.end(), *t) != p.terms.end()) v = p.coefficient(*t);
          auto c = make(e.key, "coefficient", e.value, v);
          c.term = t;
          bc.cells.push_back(std::move(c));
        }
        break;
      }
      case PrintedBlock::Kind::optimum: compare_optimum(b, file, a, bc); break;
      case PrintedBlock::Kind::path: compare_path(b, file, a, bc); break;
    }
    out.push_back(std::move(bc));
  }
  return out;
}

}  // namespace ricecal::calibration
