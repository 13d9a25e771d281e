#include "calibration/audit/audit.hpp"

#include <algorithm>
#include <cmath>
#include <map>
#include <numeric>
#include <set>
#include <sstream>

#include "calibration/analysis/term_label.hpp"
#include "calibration/audit/scale_factor.hpp"
#include "calibration/audit/slips.hpp"
#include "doe/report.hpp"

namespace ricecal::calibration {

std::size_t FileAudit::agreeing() const {
  std::size_t n = 0;
  for (const auto& b : blocks) n += b.agreeing();
  return n;
}
std::size_t FileAudit::disagreeing() const {
  std::size_t n = 0;
  for (const auto& b : blocks) n += b.cells.size() - b.agreeing();
  return n;
}

std::vector<LevelSource> collect_levels(const AnalyzeFile& file) {
  std::vector<LevelSource> out;
  for (const auto& f : file.factors) {
    auto add = [&](double v, const char* what) { out.push_back({file.name, f.name, f.aliases, f.unit, "", v, what, 0, 0, {}}); };
    add(f.low, "low");
    add(f.high, "high");
    if (f.centre) add(*f.centre, "centre");
  }
  for (const auto& b : file.printed) {
    if (b.kind != PrintedBlock::Kind::path) continue;
    for (std::size_t s = 0; s < b.steps.size(); ++s)
      for (std::size_t k = 0; k < b.factors.size(); ++k) {
        const auto& f = file.factors[file.factor_index(b.factors[k])];
        out.push_back({file.name, f.name, f.aliases, f.unit, b.response, b.steps[s][k].value,
                       "path step " + std::to_string(s + 1) + " (" + b.source + ")", static_cast<int>(s + 1),
                       b.chosen_step.value_or(0), b.factors});
      }
  }
  return out;
}

namespace {

std::string fmt(double v, int s = 4) { return doe::format_number(v, s); }

bool same_factor(const FactorSpec& f, const LevelSource& l) {
  if (f.unit != l.unit) return false;
  if (f.name == l.factor) return true;
  for (const auto& a : f.aliases)
    for (const auto& b : l.aliases)
      if (a == b) return true;
  return false;
}

class Auditor {
 public:
  Auditor(const AnalyzeFile& file, const Analysis& a, const std::vector<LevelSource>& levels)
      : file_(file), a_(a), levels_(levels) {
    audit_.file = file.name;
    audit_.title = file.title;
    audit_.blocks = compare_printed(file, a);
  }

  FileAudit run() {
    add_target_blocks();
    add_level_blocks();
    for (auto& b : audit_.blocks) {
      if (b.agreeing() == b.cells.size()) continue;
      switch (b.block ? b.block->kind : PrintedBlock::Kind::path) {
        case PrintedBlock::Kind::anova: scale_factor(b); labels(b); break;
        case PrintedBlock::Kind::coefficients:
          if (b.block->actual_units) coding(b);
          model_terms(b);
          break;
        case PrintedBlock::Kind::optimum: optimum(b); break;
        default: break;
      }
      slips(b);
      unexplained(b);
    }
    return std::move(audit_);
  }

 private:
  int explain(BlockComparison& b, const std::string& kind, const std::string& text, const std::vector<std::size_t>& cells) {
    const int id = static_cast<int>(audit_.explanations.size());
    std::size_t n = 0;
    for (std::size_t i : cells)
      if (!b.cells[i].agrees && b.cells[i].explained_by < 0) {
        b.cells[i].explained_by = id;
        ++n;
      }
    audit_.explanations.push_back({kind, b.title, text, n});
    return id;
  }

  std::vector<int> hints() const {
    std::set<int> h{static_cast<int>(file_.runs.size())};
    for (const auto& g : file_.goals)
      if (g.measured && g.measured->n) h.insert(*g.measured->n);
    for (const auto& b : file_.printed)
      if (b.measured && b.measured->n) h.insert(*b.measured->n);
    return {h.begin(), h.end()};
  }

  // (e) targets against the measurements they stand for, as comparison blocks of their own.
  void add_target_blocks() {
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
      os << "the target " << t.text << " differs from the measured mean " << shortest_text(m.mean) << " ("
         << m.source << ") by " << fmt(target - m.mean, 4);
      if (m.sd && m.n && *m.n > 0)
        os << " = " << fmt(std::abs(target - m.mean) / (*m.sd / std::sqrt(*m.n)), 3) << " standard errors of that mean";
      const std::string edit = single_digit_edit(significant_digits(m.mean, t.significant), significant_digits(target, t.significant));
      if (!edit.empty()) os << "; the two differ by a single digit slip (" << edit << ")";
      if (optimum && optimum->rel_error_pct && !optimum->verification.empty()) {
        const double mean = std::accumulate(optimum->verification.begin(), optimum->verification.end(), 0.0) /
                            static_cast<double>(optimum->verification.size());
        const double vs_target = 100 * std::abs(mean - target) / std::abs(target);
        const double vs_measured = 100 * std::abs(mean - m.mean) / std::abs(m.mean);
        os << "; the printed relative error " << optimum->rel_error_pct->text << "% of the verification mean "
           << fmt(mean, 5) << " is " << fmt(vs_target, 3) << "% against the target and " << fmt(vs_measured, 3)
           << "% against the measurement, so the source computed it against "
           << (optimum->rel_error_pct->agrees(vs_target) ? "the target"
                                                          : optimum->rel_error_pct->agrees(vs_measured) ? "the measurement" : "neither");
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
  void add_level_blocks() {
    std::map<std::string, std::vector<const LevelSource*>> paths;  // by file
    for (const auto& l : levels_)
      if (l.path_step > 0 && l.file != file_.name && l.chosen_step > 0 && file_.response_index(l.response) < file_.responses.size())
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
          bc.cells.push_back({f.name, names[i], p, sv[static_cast<std::size_t>(i)], std::nullopt, p.agrees(sv[static_cast<std::size_t>(i)]), -1});
        }
      }
      if (!bc.cells.empty()) audit_.blocks.push_back(std::move(bc));
    }
  }

  // (a)
  void scale_factor(BlockComparison& b) {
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
          os << " (" << r << " is also the replicate count of the measurement: consistent with replicate totals in place of means)";
    }
    os << ". The scale-free columns (df, F, p) agree in " << invariant_ok << " of " << invariant << " cells";
    explain(b, "scale_factor", os.str(), explained);
  }

  double scaled(const CellComparison& c) const {
    return (c.column == "SS" || c.column == "MS") ? scale_ * *c.computed : *c.computed;
  }

  // (b)
  void labels(BlockComparison& b) {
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
          if (c.column == "SS") v = r.ss * scale_;
          else if (c.column == "MS") v = r.ms * scale_;
          else if (c.column == "df") v = r.df;
          else if (c.column == "F") v = r.f;
          else if (c.column == "p") v = r.p;
          all = all && v && c.printed.agrees(*v);
        }
        if (all) candidates.push_back(&r);
      }
      const auto own = b.cells[cells.front()].term;
      std::ostringstream os;
      const std::vector<std::string> names = file_.factor_names();
      if (candidates.size() == 1) {
        const std::string to = doe::parse_term(candidates[0]->source, [&] {
                                 std::vector<std::string> l;
                                 for (std::size_t f = 0; f < file_.factors.size(); ++f) l.push_back(doe::factor_letter(f));
                                 return l;
                               }()).label(names);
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

  // (c)
  void coding(BlockComparison& b) {
    const auto& r = a_.responses[file_.response_index(b.block->response)];
    const doe::Polynomial& coded = b.block->reduced ? r.coded_final : r.coded_full;
    std::vector<std::pair<std::optional<doe::Term>, PrintedValue>> printed;
    for (const auto& c : b.cells) printed.emplace_back(c.term, c.printed);
    std::vector<std::vector<LevelValue>> values(file_.factors.size());
    for (std::size_t f = 0; f < file_.factors.size(); ++f) {
      const auto& fs = file_.factors[f];
      const double range = fs.high - fs.low;
      for (const auto& l : levels_) {
        if (!same_factor(fs, l)) continue;
        if (l.file != file_.name && (l.value < fs.low - 10 * range || l.value > fs.high + 10 * range)) continue;
        values[f].push_back({l.value, (l.file == file_.name ? std::string("own ") : l.file + " ") + l.origin});
      }
    }
    const CodingSearch s = search_coding(coded, a_.coding, printed, values, file_.factor_names());
    std::ostringstream os;
    if (s.best_matches > s.own_matches) {
      os << "a different coding reproduces " << s.best_matches << " of " << printed.size() << " printed terms (the file's coding: "
         << s.own_matches << "; " << s.evaluated << " codings tried):";
      for (std::size_t f = 0; f < s.best.size(); ++f)
        if (s.changed[f])
          os << " " << file_.factors[f].name << " centre " << fmt(s.best[f].centre, 6) << ", half-range "
             << fmt(s.best[f].half_range, 6) << " [" << s.best[f].origin << "];";
      std::vector<std::size_t> cells;
      for (std::size_t i = 0; i < s.matched.size(); ++i)
        if (s.matched[i]) cells.push_back(i);
      explain(b, "coding", os.str(), cells);
    } else if (b.cells.size() - b.agreeing() >= 2) {
      os << "no coding built from the levels of this file and its neighbours reproduces more printed terms than the file's own ("
         << s.own_matches << " of " << printed.size() << "; " << s.evaluated << " codings tried)";
      explain(b, "coding", os.str(), {});
    }
    for (std::size_t i = 0; i < b.cells.size(); ++i)
      if (!std::isnan(s.best_values[i])) best_values_[i] = s.best_values[i];
    if (!s.implied.empty() && s.best_matches < printed.size() && b.cells.size() - b.agreeing() >= 2) {
      std::ostringstream im;
      im << "what the printed terms imply about the coding: ";
      for (std::size_t i = 0; i < s.implied.size(); ++i) im << (i ? "; " : "") << s.implied[i];
      explain(b, "coding", im.str(), {});
    }
  }

  void model_terms(BlockComparison& b) {
    std::vector<std::size_t> missing;
    std::string list;
    for (std::size_t i = 0; i < b.cells.size(); ++i)
      if (!b.cells[i].computed && b.cells[i].term) {
        missing.push_back(i);
        list += (list.empty() ? "" : ", ") + b.cells[i].row;
      }
    if (missing.empty()) return;
    explain(b, "model_terms", "the printed equation has terms the computed " + std::string(b.block->reduced ? "reduced" : "full") +
                                  " model does not: " + list + " (the term selection differs)", missing);
  }

  // (f) the optimum: other relative-error definitions; the printed equation at the printed settings.
  void optimum(BlockComparison& b) {
    const PrintedBlock& p = *b.block;
    std::optional<double> target;
    std::optional<Measured> measured;
    for (const auto& g : file_.goals)
      if (g.response == p.response) {
        target = g.target;
        measured = g.measured;
      }
    for (std::size_t i = 0; i < b.cells.size(); ++i) {
      auto& c = b.cells[i];
      if (c.agrees || c.explained_by >= 0) continue;
      if (c.row.rfind("relative error", 0) == 0 && target && !p.verification.empty()) {
        const double m = std::accumulate(p.verification.begin(), p.verification.end(), 0.0) / static_cast<double>(p.verification.size());
        std::vector<std::pair<std::string, double>> defs = {{"|mean - target|/mean", std::abs(m - *target) / std::abs(m)}};
        if (measured) {
          defs.push_back({"|mean - measured|/measured", std::abs(m - measured->mean) / std::abs(measured->mean)});
          defs.push_back({"|mean - measured|/mean", std::abs(m - measured->mean) / std::abs(m)});
        }
        for (const auto& [name, v] : defs)
          if (c.printed.agrees(100 * v)) {
            explain(b, "relative_error", "the printed relative error " + c.printed.text + "% is " + name + " = " +
                                             fmt(100 * v, 4) + "% (divided by another quantity than the target; " +
                                             "against the target it is " + fmt(*c.computed, 4) + "%)", {i});
            break;
          }
      }
      if (c.row == "y at printed optimum") {
        // Evaluate every printed actual-unit equation of this response at the printed settings.
        for (const auto& eq : file_.printed) {
          if (eq.kind != PrintedBlock::Kind::coefficients || !eq.actual_units || eq.response != p.response) continue;
          double y = 0;
          bool ok = true;
          for (const auto& e : eq.entries) {
            auto t = resolve_term_label(e.key, file_.factors);
            if (!t) { ok = false; break; }
            double term = e.value.value;
            for (std::size_t f = 0; f < t->powers.size(); ++f) {
              if (!t->powers[f]) continue;
              std::optional<double> x;
              for (const auto& s : p.entries)
                if (file_.factor_index(s.key) == f) x = s.value.value;
              if (!x) x = a_.coding[f].centre;
              term *= std::pow(*x, t->powers[f]);
            }
            y += term;
          }
          if (!ok) continue;
          std::ostringstream os;
          os << "the computed model misses the target at the printed settings (nearest " << fmt(*c.computed, 5)
             << "); the printed " << eq.source << " gives y = " << fmt(y, 5) << " there"
             << (c.printed.agrees(y) ? ", which meets the target: the optimum was searched on the printed equation"
                                     : ", which does not meet the target either");
          explain(b, c.printed.agrees(y) ? "optimum" : "unexplained", os.str(), {i});
        }
      }
    }
  }

  // (d)
  void slips(BlockComparison& b) {
    for (std::size_t i = 0; i < b.cells.size(); ++i) {
      auto& c = b.cells[i];
      if (c.agrees || c.explained_by >= 0 || !c.computed) continue;
      const double v = best_values_.count(i) ? best_values_[i] : scaled(c);
      if (auto s = find_slip(c.printed, v)) explain(b, s->kind, c.row + " " + c.column + ": " + s->text, {i});
    }
    best_values_.clear();
  }

  void unexplained(BlockComparison& b) {
    std::ostringstream os;
    std::vector<std::size_t> cells;
    for (std::size_t i = 0; i < b.cells.size(); ++i) {
      const auto& c = b.cells[i];
      if (c.agrees || c.explained_by >= 0) continue;
      os << (cells.empty() ? "" : "; ") << c.row << " " << c.column << " printed " << c.printed.text << ", computed "
         << (c.computed ? fmt(*c.computed, 6) : std::string("(nothing corresponds)"));
      cells.push_back(i);
    }
    if (!cells.empty()) explain(b, "unexplained", "no explanation found for: " + os.str(), cells);
    scale_ = 1.0;
  }

  const AnalyzeFile& file_;
  const Analysis& a_;
  const std::vector<LevelSource>& levels_;
  FileAudit audit_;
  double scale_ = 1.0;
  std::map<std::size_t, double> best_values_;
};

}  // namespace

FileAudit audit_file(const AnalyzeFile& file, const Analysis& analysis, const std::vector<LevelSource>& levels) {
  return Auditor(file, analysis, levels).run();
}

std::string audit_text(const FileAudit& audit) {
  std::ostringstream os;
  os << "== " << audit.file << (audit.title.empty() ? "" : ": " + audit.title) << "\n";
  for (const auto& b : audit.blocks) {
    os << "-- " << b.title << "  [" << b.agreeing() << " of " << b.cells.size() << " agree]\n";
    for (const auto& n : b.notes) os << "   note: " << n << "\n";
    for (const auto& c : b.cells) {
      std::ostringstream line;
      line << "   " << c.row << " " << c.column << ": printed " << c.printed.text << ", computed "
           << (c.computed ? doe::format_number(*c.computed, std::max(4, c.printed.significant + 1)) : std::string("-"));
      std::string s = line.str();
      if (s.size() < 64) s += std::string(64 - s.size(), ' ');
      os << s << "  " << (c.agrees ? "agrees" : "DISAGREES");
      if (!c.agrees && c.explained_by >= 0) os << " [" << (c.explained_by + 1) << "]";
      os << "\n";
    }
  }
  if (!audit.explanations.empty()) os << "Audit:\n";
  for (std::size_t i = 0; i < audit.explanations.size(); ++i) {
    const auto& e = audit.explanations[i];
    os << "  [" << (i + 1) << "] " << e.kind << " (" << e.block << "): " << e.text << "\n";
  }
  os << "Summary: " << audit.agreeing() << " printed values agree, " << audit.disagreeing() << " disagree\n";
  return os.str();
}

}  // namespace ricecal::calibration
