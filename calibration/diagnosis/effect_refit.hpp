#pragma once
// A candidate effect refitted on top of a fitted model (diagnosis.hpp step 3), and the tests
// that decide whether it is kept, all on the specimen-adjusted χ² the fits minimise:
//  - forward selection inside the effect: the parameter predicting the largest χ² drop within
//    its physical range first, each other one kept on a significant 1-parameter likelihood
//    ratio (½χ²_0 + ½χ²_1 for a parameter absent at an end of its range);
//  - the likelihood ratio against the model (χ² drop, χ̄² mixture over the added parameters:
//    doe/chi_bar_squared.hpp), ΔAIC, ΔAICc, ΔBIC on the same χ², the χ² test of the refit
//    with the same α as every other test;
//  - each parameter with its 95 % interval: v ± t_{0.975, dof}·se·s, s = √(χ²/dof) when the
//    refit's χ²/dof exceeds 1 (the conditions scatter more than their SEs say: the
//    interval widens by the Birge ratio), else s = 1 (the SEs are the measurement's own);
//  - the scatter evidence (scatter_evidence.hpp): the log-variance χ² of the specimens' sd
//    against the model's seed sd before and after the refit, on the same conditions; where it
//    applies it is added to ΔBIC (joint_delta_bic, by which the diagnosis ranks), and a refit
//    whose scatter χ² grows beyond χ²_{1−α}(1) is not kept however well it fits the means;
//  - leave-one-condition-out cross-validation of the refit and of the model, every fold
//    started where the full fit started (not at the full-data optimum, which has seen the
//    held-out condition); the refit is kept only if it predicts held-out conditions better
//    (cv_error_ratio < 1).
#include <nlohmann/json.hpp>
#include <optional>
#include <string>

#include "calibration/diagnosis/effect_candidates.hpp"
#include "calibration/diagnosis/scatter_evidence.hpp"
#include "doe/model_selection.hpp"

namespace ricecal::calibration {

struct RefitOptions {
  double alpha = 0.05;           // level of every test
  bool cross_validation = true;  // the CV ratio enters the decision
};

struct Refit {
  bool ok = false;               // false: the refit failed (error in json["refit_error"])
  ModelFit model;                // the model with the candidate's parameters added
  int added = 0, added_on_boundary = 0;
  double lr_statistic = 0;
  std::optional<double> lr_p, p_after, cv_ratio;
  double delta_bic = 0;
  ScatterChange scatter;           // the scatter χ² before and after (scatter.applies: where both are estimated)
  double joint_delta_bic = 0;      // ΔBIC + the scatter χ²'s change where it applies: what ranks the refits
  bool means_significant = false;  // the means' tests alone (LR, ΔBIC, CV) would keep it
  bool significant = false, within_noise = false;
  nlohmann::ordered_json json;   // everything above, with the parameters and their intervals
};

// The model's own cross-validation (cached by the caller: every refit of a round compares
// with it): each fold starts at the diagnosis's start (the calibrated factors, every effect
// parameter at "absent"), as the base fit did.
doe::CrossValidation cross_validate(StudyContext& context, const std::vector<Observation>& observations,
                                    const ModelFit& model);

// `model_cv`: the model's cross-validation, when options.cross_validation.
Refit refit_candidate(StudyContext& context, const std::vector<Observation>& observations, const ModelFit& model,
                      const Candidate& candidate, const RefitOptions& options,
                      const std::optional<doe::CrossValidation>& model_cv);

// The parameters of a fitted model (its extras from index `first`) with their intervals.
nlohmann::ordered_json parameter_json(const ModelFit& model, std::size_t first, std::size_t count, int n);

// The rule of the intervals of a fit with `dof` degrees of freedom and specimen-adjusted χ².
nlohmann::ordered_json interval_rule(double chi2, int dof);

}  // namespace ricecal::calibration
