#pragma once
// Which physical effect the calibrated model lacks (DESIGN.md §5; formulas in
// ../shared/reference/discrepancy_anchors.md §1.4-1.6, §4.2):
//  1. the calibrated factors refitted to every measured condition (the base fit: χ², its p);
//  2. for every candidate effect of the simulator's catalog that the study has not switched on,
//     the sensitivity g of every condition to each of its parameters at "absent" (forward
//     differences, common seeds), parameters that change nothing dropped, the score
//     (Lagrange-multiplier) test of the base fit's residuals against g after projecting out
//     the factors' sensitivities J (doe/score_test.hpp), Holm-adjusted over the candidates, the
//     predicted χ² drop and the confounding ρ² with the factors, with a condition to add when
//     ρ² is high;
//  3. the strongest candidates (Holm p < alpha, largest LM first) refitted with their
//     parameters free beside the factors (forward selection: the parameter predicting the
//     largest χ² drop within its range first, each other one kept on a significant
//     likelihood ratio; the refit's stop reason says which trial steps the simulator
//     refused): the actual χ² drop, its likelihood-ratio p, ΔAICc,
//     ΔBIC in Kass-Raftery words, the leave-one-condition-out cross-validation error against
//     the base model's, and each parameter with its 95 % interval;
//  4. the verdict: the effect that explains the misfit (its refit has a significant likelihood-
//     ratio p, ΔBIC < −2, and a χ² within the noise, p ≥ explained_p), or none — when the
//     base fit is within the noise and no candidate's targeted tests find an effect (or only
//     one confounded with the factors, ρ² > confounded_rho2), or when no candidate brings the
//     fit within the noise; then the covariate the residuals follow, if any.
// The χ², score and likelihood-ratio tests take the specimen-adjusted residuals (each z mapped
// through its Student t with n − 1 df): a condition's SE from 5-10 specimens has heavier tails
// than a known σ. The omnibus χ² test alone would miss a weak effect that the score test,
// aimed at that effect's pattern across the conditions, finds.
// The JSON is "ricecal-diagnosis/1".
#include <nlohmann/json.hpp>
#include <string>
#include <vector>

#include "calibration/diagnosis/condition_runs.hpp"

namespace ricecal::calibration {

inline constexpr const char* kDiagnosisFormat = "ricecal-diagnosis/1";

struct DiagnoseOptions {
  double alpha = 0.05;           // level of every test (score Holm p, LR, the fits' χ² p)
  int max_refits = 3;            // candidates refitted at most
  bool cross_validation = true;  // leave-one-condition-out refits (expensive on DEM)
  double step_fraction = 0.01;   // sensitivity step, as a fraction of a parameter's range
  // Finite-difference step of the fits (doe::LeastSquaresOptions::relative_step, a fraction of
  // each coded box: ±5 half ranges for a factor, the physical range for an effect parameter).
  // A DEM response is smooth only above a scale of its own (the phase of the sample's
  // oscillation at the peak moves with every stiffness): there both steps must be larger.
  double relative_step = 1e-3;
  bool stop_below_step = false;  // a fit ends when its next step is shorter than relative_step
  double confounded_rho2 = 0.9;  // above: the effect is confounded with the factors
  int max_iterations = 30;       // Levenberg-Marquardt iterations per fit
  // A refit "explains the misfit" when its χ² has p ≥ this. Below alpha on purpose: the SE of
  // a condition comes from 5-10 specimens, so χ² of a correct model has a heavier tail than
  // χ²_dof and an exact effect would fail a 5 % test more often than 5 % of the time.
  double explained_p = 0.01;
};

// `factors`: the calibrated factors; `start`: every factor's calibrated value.
// Throws study.stage.302 when there are not more conditions than calibrated factors.
nlohmann::ordered_json diagnose_conditions(StudyContext& context, const std::vector<Observation>& observations,
                                           const std::vector<std::size_t>& factors, const std::vector<double>& start,
                                           const DiagnoseOptions& options);

// The diagnosis in words (markdown).
std::string diagnosis_text(const nlohmann::ordered_json& diagnosis);

}  // namespace ricecal::calibration
