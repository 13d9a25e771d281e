#pragma once
// An analyze-file: one designed experiment as data — factors and their coding, the
// runs, one or more responses, the model and options, optimisation goals, and
// optionally the values a source printed for it (ANOVA cells, fit statistics,
// equations, optimum, path) so that `ricecal reproduce` can audit them.
// The format is documented in README.md ("Analyze-files"); the reader validates it
// and names the JSON path of every problem ([analyze.schema.104] /factors/2/high: ...).
#include <filesystem>
#include <optional>
#include <string>
#include <vector>

#include "calibration/analysis/printed_value.hpp"
#include "doe/anova.hpp"
#include "doe/desirability.hpp"
#include "doe/elimination.hpp"

namespace ricecal::calibration {

struct FactorSpec {
  std::string name;                  // identifier used in terms ("x2")
  std::vector<std::string> aliases;  // other names printed for it ("z2", "A")
  std::string label;                 // words ("shear stiffness per unit area")
  std::string unit;                  // free text; actual values are in this unit
  double low = -1.0;                 // actual value at coded −1
  double high = 1.0;                 // actual value at coded +1 (> low)
  std::optional<double> centre;      // printed centre level when given (may differ from the midpoint)
};

struct ResponseSpec {
  std::string name;
  std::string unit;
  std::string label;
  std::vector<double> values;  // one per run
};

struct ModelSpec {
  std::string kind = "quadratic";  // linear | 2fi | quadratic | custom
  std::vector<std::string> terms;  // custom term labels
};

// The file's "options": doe's own option structs, so that every default and range is
// written once (in doe). JSON keys: ss_type, confidence -> elimination.fit; alpha_out,
// hierarchy -> elimination; eliminate.
struct AnalyzeOptions {
  bool eliminate = false;               // backward elimination by p-value after the full fit
  doe::EliminationOptions elimination;  // alpha_out, hierarchy, and `fit` (ss_type, confidence) for every fit
  const doe::FitOptions& fit() const { return elimination.fit; }
  doe::FitOptions& fit() { return elimination.fit; }
  // doe's validation; messages begin with the field ("alpha_out = ...", "fit.confidence = ...").
  std::vector<std::string> validate() const { return elimination.validate(); }
};

// A laboratory measurement a target should come from (mean of n replicates).
struct Measured {
  double mean = 0.0;
  std::optional<double> sd;
  std::optional<int> n;
  std::string source;  // "Table A8, 45°"
};

struct GoalSpec {
  std::string response;
  doe::Goal goal = doe::Goal::target;
  std::optional<double> target;      // target goal
  std::optional<double> low;         // lower limit L; default: smallest observed response
  std::optional<double> high;        // upper limit U; default: largest observed response
  double weight_lower = 1.0;         // in [0.1, 10]
  double weight_upper = 1.0;         // in [0.1, 10]
  int importance = 3;                // 1..5
  std::optional<Measured> measured;  // the measurement the target stands for
};

struct OptimizerSpec {
  unsigned long long seed = 1;     // seed of the random starts
  std::size_t random_starts = 30;  // random starts besides every design point
  std::size_t max_solutions = 5;   // distinct solutions reported
};

// One printed block: what a table, equation or paragraph of the source printed.
struct PrintedBlock {
  enum class Kind { anova, fit, coefficients, optimum, path };
  Kind kind = Kind::anova;
  std::string source;    // where it was printed ("Table 9, y1")
  std::string response;  // response name (every kind)
  bool reduced = false;  // the block belongs to the reduced model (after elimination)
  std::string pointer;   // JSON pointer of the block in the file

  struct Row {  // anova: label and the cells SS, df, MS, F, p (absent = not printed)
    std::string label;
    std::optional<PrintedValue> cells[5];
    std::string pointer;
  };
  std::vector<Row> rows;

  struct Entry {  // fit: statistic name; coefficients: term label; optimum: factor name
    std::string key;
    PrintedValue value;
    std::string pointer;
  };
  std::vector<Entry> entries;
  bool actual_units = false;  // coefficients: actual (true) or coded units

  // optimum
  std::optional<PrintedValue> predicted;
  std::vector<double> verification;
  std::optional<PrintedValue> verification_mean;
  std::optional<PrintedValue> rel_error_pct;

  // path: actual settings of `factors` at each step and the response observed there
  std::vector<std::string> factors;
  std::vector<std::vector<PrintedValue>> steps;
  std::vector<double> values;
  std::optional<double> target;
  std::optional<Measured> measured;
  std::optional<int> chosen_step;  // 1-based
};

const char* kind_name(PrintedBlock::Kind kind);

struct AnalyzeFile {
  std::string name;  // file name, for messages
  std::string title;
  std::string source;
  std::vector<FactorSpec> factors;
  bool runs_coded = true;                 // runs given in coded (true) or actual units
  std::vector<std::vector<double>> runs;  // runs × factors
  std::vector<ResponseSpec> responses;
  ModelSpec model;
  AnalyzeOptions options;
  std::vector<GoalSpec> goals;
  OptimizerSpec optimizer;
  std::vector<PrintedBlock> printed;

  std::vector<std::string> factor_names() const;
  // Index of the factor called `name` or carrying it as an alias; factors.size() if none.
  std::size_t factor_index(const std::string& name) const;
  // Index of the response called `name`; responses.size() if none.
  std::size_t response_index(const std::string& name) const;
};

// Parse and validate. Throws calibration::Error (analyze.json.100, analyze.schema.1xx).
// Cost bounds of an analyze-file, checked by the reader before anything is fitted
// (analyze.cost.110..112): model terms, runs, and runs x terms^2 (x terms with
// backward elimination) operations.
inline constexpr std::size_t kMaxModelTerms = 500;
inline constexpr std::size_t kMaxAnalyzeRuns = 20'000;
inline constexpr double kMaxFitOperations = 2e10;

AnalyzeFile parse_analyze_file(const std::string& text, const std::string& name);
// Read a file and parse it (analyze.io.100 when it cannot be read).
AnalyzeFile read_analyze_file(const std::filesystem::path& path);

}  // namespace ricecal::calibration
