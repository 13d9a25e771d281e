#include "calibration/diagnosis/selftest_scoring.hpp"

#include <algorithm>
#include <set>

namespace ricecal::calibration {

using Json = nlohmann::ordered_json;

const char* outcome_name(SelftestOutcome o) {
  switch (o) {
    case SelftestOutcome::right: return "right";
    case SelftestOutcome::wrong_name: return "wrong_name";
    case SelftestOutcome::missed: return "missed";
    case SelftestOutcome::false_alarm: return "false_alarm";
    case SelftestOutcome::ambiguous: return "ambiguous";
  }
  return "?";
}

ScoredVerdict score_verdict(const ScenarioTruth& truth, const std::vector<std::string>& named,
                            const std::vector<std::string>& ambiguous_with) {
  using Set = std::set<std::string>;
  ScoredVerdict s;
  s.named = named, s.ambiguous_with = ambiguous_with;
  s.ambiguity_flagged = !ambiguous_with.empty();
  const Set n(named.begin(), named.end()), a(ambiguous_with.begin(), ambiguous_with.end());
  const Set planted(truth.planted.begin(), truth.planted.end());
  Set allowed = planted;
  for (const auto& r : truth.also_right) allowed.insert(r.begin(), r.end());
  s.named_planted = n == planted;
  if (planted.empty()) {
    s.outcome = n.empty() && a.empty() ? SelftestOutcome::right : SelftestOutcome::false_alarm;
    return s;
  }
  const bool named_allowed = std::includes(allowed.begin(), allowed.end(), n.begin(), n.end());
  if (s.ambiguity_flagged) {
    const bool planted_rival =
        std::any_of(a.begin(), a.end(), [&](const std::string& e) { return planted.count(e) > 0; });
    s.outcome = !(named_allowed && planted_rival) ? SelftestOutcome::wrong_name
                : truth.inseparable               ? SelftestOutcome::right
                                                  : SelftestOutcome::ambiguous;
    return s;
  }
  bool accepted = !truth.inseparable && n == planted;
  for (const auto& r : truth.also_right) accepted |= !truth.inseparable && n == Set(r.begin(), r.end());
  if (accepted)
    s.outcome = SelftestOutcome::right;
  else if (!named_allowed || (truth.inseparable && !n.empty()))
    s.outcome = SelftestOutcome::wrong_name;
  else
    s.outcome = SelftestOutcome::missed;
  return s;
}

ScoredVerdict score_diagnosis(const ScenarioTruth& truth, const Json& d) {
  std::vector<std::string> named, rivals;
  if (d.contains("verdict")) {
    const Json& v = d["verdict"];
    if (v.contains("missing_effects") && v["missing_effects"].is_array())
      for (const auto& k : v["missing_effects"]) named.push_back(k["effect"].get<std::string>());
    if (v.contains("ambiguous_with") && v["ambiguous_with"].is_array())
      for (const auto& e : v["ambiguous_with"]) rivals.push_back(e.get<std::string>());
  }
  return score_verdict(truth, named, rivals);
}

void ScenarioTally::add(const ScoredVerdict& s, bool failed_trial, bool within_noise_after) {
  ++trials;
  right_within_noise += s.outcome == SelftestOutcome::right && within_noise_after ? 1 : 0;
  failed += failed_trial ? 1 : 0;
  ambiguity_flagged += s.ambiguity_flagged ? 1 : 0;
  switch (s.outcome) {
    case SelftestOutcome::right: ++right; break;
    case SelftestOutcome::wrong_name: ++wrong_name; break;
    case SelftestOutcome::missed: ++missed; break;
    case SelftestOutcome::false_alarm: ++false_alarm; break;
    case SelftestOutcome::ambiguous: ++ambiguous; break;
  }
}

Json to_json(const ScenarioTally& t) {
  return {{"trials", t.trials},
          {"right", t.right},
          {"wrong_name", t.wrong_name},
          {"missed", t.missed},
          {"false_alarm", t.false_alarm},
          {"ambiguous", t.ambiguous},
          {"ambiguity_flagged", t.ambiguity_flagged},
          {"failed", t.failed},
          {"right_within_noise", t.right_within_noise}};
}

std::string scenario_table_markdown(const Json& r) {
  std::string out = "Scenario self-test of `ricecal diagnose` on " + r.value("test", std::string("?")) + " (seed " +
                    std::to_string(r.value("seed", 0)) + ", " + std::to_string(r.value("trials_per_scenario", 0)) +
                    " trials per scenario)\n\n";
  out +=
      "| scenario | trials | right | wrong name | missed | false alarm | ambiguous (not right) | ambiguity flagged | "
      "failed | right, within noise after | named (times) |\n";
  out += "|---|---|---|---|---|---|---|---|---|---|---|\n";
  for (const auto& s : r["scenarios"]) {
    const Json& c = s["counts"];
    std::string named;
    for (auto it = s["named_counts"].begin(); it != s["named_counts"].end(); ++it)
      named += (named.empty() ? "" : ", ") + it.key() + " " + std::to_string(it->get<int>());
    out += "| " + s["scenario"].get<std::string>();
    for (const char* k : {"trials", "right", "wrong_name", "missed", "false_alarm", "ambiguous", "ambiguity_flagged",
                          "failed", "right_within_noise"})
      out += " | " + std::to_string(c[k].get<int>());
    out += " | " + (named.empty() ? std::string("–") : named) + " |\n";
  }
  out +=
      "\nright: the named set equals the planted one (or, where the covariates cannot separate the candidates, "
      "the ambiguity is flagged with a planted effect among the rivals); ambiguity flagged counts every trial "
      "whose verdict has ambiguous_with, whatever its outcome; right, within noise after: right and the final "
      "model (fit_after) within the noise (chi2 p >= alpha).\n";
  return out;
}

}  // namespace ricecal::calibration
