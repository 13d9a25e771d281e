#include "calibration/audit/audit.hpp"
// Orchestration of the audit, single-number slips, "unexplained", and the text report.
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
    auto add = [&](double v, const char* what) {
      out.push_back({file.name, f.name, f.aliases, f.unit, "", v, what, 0, 0, {}});
    };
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

namespace detail {

bool same_factor(const FactorSpec& f, const LevelSource& l) {
  if (f.unit != l.unit) return false;
  if (f.name == l.factor) return true;
  for (const auto& a : f.aliases)
    for (const auto& b : l.aliases)
      if (a == b) return true;
  return false;
}

Auditor::Auditor(const AnalyzeFile& file, const Analysis& a, const std::vector<LevelSource>& levels)
    : file_(file), a_(a), levels_(levels) {
  audit_.file = file.name;
  audit_.title = file.title;
  audit_.blocks = compare_printed(file, a);
}

FileAudit Auditor::run() {
  add_target_blocks();
  add_level_blocks();
  add_centre_blocks();
  for (auto& b : audit_.blocks) {
    if (b.agreeing() == b.cells.size()) continue;
    switch (b.block ? b.block->kind : PrintedBlock::Kind::path) {
      case PrintedBlock::Kind::anova:
        scale_factor(b);
        labels(b);
        break;
      case PrintedBlock::Kind::coefficients:
        if (b.block->actual_units) coding(b);
        model_terms(b);
        break;
      case PrintedBlock::Kind::optimum: optimum(b); break;
      default: break;
    }
    if (auto it = centre_findings_.find(static_cast<std::size_t>(&b - audit_.blocks.data()));
        it != centre_findings_.end())
      explain(b, "centre_level", it->second, {0});
    if (!b.block) levels(b);
    slips(b);
    unexplained(b);
  }
  return std::move(audit_);
}

int Auditor::explain(BlockComparison& b, const std::string& kind, const std::string& text,
                     const std::vector<std::size_t>& cells) {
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

std::vector<int> Auditor::hints() const {
  std::set<int> h{static_cast<int>(file_.runs.size())};
  for (const auto& g : file_.goals)
    if (g.measured && g.measured->n) h.insert(*g.measured->n);
  for (const auto& b : file_.printed)
    if (b.measured && b.measured->n) h.insert(*b.measured->n);
  return {h.begin(), h.end()};
}

double Auditor::scaled(const CellComparison& c) const {
  return (c.column == "SS" || c.column == "MS") ? scale_ * *c.computed : *c.computed;
}

// (d)
void Auditor::slips(BlockComparison& b) {
  for (std::size_t i = 0; i < b.cells.size(); ++i) {
    auto& c = b.cells[i];
    if (c.agrees || c.explained_by >= 0 || !c.computed) continue;
    const double v = best_values_.count(i) ? best_values_[i] : scaled(c);
    if (auto s = find_slip(c.printed, v)) explain(b, s->kind, c.row + " " + c.column + ": " + s->text, {i});
  }
  best_values_.clear();
}

void Auditor::unexplained(BlockComparison& b) {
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

}  // namespace detail

FileAudit audit_file(const AnalyzeFile& file, const Analysis& analysis, const std::vector<LevelSource>& levels) {
  return detail::Auditor(file, analysis, levels).run();
}

std::string audit_text(const FileAudit& audit, bool brief) {
  std::ostringstream os;
  os << "== " << audit.file << (audit.title.empty() ? "" : ": " + audit.title) << "\n";
  for (const auto& b : audit.blocks) {
    os << "-- " << b.title << "  [" << b.agreeing() << " of " << b.cells.size() << " agree]\n";
    for (const auto& n : b.notes) os << "   note: " << n << "\n";
    for (const auto& c : b.cells) {
      if (brief && c.agrees) continue;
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
