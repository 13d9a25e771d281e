#pragma once
// The audit's working state (internal to audit*.cpp): one Auditor per file, holding the
// comparison blocks and the explanations as they are found. The steps live in
// audit.cpp (orchestration, slips, report), audit_tables.cpp (targets, levels vs path,
// scale factor, labels) and audit_equations.cpp (coding, model terms, optimum, levels).
#include <map>
#include <string>
#include <vector>

#include "calibration/audit/audit.hpp"
#include "doe/report.hpp"

namespace ricecal::calibration::detail {

inline std::string fmt(double v, int s = 4) { return doe::format_number(v, s); }

// Same factor in another file: same unit, and the same name or a shared alias.
bool same_factor(const FactorSpec& f, const LevelSource& l);

class Auditor {
 public:
  Auditor(const AnalyzeFile& file, const Analysis& a, const std::vector<LevelSource>& levels);
  FileAudit run();

 private:
  int explain(BlockComparison& b, const std::string& kind, const std::string& text,
              const std::vector<std::size_t>& cells);
  std::vector<int> hints() const;
  // (e) targets against the measurements they stand for, as comparison blocks of their own.
  void add_target_blocks();
  // (f) levels of this design against the steps of a path (in another file) they were taken from:
  // the path has the same response and exactly this file's factors, and a chosen step c;
  // low/centre/high should be the steps c−1, c, c+1.
  void add_level_blocks();
  // (g) a printed centre level that is not the midpoint of the factor's ±1 levels: the
  // coding puts coded 0 at the midpoint, so the equations treat the runs at the middle
  // level as made at the midpoint. Evidence: each printed actual-unit equation refitted with
  // those runs at the printed centre instead.
  void add_centre_blocks();
  // (a)
  void scale_factor(BlockComparison& b);
  double scaled(const CellComparison& c) const;
  // (b)
  void labels(BlockComparison& b);
  // (c)
  void coding(BlockComparison& b);
  void model_terms(BlockComparison& b);
  // (f) the optimum: other relative-error definitions; the printed equation at the printed settings.
  void optimum(BlockComparison& b);
  // Levels that disagree with the path they came from, but that the coding found in (c)
  // uses: the analysis was run on the path steps, and the printed levels are not what it used.
  void levels(BlockComparison& b);
  // (d)
  void slips(BlockComparison& b);
  void unexplained(BlockComparison& b);

  const AnalyzeFile& file_;
  const Analysis& a_;
  const std::vector<LevelSource>& levels_;
  FileAudit audit_;
  double scale_ = 1.0;
  std::map<std::size_t, double> best_values_;
  std::map<std::string, std::vector<doe::Coding>> found_coding_;  // per response, from (c)
  std::map<std::size_t, std::string> centre_findings_;            // block index → finding, from (g)
};

}  // namespace ricecal::calibration::detail
