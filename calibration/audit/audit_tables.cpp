// The audit, part 1: targets against measurements, design levels against the path they
// came from and printed centre levels against the midpoint, (a) a uniform scale factor
// across an ANOVA table, (b) misplaced term labels.
#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <set>
#include <sstream>

#include "calibration/analysis/term_label.hpp"
#include "calibration/audit/detail/auditor.hpp"
#include "calibration/audit/scale_factor.hpp"
#include "calibration/audit/slips.hpp"
#include "doe/error.hpp"
#include "doe/report.hpp"

namespace ricecal::calibration {

namespace detail {

// (e) targets against the measurements they stand for, as comparison blocks of their own.
void Auditor::add_target_blocks() {
  auto block = [&](const std::string& what, double target, const Measured& m, const PrintedBlock* optimum) {
    BlockComparison bc;
    bc.title = what + ": target vs measurement (" + m.source + ")";
    PrintedValue t = printed_from_double(target);
    CellComparison c{"target", "value", t, m.mean, std::nullopt, t.agrees(m.mean), -1};
    bc.cells.push_back(c);
    audit_.blocks.push_back(std::move(bc));
    BlockComparison& b = audit_.blocks.back();
    if (b.cells[0].agrees) return;
    std::ostringstream os;
    os << "the target " << t.text << " differs from the measured mean " << shortest_text(m.mean) << " (" << m.source
       << ") by " << fmt(target - m.mean, 4);
    if (m.sd && m.n && *m.n > 0)
      os << " = " << fmt(std::abs(target - m.mean) / (*m.sd / std::sqrt(*m.n)), 3) << " standard errors of that mean";
    const std::string edit =
        single_digit_edit(significant_digits(m.mean, t.significant), significant_digits(target, t.significant));
    if (!edit.empty()) os << "; the two differ by a single digit slip (" << edit << ")";
    if (optimum && optimum->rel_error_pct && !optimum->verification.empty()) {
      const double mean = std::accumulate(optimum->verification.begin(), optimum->verification.end(), 0.0) /
                          static_cast<double>(optimum->verification.size());
      const double vs_target = 100 * std::abs(mean - target) / std::abs(target);
      const double vs_measured = 100 * std::abs(mean - m.mean) / std::abs(m.mean);
      os << "; the printed relative error " << optimum->rel_error_pct->text << "% of the verification mean "
         << fmt(mean, 5) << " is " << fmt(vs_target, 3) << "% against the target and " << fmt(vs_measured, 3)
         << "% against the measurement, so the source computed it against "
         << (optimum->rel_error_pct->agrees(vs_target)     ? "the target"
             : optimum->rel_error_pct->agrees(vs_measured) ? "the measurement"
                                                           : "neither");
    }
    explain(b, "target", os.str(), {0});
  };
  for (const auto& g : file_.goals) {
    if (!g.target || !g.measured) continue;
    const PrintedBlock* opt = nullptr;
    for (const auto& p : file_.printed)
      if (p.kind == PrintedBlock::Kind::optimum && p.response == g.response) opt = &p;
    block("goal for " + g.response, *g.target, *g.measured, opt);
  }
  for (const auto& p : file_.printed)
    if (p.kind == PrintedBlock::Kind::path && p.target && p.measured) block(p.source, *p.target, *p.measured, nullptr);
}

// (f) levels of this design against the steps of a path (in another file) they were taken from:
// the path has the same response and exactly this file's factors, and a chosen step c;
// low/centre/high should be the steps c−1, c, c+1.
void Auditor::add_level_blocks() {
  std::map<std::string, std::vector<const LevelSource*>> paths;  // by file
  for (const auto& l : levels_)
    if (l.path_step > 0 && l.file != file_.name && l.chosen_step > 0 &&
        file_.response_index(l.response) < file_.responses.size())
      paths[l.file].push_back(&l);
  for (const auto& [other, steps] : paths) {
    const auto& pf = steps.front()->path_factors;
    if (pf.size() != file_.factors.size()) continue;
    bool match = true;
    for (const auto& f : file_.factors) {
      bool found = false;
      for (const auto* l : steps) found = found || same_factor(f, *l);
      match = match && found;
    }
    if (!match) continue;
    BlockComparison bc;
    const int c = steps.front()->chosen_step;
    bc.title = "factor levels vs path steps " + std::to_string(c - 1) + ", " + std::to_string(c) + ", " +
               std::to_string(c + 1) + " of " + other;
    for (const auto& f : file_.factors) {
      const double lv[3] = {f.low, f.centre.value_or(0.5 * (f.low + f.high)), f.high};
      const char* names[3] = {"low", "centre", "high"};
      std::vector<double> sv;
      for (int s : {c - 1, c, c + 1})
        for (const auto* l : steps)
          if (same_factor(f, *l) && l->path_step == s) sv.push_back(l->value);
      if (sv.size() != 3) continue;
      // A path may run from high to low: compare with the steps sorted by value.
      std::sort(sv.begin(), sv.end());
      for (int i = 0; i < 3; ++i) {
        if (i == 1 && !f.centre) continue;
        PrintedValue p = printed_from_double(lv[i]);
        bc.cells.push_back({f.name, names[i], p, sv[static_cast<std::size_t>(i)], std::nullopt,
                            p.agrees(sv[static_cast<std::size_t>(i)]), -1});
      }
    }
    if (!bc.cells.empty()) audit_.blocks.push_back(std::move(bc));
  }
}

// (g)
void Auditor::add_centre_blocks() {
  for (std::size_t f = 0; f < file_.factors.size(); ++f) {
    const doe::Coding& c = a_.coding[f];
    if (!c.stated_centre) continue;
    const FactorSpec& fs = file_.factors[f];
    BlockComparison bc;
    bc.title = "factor " + fs.name + ": printed centre level vs the midpoint of its -1/+1 levels";
    // A level is a setting, not a rounded result: it agrees only within the coding's own
    // asymmetry tolerance (1e-9 of the range; doe::coding_from_levels), which it failed.
    PrintedValue p = printed_from_double(*c.stated_centre);
    p.half_unit = 1e-9 * (fs.high - fs.low);
    bc.cells.push_back({fs.name, "centre", p, c.centre, std::nullopt, false, -1});
    audit_.blocks.push_back(std::move(bc));
    const double coded_centre = c.to_coded(*c.stated_centre);
    std::ostringstream os;
    os << "the printed centre level " << p.text << " of " << fs.name << " is not the midpoint "
       << doe::rounded_text(c.centre) << " of its -1/+1 levels " << shortest_text(fs.low) << " and "
       << shortest_text(fs.high) << " (on that scale it is coded " << fmt(coded_centre, 4)
       << "); coded 0 is the midpoint (Design-Expert's coding), so the analysis treats the runs at the middle level "
          "as made at "
       << doe::rounded_text(c.centre);
    // Refit every printed actual-unit equation's model with those runs at the printed centre.
    Eigen::MatrixXd moved = a_.coded;
    for (Eigen::Index r = 0; r < moved.rows(); ++r)
      if (moved(r, static_cast<Eigen::Index>(f)) == 0.0) moved(r, static_cast<Eigen::Index>(f)) = coded_centre;
    bool midpoint_reproduces = false;
    for (const auto& cmp : audit_.blocks) {
      const PrintedBlock* eq = cmp.block;
      if (!eq || eq->kind != PrintedBlock::Kind::coefficients || !eq->actual_units) continue;
      const doe::Fit& fit = block_fit(*eq, file_, a_);
      std::size_t at_centre = 0;
      try {
        const doe::Fit refit = doe::fit_model(fit.model, moved, fit.y, a_.coding, fit.options);
        const doe::Polynomial actual = doe::actual_equation(refit);
        for (const auto& cell : cmp.cells)
          if (cell.term && std::find(actual.terms.begin(), actual.terms.end(), *cell.term) != actual.terms.end())
            at_centre += cell.printed.agrees(actual.coefficient(*cell.term));
      } catch (const doe::Error&) {
        continue;  // the moved design cannot carry the model: no evidence either way
      }
      os << "; " << eq->source << " is reproduced in " << cmp.agreeing() << " of " << cmp.cells.size()
         << " printed terms with those runs coded 0, and in " << at_centre << " of " << cmp.cells.size()
         << " with them at the printed centre (coded " << fmt(coded_centre, 4) << ")";
      midpoint_reproduces = midpoint_reproduces || cmp.agreeing() > at_centre;
    }
    if (midpoint_reproduces)
      os << ": the printed equations were computed as if the middle-level runs had been made at the midpoint "
         << doe::rounded_text(c.centre) << ", not at the printed " << p.text
         << " — either the printed centre level is not the one the runs used, or the analysis coded them as 0 "
            "regardless";
    centre_findings_[audit_.blocks.size() - 1] = os.str();
  }
}

// (a)
void Auditor::scale_factor(BlockComparison& b) {
  std::vector<std::pair<PrintedValue, double>> cells;
  std::vector<std::size_t> index;
  for (std::size_t i = 0; i < b.cells.size(); ++i) {
    const auto& c = b.cells[i];
    if ((c.column == "SS" || c.column == "MS") && c.computed) {
      cells.emplace_back(c.printed, *c.computed);
      index.push_back(i);
    }
  }
  auto s = find_scale_factor(cells, hints());
  if (!s) return;
  scale_ = s->k;
  std::vector<std::size_t> explained;
  for (std::size_t j : s->cells) explained.push_back(index[j]);
  std::size_t invariant = 0, invariant_ok = 0;
  for (const auto& c : b.cells)
    if (c.column == "F" || c.column == "p" || c.column == "df") {
      ++invariant;
      invariant_ok += c.agrees;
    }
  std::ostringstream os;
  os << "printed SS and MS = k x computed with k = " << fmt(s->k, 5) << " (any k in [" << fmt(s->low, 6) << ", "
     << fmt(s->high, 6) << "]): it explains " << s->cells.size() << " of " << cells.size() << " SS/MS cells";
  if (!s->nice.empty()) os << "; k = " << s->nice;
  const double root = std::sqrt(s->k);
  const long r = std::lround(root);
  if (r >= 2 && std::abs(root - static_cast<double>(r)) < 1e-3 * root) {
    os << "; sqrt(k) = " << r << ": the table fits responses " << r << " times larger than the file's";
    for (int h : hints())
      if (h == r && h != static_cast<int>(file_.runs.size()))
        os << " (" << r
           << " is also the replicate count of the measurement: consistent with replicate totals in place of means)";
  }
  os << ". The scale-free columns (df, F, p) agree in " << invariant_ok << " of " << invariant << " cells";
  explain(b, "scale_factor", os.str(), explained);
}

// (b)
void Auditor::labels(BlockComparison& b) {
  const doe::Fit& fit = block_fit(*b.block, file_, a_);
  std::map<std::string, std::vector<std::size_t>> rows;
  for (std::size_t i = 0; i < b.cells.size(); ++i)
    if (special_anova_row(b.cells[i].row).empty()) rows[b.cells[i].row].push_back(i);
  for (const auto& [label, cells] : rows) {
    bool wrong = false;
    for (std::size_t i : cells) wrong = wrong || (!b.cells[i].agrees && b.cells[i].explained_by < 0);
    if (!wrong) continue;
    std::vector<const doe::AnovaRow*> candidates;
    for (const auto& r : fit.anova.rows) {
      if (!special_anova_row(r.source).empty()) continue;
      bool all = true;
      for (std::size_t i : cells) {
        const auto& c = b.cells[i];
        std::optional<double> v;
        if (c.column == "SS")
          v = r.ss * scale_;
        else if (c.column == "MS")
          v = r.ms * scale_;
        else if (c.column == "df")
          v = r.df;
        else if (c.column == "F")
          v = r.f;
        else if (c.column == "p")
          v = r.p;
        all = all && v && c.printed.agrees(*v);
      }
      if (all) candidates.push_back(&r);
    }
    const auto own = b.cells[cells.front()].term;
    std::ostringstream os;
    const std::vector<std::string> names = file_.factor_names();
    if (candidates.size() == 1) {
      const std::string to = doe::parse_term(candidates[0]->source,
                                             [&] {
                                               std::vector<std::string> l;
                                               for (std::size_t f = 0; f < file_.factors.size(); ++f)
                                                 l.push_back(doe::factor_letter(f));
                                               return l;
                                             }())
                                 .label(names);
      os << "the numbers printed for \"" << label << "\"" << (own ? "" : " (a label that names no factor of the file)")
         << " are those of the computed term " << to << ": all " << cells.size() << " printed cells agree with it";
      explain(b, "label", os.str(), cells);
    } else if (candidates.size() > 1) {
      os << "the numbers printed for \"" << label << "\" agree with " << candidates.size()
         << " computed terms (ambiguous; printed precision too coarse)";
      explain(b, "label", os.str(), {});
    }
  }
}

}  // namespace detail

}  // namespace ricecal::calibration
