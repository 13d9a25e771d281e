#pragma once
// The model's own scatter (its sd over the seeds of a condition) against the specimens'
// (their sd over the n specimens), condition by condition.
//  - compare: per condition the F test of the specimens' variance against the model's seed
//    variance, F = sd_spec²/s_seed² on n − 1 and m − 1 df, two-sided (doe/variance_ratio.hpp),
//    Holm-adjusted over the conditions tested, and an overall statement. It applies where
//    both scatters are estimated: n ≥ 2 specimens, m ≥ 2 seeds and a model that scatters
//    there (s_seed > 0); a deterministic test (one seed per condition) is "not applicable".
//    The specimens' sd holds their measurement error besides their natural variation, so a
//    model scattering less is expected to some degree; one scattering more is not.
//  - diagnose: the scatter as evidence for an effect that changes it (bond_strength_scatter):
//    per condition the log-variance residual r_i of sd_spec² (n − 1 df) against s_seed² (m − 1
//    df), (ln sd_spec² − ln s_seed²)/√(2/(n−1) + 2/(m−1)) for many df, with the exact log-χ²
//    mean and variance at few (doe/variance_ratio.hpp: 3 seeds have 2 df), ≈ N(0, 1) when the
//    model scatters as the specimens do; Σ r_i² is ≈ χ² with one
//    df per condition (the sample mean and sample variance of normal specimens are
//    independent, so this adds to the means' χ² as a log-likelihood of its own). Before and
//    after a candidate's refit it is taken on the same conditions (diagnosis README: the rule
//    that takes it into the decision).
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "calibration/diagnosis/condition_runs.hpp"
#include "doe/variance_ratio.hpp"

namespace ricecal::calibration {

// One condition's scatter comparison.
struct ScatterTest {
  bool applies = false;
  std::string reason;  // why not, when !applies
  double specimen_sd = 0, seed_sd = 0;
  int specimens = 1, seeds = 1;
  doe::VarianceRatioTest f;  // sd_spec²/s_seed² on (n − 1, m − 1)
  double p_holm = 1;
  std::string words;
};

struct ScatterComparison {
  std::vector<ScatterTest> conditions;  // per observation
  double alpha = 0.05;
  int tested = 0, differ = 0;  // conditions tested; of them, Holm p < alpha
  std::string words;           // the overall statement
};

// The measured sd of an observation (SE·√n).
double specimen_sd(const Observation& observation);

// The F tests at the model `values` (their seed sd and seed count per observation).
ScatterComparison compare_scatter(const std::vector<Observation>& observations, const ConditionValues& values,
                                  double alpha = 0.05);
nlohmann::ordered_json scatter_json(const ScatterComparison& scatter);
std::string scatter_text(const ScatterComparison& scatter);  // markdown lines

// Σ r_i² over the conditions where both scatters are estimated in `before` and in `after`.
struct ScatterChange {
  bool applies = false;
  std::string reason;  // why not, when !applies
  int dof = 0;         // conditions in the sum
  double chi2_before = 0, chi2_after = 0;
  double p_before = 1, p_after = 1;
  double change = 0;   // chi2_after − chi2_before (< 0: the scatter agrees better)
  bool worse = false;  // change > χ²_{1−α}(1): the refit scatters significantly less like the specimens
  std::vector<double> residuals_before, residuals_after;  // r_i on the summed conditions
};

ScatterChange scatter_change(const std::vector<Observation>& observations, const ConditionValues& before,
                             const ConditionValues& after, double alpha = 0.05);

// The "seeds" record of a comparison or diagnosis: {"per_condition": m (or null when the
// conditions differ), "min", "max", "words": "3 seeds per condition"}.
nlohmann::ordered_json seeds_json(const std::vector<Observation>& observations);

}  // namespace ricecal::calibration
