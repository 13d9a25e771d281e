#pragma once
// What the stages of one study share: the study, its simulators and the
// resolved settings every run starts from, the runner, the clock, and one way
// to run a batch of design points (`evaluate`): every point x seed x test in
// one Runner::run call, so a pool or MPI ranks can run them side by side.
#include <chrono>
#include <cstdint>
#include <memory>
#include <string>
#include <vector>

#include <nlohmann/json.hpp>

#include "calibration/runner/runner.hpp"
#include "calibration/study/study.hpp"

namespace ricecal::calibration {

// Seconds since `start` (steady clock).
double seconds_since(std::chrono::steady_clock::time_point start);

// CPU seconds (user + system) of this process and its finished children: on a shared
// machine the honest measure of what a study cost, beside its wall time.
double process_cpu_seconds();

// Where the wall time of a study went (seconds).
struct StudyTiming {
  double runner = 0;      // inside Runner::run (simulations, the store, scheduling)
  double simulation = 0;  // summed wall time of the runs executed now (over every job)
  double statistics = 0;  // fits, ANOVA, elimination, optimisation, reachability searches
  // Core-seconds the runner's jobs sat idle because a batch had fewer runs to execute than
  // jobs: (jobs − k) · the batch's wall time for a batch of 0 < k < jobs runs (a path step,
  // one verification run). Neither simulation nor overhead.
  double idle_core = 0;
  int executed = 0;       // runs executed now
  int from_store = 0;     // runs found in the store (or identical to another run of the same batch)
  int retried = 0;        // runs that failed once and were run again
};

// The runs of a batch of design points: values[response][point][seed].
struct Evaluation {
  std::vector<std::vector<double>> points;        // [point][factor], actual units, every factor of the study
  std::vector<std::vector<std::uint64_t>> seeds;  // [point][replicate]; every point has as many
  std::vector<std::vector<std::vector<double>>> values;
  std::vector<std::vector<std::vector<nlohmann::json>>> details;  // [test][point][seed] (when kept)
  double mean(std::size_t response, std::size_t point) const;
  double sd(std::size_t response, std::size_t point) const;  // 0 for one seed
};

// A warning the runs of one test gave, e.g. a bending run whose loading curve was not
// quasi-static at its peak: the stages use the number regardless, so the result lists it.
// Texts that differ only in their numbers (a time step, a ratio) count as one.
struct RunWarning {
  std::string test;       // the study's simulator name
  std::string text;       // the words of the first run that gave it
  std::string first_run;  // that run's label
  int runs = 0;           // evaluated runs that gave it (executed now or found in the store)
};

class StudyContext {
 public:
  // Builds the simulators and checks every setting pointer (factors, fixed) against
  // their settings (study.schema.108, naming the pointer and what exists there).
  // No run happens (and nothing is written) before attach().
  // `factory` builds the simulators (empty: make_simulator; tests pass in-process ones, as
  // the runner's RunnerOptions::factory, which must build the same).
  StudyContext(const Study& study, int jobs, const SimulatorFactory& factory = {});
  void attach(Runner& runner) { runner_ = &runner; }

  const Study& study() const { return study_; }
  int jobs() const { return jobs_; }
  StudyTiming& timing() { return timing_; }
  const StudyTiming& timing() const { return timing_; }
  const std::string& identity(std::size_t test) const { return identities_[test]; }
  double cpu_at_start() const { return cpu_at_start_; }

  // Runs every point with every seed on every test that a response reads.
  // Throws study.run.201 (a run failed twice) or study.run.202 (no number under a response's key).
  Evaluation evaluate(const std::vector<std::vector<double>>& points,
                      const std::vector<std::vector<std::uint64_t>>& seeds, const std::string& stage,
                      bool keep_details = false);
  // Every point with the same seeds.
  Evaluation evaluate_common(const std::vector<std::vector<double>>& points, const std::vector<std::uint64_t>& seeds,
                             const std::string& stage, bool keep_details = false);

  // Every distinct warning of the runs evaluated so far, in the order first seen.
  const std::vector<RunWarning>& run_warnings() const { return warnings_; }

  // The settings of one run (for the report and `ricecal sim`): resolved base + fixed + factors.
  nlohmann::json run_settings(std::size_t test, const std::vector<double>& point) const;

  // The study's centre: every factor at its held value (screening centre unless "hold").
  std::vector<double> held_point() const;

  // Whether a run of test `test` at these resolved settings follows its seed
  // (Simulator::seed_dependent).
  bool seed_dependent(std::size_t test, const nlohmann::json& settings) const {
    return simulators_[test]->seed_dependent(settings);
  }

  // The effects test `test` can switch on (Simulator::effect_catalog).
  const nlohmann::json& effect_catalog(std::size_t test) const { return catalogs_[test]; }

  // Runs requests as they are (built by the caller from run_settings), counting them in the
  // timing; a failed run is returned, not thrown (the caller names what it was for).
  std::vector<RunResult> run_requests(const std::vector<RunRequest>& requests, const std::string& stage);

 private:
  const Study& study_;
  Runner* runner_ = nullptr;
  int jobs_;
  double cpu_at_start_ = process_cpu_seconds();
  StudyTiming timing_;
  std::vector<std::string> identities_;
  std::vector<nlohmann::json> base_;                          // per test: defaults + study settings + fixed
  std::vector<std::vector<std::vector<std::string>>> where_;  // [factor][test] pointers present in that test
  std::vector<bool> needed_;                                  // per test: some response reads it
  std::vector<nlohmann::json> catalogs_;                      // per test: its effect catalog
  std::vector<std::unique_ptr<Simulator>> simulators_;        // per test (what it declares; runs go to the runner)
  std::vector<RunWarning> warnings_;                          // see run_warnings()
  void note_warnings(std::size_t test, const nlohmann::json& detail, const std::string& label);
};

}  // namespace ricecal::calibration
