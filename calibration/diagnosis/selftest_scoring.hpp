#pragma once
// Scoring one verdict of `ricecal diagnose` against a scenario's truth, and the per-scenario
// tally (selftest_scenarios.hpp). The verdict's named set is `missing_effects` (every kept
// effect, also when it is only the `next_effect`), its ambiguity `ambiguous_with`.
//
// One outcome per trial:
//  - nothing planted (clean, or a mechanism no effect of the library models): right when
//    nothing is named and no ambiguity is flagged, else false_alarm;
//  - an ambiguity flagged: when every named effect is allowed (planted or in an also_right
//    set) and a planted effect is among the rivals: right if the scenario's covariates cannot
//    separate them (inseparable), else ambiguous (neither right nor wrong); otherwise
//    wrong_name;
//  - no ambiguity: right when the named set equals the planted set or an also_right set
//    (never in an inseparable scenario, where a single confident name is wrong_name: the
//    data cannot support it, whether or not it is the planted one); wrong_name when an effect
//    that is not allowed is named; otherwise missed (nothing, or only part of the planted
//    set, named).
// `ambiguity_flagged` is counted apart in every case.
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "calibration/diagnosis/selftest_truths.hpp"

namespace ricecal::calibration {

enum class SelftestOutcome { right, wrong_name, missed, false_alarm, ambiguous };

const char* outcome_name(SelftestOutcome o);

struct ScoredVerdict {
  SelftestOutcome outcome = SelftestOutcome::missed;
  std::vector<std::string> named, ambiguous_with;
  bool ambiguity_flagged = false;
  bool named_planted = false;  // the named set is the planted set (also when scored wrong_name)
};

ScoredVerdict score_verdict(const ScenarioTruth& truth, const std::vector<std::string>& named,
                            const std::vector<std::string>& ambiguous_with);
// The same from a diagnosis JSON (its verdict's missing_effects and ambiguous_with).
ScoredVerdict score_diagnosis(const ScenarioTruth& truth, const nlohmann::ordered_json& diagnosis);

// Counts over a scenario's trials.
struct ScenarioTally {
  int trials = 0, right = 0, wrong_name = 0, missed = 0, false_alarm = 0, ambiguous = 0;
  int ambiguity_flagged = 0, failed = 0;
  int right_within_noise = 0;  // right, and the final fit (fit_after) within the noise: the named law fits
  void add(const ScoredVerdict& s, bool failed_trial, bool within_noise_after = false);
};
nlohmann::ordered_json to_json(const ScenarioTally& t);

// The markdown table of a "ricecal-selftest-scenarios/1" result: one row per scenario.
std::string scenario_table_markdown(const nlohmann::ordered_json& result);

}  // namespace ricecal::calibration
