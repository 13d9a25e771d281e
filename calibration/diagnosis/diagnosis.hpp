#pragma once
// Which physical effects the calibrated model lacks (DESIGN.md §5; formulas in
// ../shared/reference/discrepancy_anchors.md §1.4-1.6, §4.2). One statistic throughout: the
// specimen-adjusted χ² (each z mapped through its Student t with n − 1 df, or the
// Welch–Satterthwaite df when the model scatters, to the normal quantile, model_comparison.hpp) is what every fit minimises and what the χ² tests, the
// score tests, the likelihood ratios, AIC/AICc/BIC and the ambiguity rule take; one α.
//  1. the calibrated factors refitted to every measured condition (the base fit: χ², its p);
//  2. forward selection over the effects (effect_candidates.hpp, effect_refit.hpp): in each
//     round, every candidate not yet kept gets a score test on the current model's residuals
//     (one-sided, χ̄², for parameters absent at an end of their range), Holm-adjusted; the
//     strongest (at most max_refits) are refitted jointly with the factors and the effects
//     kept so far; the best significant one (likelihood ratio p < α, ΔBIC < −2, a better
//     cross-validated prediction when cross-validation is on; lowest BIC) is kept; the
//     rounds stop when the fit is within the noise (χ² p ≥ α), nothing more is significant,
//     or two candidates cannot be told apart; then each kept effect is checked backward
//     (the model without it must fit significantly worse, else it is dropped);
//     The model's own scatter enters too (scatter_evidence.hpp, effect_refit.hpp): each
//     refit's log-variance χ² of the specimens' sd against the model's seed sd, before and
//     after, is added to its ΔBIC (joint_delta_bic ranks the refits and decides a tie), and
//     a refit that makes the scatter significantly worse is not kept (verdict.scatter_vetoed);
//  3. honest ambiguity: a significant rival that Vuong's non-nested test (doe/non_nested.hpp)
//     cannot tell from the best (p ≥ α) with |ΔBIC| < 2: `ambiguous_with` lists them all and
//     no one is named; `discriminating_conditions` proposes up to K new conditions that
//     separate their fitted models most (discriminating_conditions.hpp);
//  4. the verdict: `missing_effects` (ordered, each with its parameters and intervals from the
//     final joint fit, the χ² after adding it and the tests that kept it), `missing_effect`
//     (the first of them), `explains_misfit` (the final fit is within the noise),
//     `next_effect` (kept effects that explain part of the misfit while nothing else is
//     significant yet: add them, then diagnose again), `ambiguous_with`, and the covariate
//     the residuals follow, if any.
// The omnibus χ² test alone would miss a weak effect that the score test, aimed at that
// effect's pattern across the conditions, finds; an effect confounded with the factors
// (ρ² > confounded_rho2) cannot overrule a passing χ² test.
// The JSON is "ricecal-diagnosis/1".
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "calibration/diagnosis/condition_runs.hpp"

namespace ricecal::calibration {

inline constexpr const char* kDiagnosisFormat = "ricecal-diagnosis/1";

struct DiagnoseOptions {
  double alpha = 0.05;  // level of every test (score Holm p, LR, the χ² "within the noise" before and after, Vuong)
  int max_refits = 3;   // candidates refitted at most in each round of the forward selection
  int max_effects = 4;  // rounds of the forward selection: effects added at most
  int discriminating_conditions = 3;  // K: new conditions proposed to settle an ambiguity (0: none)
  // Leave-one-condition-out refits (expensive on DEM); on, an effect is kept only if it
  // predicts held-out conditions better than the model without it (cv_error_ratio < 1).
  bool cross_validation = true;
  double step_fraction = 0.01;   // sensitivity step, as a fraction of a parameter's range
  // Finite-difference step of the fits (doe::LeastSquaresOptions::relative_step, a fraction of
  // each coded box: ±5 half ranges for a factor, the physical range for an effect parameter).
  // A DEM response is smooth only above a scale of its own (the phase of the sample's
  // oscillation at the peak moves with every stiffness): there both steps must be larger.
  double relative_step = 1e-3;
  bool stop_below_step = false;  // a fit ends when its next step is shorter than relative_step
  double confounded_rho2 = 0.9;  // above: the effect is confounded with the factors
  int max_iterations = 30;       // Levenberg-Marquardt iterations per fit
};

// `factors`: the calibrated factors; `start`: every factor's calibrated value.
// Throws study.stage.302 when there are not more conditions than calibrated factors.
nlohmann::ordered_json diagnose_conditions(StudyContext& context, const std::vector<Observation>& observations,
                                           const std::vector<std::size_t>& factors, const std::vector<double>& start,
                                           const DiagnoseOptions& options);

// The diagnosis in words (markdown).
std::string diagnosis_text(const nlohmann::ordered_json& diagnosis);

}  // namespace ricecal::calibration
