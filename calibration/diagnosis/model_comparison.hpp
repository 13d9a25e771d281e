#pragma once
// The calibrated model against the measurements, condition by condition: measured ± SE,
// model ± seed scatter, the residual, z = (measured − model)/σ with σ² = SE² + (seed sd)²/seeds,
// and a verdict in words ("model 6 % too stiff at the lowest loading_speed_m_s"); overall
// χ²/dof with its p; the lack-of-fit F test where the conditions have replicates; the
// residuals' weighted trend against each covariate (log10 when it spans a decade or more),
// Holm-adjusted over the covariates (doe/model_selection.hpp). Pure: the model values are
// computed by the caller (condition_runs.hpp). The JSON is "ricecal-comparison/1".
#include <filesystem>
#include <nlohmann/json.hpp>
#include <optional>
#include <string>
#include <vector>

#include "calibration/diagnosis/condition_runs.hpp"
#include "calibration/diagnosis/scatter_evidence.hpp"
#include "doe/model_selection.hpp"

namespace ricecal::calibration {

inline constexpr const char* kComparisonFormat = "ricecal-comparison/1";

struct ComparedCondition {
  Observation observation;
  std::vector<std::pair<std::string, double>> covariates;  // name, value
  double model = 0, seed_sd = 0;
  double residual = 0;  // measured − model
  double sigma = 0;     // √(SE² + seed_sd²/seeds)
  double z = 0;
  double dof = 0;       // the Student t's df of z (specimen_dof; 0: n = 1, z taken as normal)
  double relative_pct = 0;  // (model − measured)/|measured| · 100
  std::string verdict;
  std::vector<std::string> warnings;
};

struct CovariateTrend {
  std::string name, unit;
  bool log10 = false;  // the trend is against log10 of the covariate
  doe::TrendTest trend;
  double p_holm = 1;
  std::string words;
};

struct Comparison {
  std::vector<ComparedCondition> conditions;
  int fitted_parameters = 0;  // parameters fitted to these conditions (they reduce the χ² dof)
  doe::GoodnessOfFit fit;     // on the specimen-adjusted χ² (fit.chi2); chi2_raw = Σ z²
  double chi2_raw = 0;
  doe::LackOfFitTest lack_of_fit;
  ScatterComparison scatter;  // the model's seed scatter against the specimens' (scatter_evidence.hpp)
  std::vector<CovariateTrend> trends;
  std::string words;  // the summary in one sentence
};

// σ of each observation from the model's seed scatter at `values` (seeds = number of seeds).
std::vector<double> observation_sigma(const std::vector<Observation>& observations, const ConditionValues& values);

// The observations with the model's scatter at `values` attached (Observation::seed_sd and
// seeds): what σ and the degrees of freedom of every z then take.
std::vector<Observation> with_model_scatter(std::vector<Observation> observations, const ConditionValues& values);

// The df of the Student t of z = residual/σ, σ² = SE² + s²/m: n − 1 without seed scatter;
// with it the Welch–Satterthwaite df of the sum, (SE² + s²/m)² / (SE⁴/(n − 1) + (s²/m)²/(m − 1))
// (doe/variance_ratio.hpp). 0 for n = 1 (a given instrument sd: z is taken as normal).
double specimen_dof(const Observation& observation);

// χ² of standardized residuals whose SE was estimated from n_i specimens: each z_i is a
// Student t with n_i − 1 df (with seed scatter in σ: the Welch–Satterthwaite df, specimen_dof) (heavier tailed than a normal: for n = 5 its variance is 2), so
// it is mapped to the normal with the same tail probability, z*_i = Φ⁻¹(F_t(z_i; n_i − 1)),
// before squaring; then Σ z*² follows χ² under the model (Fisher's probability integral
// transform). z_i of an n_i = 1 condition (a given instrument sd) is used as it is.
// Each z mapped through its Student t (n − 1 df) to the normal quantile of the same tail
// probability: what the χ² and the score tests take when a condition's SE comes from n specimens.
Eigen::VectorXd specimen_adjusted_z(const Eigen::VectorXd& z, const std::vector<Observation>& observations,
                                    const std::vector<bool>& use = {});
double specimen_adjusted_chi2(const Eigen::VectorXd& z, const std::vector<Observation>& observations,
                              const std::vector<bool>& use = {});
// The raw z back from an adjusted z* (the inverse map: z = F_t⁻¹(Φ(z*); n − 1)).
Eigen::VectorXd specimen_unadjusted_z(const Eigen::VectorXd& z_adjusted, const std::vector<Observation>& observations,
                                      const std::vector<bool>& use = {});
// dz*/dz at the raw z whose adjusted value is z*: f_t(z; n − 1)/φ(z*) (1 for n = 1). A
// sensitivity of the adjusted residuals is the raw one times this slope (chain rule).
Eigen::VectorXd specimen_adjusted_slope(const Eigen::VectorXd& z_adjusted, const std::vector<Observation>& observations,
                                        const std::vector<bool>& use = {});

Comparison compare_conditions(const Study& study, const std::vector<Observation>& observations,
                              const ConditionValues& values, int fitted_parameters);

nlohmann::ordered_json comparison_json(const Comparison& comparison);

// The table and the tests in words (markdown); `before` adds a before/after column.
std::string comparison_text(const Comparison& comparison, const nlohmann::ordered_json* before = nullptr);

// Model and measurement against each covariate (and the residual z), with the model of
// `before` when given: data, gnuplot script and PNG per covariate in `folder`. Returns the
// file names of the scripts; `note` says why images are missing.
std::vector<std::string> write_comparison_plots(const Comparison& comparison, const nlohmann::ordered_json* before,
                                                const std::filesystem::path& folder, bool draw, std::string& note);

}  // namespace ricecal::calibration
