#pragma once
// The model at every measured condition of a study: each condition's covariates are applied
// to the simulator (a covariate with a "setting" at its pointer, the others under
// /covariates/NAME when the simulator has a covariates block), on top of the factors and any
// extra setting values (an effect's parameters), and every condition runs with the same seeds
// (common random numbers: a difference between two points sees the parameters, not the
// seed): kConditionSeeds of them where its test follows the seed, one where it is
// deterministic, the study's explicit replicates when given. Also the fit of factors (and effect parameters) to those conditions by
// Levenberg-Marquardt, which the least_squares stage, `compare` and `diagnose` share.
//
// Errors: measurements.condition.120 (a run at a condition failed: the simulator's message,
// the condition's file and JSON path), measurements.condition.121 (the run returned no
// number under the condition's response), study.stage.302 (a fit cannot go on).
#include <Eigen/Dense>
#include <cstdint>
#include <string>
#include <utility>
#include <vector>

#include "calibration/study/study_context.hpp"
#include "doe/levenberg_marquardt.hpp"

namespace ricecal::calibration {

// One measured condition of one measurements file.
struct Observation {
  std::size_t file = 0, condition = 0;  // Study::measurements[file].data.conditions[condition]
  std::size_t test = 0;
  std::string response, unit, label;  // label: the condition in words ("loading_speed_m_s = 0.001")
  double mean = 0, se = 0;            // measured mean and its standard error sd/√n
  int n = 1;                          // specimens (the sd is estimated from them when n > 1)
  std::string where;                  // "data.json:/conditions/3"
  // The model's own scatter here: the seeds a run of this condition takes (the first `seeds`
  // of condition_seeds; decide_condition_seeds), and the sd over them at the point the σ of
  // a fit or comparison comes from (with_model_scatter). σ² = SE² + seed_sd²/seeds, and the
  // Student t of z takes the Welch–Satterthwaite df of that sum (model_comparison.hpp).
  int seeds = 1;
  double seed_sd = 0;
};

// Every condition of every measurements file, in file order (seeds: the study's explicit
// "replicates", else 1 until decide_condition_seeds asks the simulator).
std::vector<Observation> study_observations(const Study& study);

// Setting values on top of the factors: {pointer, value} (an effect's parameters).
using SettingValues = std::vector<std::pair<std::string, double>>;

// The model at every observation for one point: mean over the seeds and their scatter.
struct ConditionValues {
  std::vector<double> mean, seed_sd;               // [observation]
  std::vector<std::vector<double>> values;         // [observation][seed]
  std::vector<std::vector<std::string>> warnings;  // [observation]: the runs' warnings (the first seed's)
};

// Seeds per measured condition of a test whose response follows its seed, when the study
// gives no "seeds": {"replicates": N}: enough for a first estimate of the model's scatter
// (its sd on 2 df) at three times the cost of a deterministic condition.
inline constexpr int kConditionSeeds = 3;

// The seeds a condition may run with: the study's base seed + 0 .. R − 1, R the study's
// explicit replicates, else kConditionSeeds. A condition runs the first Observation::seeds.
std::vector<std::uint64_t> condition_seeds(const Study& study);

// Sets each observation's seeds: the study's explicit "replicates" when given, else
// kConditionSeeds where the condition's test follows its seed at the condition's settings
// at `point` (+ `extra`: Simulator::seed_dependent), else 1. Decided once, where a
// comparison, fit or diagnosis starts; its refits keep it.
void decide_condition_seeds(const StudyContext& context, std::vector<Observation>& observations,
                            const std::vector<double>& point, const SettingValues& extra = {});

// The model at every observation for each (point, extra settings), all in one batch.
std::vector<ConditionValues> model_at_conditions(StudyContext& context, const std::vector<Observation>& observations,
                                                 const std::vector<std::vector<double>>& points,
                                                 const std::vector<SettingValues>& extra,
                                                 const std::vector<std::uint64_t>& seeds, const std::string& stage);

// The model (mean over the seeds) at new covariate values of measurements file `file`, one
// vector per condition in the file's covariate order: a design's candidate conditions.
// A condition the simulator refuses is measurements.condition.120.
std::vector<double> model_at_covariates(StudyContext& context, std::size_t file,
                                        const std::vector<std::vector<double>>& covariates,
                                        const std::vector<double>& point, const SettingValues& extra,
                                        const std::vector<std::uint64_t>& seeds, const std::string& stage);

// A parameter fitted besides the factors: a setting in its physical range (an effect's).
struct ExtraParameter {
  std::string name, pointer, unit;
  double low = 0, high = 1, start = 0;
};

struct ConditionFitSpec {
  std::vector<std::size_t> factors;   // study factors fitted (coded as the least_squares stage codes them)
  std::vector<double> base;           // every factor's value where it is not fitted (actual units)
  SettingValues fixed;                // extra settings held at these values
  std::vector<ExtraParameter> extra;  // fitted besides the factors
  std::vector<double> sigma;          // per observation: the σ residuals are divided by
  std::vector<bool> use;              // per observation: fitted (empty = all)
  std::vector<std::uint64_t> seeds;
  double box_half_ranges = 5;
  // Minimise the specimen-adjusted χ² (model_comparison.hpp: each z through its Student t
  // with n − 1 df to the normal quantile of the same tail probability), the statistic every
  // test of the diagnosis takes; then fit.residuals and fit.chi2 are the adjusted ones.
  bool specimen_adjusted = false;
  doe::LeastSquaresOptions options;
  std::string stage = "fit to the measurements";
};

struct ConditionFit {
  doe::LeastSquaresFit fit;          // in coded units (factors as the stage codes them; extras scaled to ±1)
  std::vector<double> point;         // every factor at the estimate (actual units)
  std::vector<double> extra_values;  // the extra parameters at the estimate
  std::vector<double> extra_se;      // their standard errors (physical units)
  std::vector<double> factor_se;     // fitted factors' standard errors (actual units, delta method)
  SettingValues settings;            // fixed + extra at the estimate: what model_at_conditions needs
};

// Fits by Levenberg-Marquardt, starting from `base` and each extra's start.
ConditionFit fit_to_conditions(StudyContext& context, const std::vector<Observation>& observations,
                               const ConditionFitSpec& spec);

}  // namespace ricecal::calibration
