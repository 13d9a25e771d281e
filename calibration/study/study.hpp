#pragma once
// A study (`"format": "ricecal-study/1"`, README "Studies"): one calibration as
// data — the simulator(s), the factors and the settings they drive, settings
// fixed for every run, seeds, the measured responses and their goals, the
// ordered stages and the output folder. The reader validates everything that
// can be checked before a run and names the JSON path of every problem:
//   [study.schema.104] /factors/2/high: 0.3 must be greater than low 0.8
//
//   study.json.100     not valid JSON (file:line:column)
//   study.io.100       a file cannot be read or written
//   study.schema.101   unknown key (lists the allowed keys)
//   study.schema.102   missing required key
//   study.schema.103   wrong JSON type
//   study.schema.104   value out of range (low >= high, a log factor <= 0, ...)
//   study.schema.105   NaN or infinite number
//   study.schema.106   mismatched lengths or a duplicate name
//   study.schema.107   unknown name (test, factor, response, unit, stage kind)
//   study.schema.108   a setting pointer that names no setting of any test
//   study.schema.109   a stage that needs an earlier stage which is not there
//   study.schema.110   a target that cannot be reached (outside the response's range or goal limits)
//   study.schema.111   a measurements file names a test the study does not simulate
//   study.run.201      a run failed twice (the simulator's message; finished runs are kept)
//   study.run.202      a run returned no number under a response's name
//   study.stage.301    the target is not reachable (the reachable range is in the message and the report)
//   study.stage.302    a stage cannot go on (no effect in the screening, a degenerate fit)
#include <nlohmann/json.hpp>

#include <cstdint>
#include <filesystem>
#include <limits>
#include <optional>
#include <string>
#include <vector>

#include "calibration/analysis/analyze_file.hpp"
#include "calibration/diagnosis/measurements.hpp"
#include "calibration/study/stage_options.hpp"
#include "doe/desirability.hpp"

namespace ricecal::calibration {

// One simulator of the study; responses name it. Several tests share the factors.
struct StudyTest {
  std::string name;           // how responses name it ("bending")
  nlohmann::json spec;        // what make_simulator builds ({"test": "bending"}, {"command": [...]}, ...)
  nlohmann::json settings;    // the study's settings for it (inline or settings_file), applied over the defaults
  std::string settings_file;  // where they came from ("" = inline)
  std::string pointer;        // "/simulator" or "/simulator/1"
};

struct StudyFactor {
  std::string name;                   // identifier used in terms and tables ("kn")
  std::string label;                  // words ("normal stiffness per unit area")
  std::string unit;                   // unit of low/high and of every reported value
  double low = 0, high = 1;           // screening range (actual units), low < high
  bool log = false;                   // coded in log10 (searched over orders of magnitude)
  std::vector<std::string> settings;  // JSON pointers into the settings this factor sets
  double to_setting = 1;              // setting value = actual x to_setting (from the unit, or given)
  double limit_low = -std::numeric_limits<double>::infinity();  // physical limits (actual units):
  double limit_high = std::numeric_limits<double>::infinity();  // no run goes outside them
  std::optional<double> hold;     // value while the factor is not varied (default: the screening centre)
  std::optional<double> article;  // a published calibrated value, for the report's comparison
  std::string pointer;            // "/factors/2"

  double scale(double actual) const;    // log10(actual) or actual: the space coding is linear in
  double unscale(double scaled) const;  // inverse of scale
  double centre() const;                // actual value at the screening centre (geometric mean when log)
  double held() const { return hold.value_or(centre()); }
};

struct StudyResponse {
  std::string name;  // column name in tables and equations (unique in the study)
  std::string key;   // the simulator's response key ("peak_force_N"; default: name)
  std::string test;  // the test that returns it
  std::string label;
  std::string unit;
  std::optional<Measured> measured;
  doe::Goal goal = doe::Goal::none;  // none | target | maximize | minimize | in_range
  std::optional<double> target;
  std::optional<double> low, high;  // desirability limits L, U (default: the observed range, widened to the target)
  double weight_lower = 1, weight_upper = 1;
  int importance = 3;
  std::optional<std::pair<double, double>> range;  // the response's physical range (e.g. [0, 100] for a rate)
  std::string pointer;
  std::string target_pointer;  // where the target was written ("/responses/0/target" or ".../measured/mean")
};

struct StudySeeds {
  std::uint64_t base = 1;  // replicate r of a design point runs with seed base + r (written to /run/seed)
  int replicates = 1;      // runs per design point
  // "replicates" given in the study: also the seeds of every measured condition. Not given:
  // a condition runs kConditionSeeds seeds when its test is seed-dependent there, else one
  // (condition_runs.hpp).
  bool replicates_given = false;
};

// A measurements file of the study (`"measurements": PATH | [PATHS]`): the model is compared
// with it at every condition (`ricecal compare`, `ricecal diagnose`) and a least_squares
// stage can fit to it.
struct StudyMeasurements {
  std::string file;      // as written in the study (relative to its folder)
  std::string pointer;   // "/measurements" or "/measurements/1"
  std::size_t test = 0;  // the study's simulator that reproduces it
  Measurements data;
};

struct Study {
  std::string file;              // path as given (messages, the report)
  std::filesystem::path folder;  // folder of the study file (settings_file paths are relative to it)
  std::string title;
  std::string description;
  std::vector<StudyTest> tests;
  std::vector<StudyFactor> factors;
  nlohmann::json fixed = nlohmann::json::object();  // {pointer: value} applied to every run of every test that has it
  StudySeeds seeds;
  std::vector<StudyResponse> responses;
  std::vector<StageSpec> stages;
  std::vector<StudyMeasurements> measurements;
  // Effects switched on: {"loading_rate": {"strength_per_decade": 0.05}, ...}, applied at
  // /effects/NAME/PARAMETER of every test that has them; a factor may drive any of them.
  nlohmann::json effects = nlohmann::json::object();
  std::string output;     // output folder ("" = results/<study file stem>)
  nlohmann::json source;  // the study as read

  std::size_t factor_index(const std::string& name) const;    // factors.size() if none
  std::size_t response_index(const std::string& name) const;  // responses.size() if none
  std::size_t test_index(const std::string& name) const;      // tests.size() if none
};

// Parse and validate (everything that needs no simulator). Throws calibration::Error.
Study parse_study(const nlohmann::json& json, const std::string& file, const std::filesystem::path& folder);
// Read (base/json_text.hpp) and parse.
Study read_study(const std::filesystem::path& path);

}  // namespace ricecal::calibration
