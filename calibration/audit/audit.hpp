#pragma once
// The audit of printed values: where printed and computed disagree, say what the data
// imply and search, by computation, for the explanation — nothing here knows any
// particular source. In order:
//   (a) a uniform scale factor across an ANOVA table (scale_factor.hpp), with "nice" k;
//   (b) a term label whose numbers belong to another term (every printed cell of the row
//       agrees with exactly one other computed row);
//   (c) a factor coding that reproduces a printed actual-unit equation (coding_search.hpp);
//   (d) single-number slips: sign, power of ten, one digit, last digit (slips.hpp);
//   (e) a target that differs from the measurement it stands for;
//   (f) other definitions of a printed relative error; a printed optimum that only reaches
//       its target on the printed (not the data's) equation; levels of a design that are
//       not the steps of the path they were taken from;
//   (g) a printed centre level that is not the midpoint of the factor's ±1 levels (coded 0
//       is the midpoint), with the equations refitted at the printed centre as evidence;
// and "unexplained", listing the cells, when nothing fits.
#include <string>
#include <vector>

#include "calibration/audit/coding_search.hpp"
#include "calibration/audit/comparison.hpp"

namespace ricecal::calibration {

struct Explanation {
  std::string kind;       // scale_factor, label, coding, sign, power_of_ten, digit, last_digit, target,
                          // relative_error, optimum, levels, centre_level, model_terms, unexplained
  std::string block;      // title of the block it concerns
  std::string text;       // the finding with its evidence
  std::size_t cells = 0;  // disagreeing cells it explains
};

// A level value of some file in a directory (factor levels and path steps), the raw
// material for coding candidates and for the levels-versus-path check.
struct LevelSource {
  std::string file;
  std::string factor;  // name
  std::vector<std::string> aliases;
  std::string unit;
  std::string response;  // of the path, for path steps
  double value = 0.0;
  std::string origin;                     // "low", "path step 3 (Table 12)"
  int path_step = 0;                      // 1-based step number for path values, else 0
  int chosen_step = 0;                    // the path's chosen step (path values only)
  std::vector<std::string> path_factors;  // the path's factor set (path values only)
};

std::vector<LevelSource> collect_levels(const AnalyzeFile& file);

struct FileAudit {
  std::string file;
  std::string title;
  std::vector<BlockComparison> blocks;
  std::vector<Explanation> explanations;
  std::size_t agreeing() const;
  std::size_t disagreeing() const;
};

// `directory_levels` = collect_levels() of every file in the same directory (this one included).
// The returned blocks point into `file.printed`: keep `file` alive while using them.
FileAudit audit_file(const AnalyzeFile& file, const Analysis& analysis,
                     const std::vector<LevelSource>& directory_levels);

// Printed-beside-computed listing with verdicts, then the explanations. `brief`: list
// only the cells that disagree (block headers still show the counts).
std::string audit_text(const FileAudit& audit, bool brief = false);

}  // namespace ricecal::calibration
