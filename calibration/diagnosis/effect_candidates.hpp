#pragma once
// The candidate effects of a diagnosis and their score tests at a fitted model (diagnosis.hpp
// steps 2 and, in each round of the forward selection, again on the new residuals):
//  - every effect of the simulators' catalogs that the study has not switched on nor drives
//    with a factor, with its parameters (range, "absent" value, whether "absent" is an end of
//    the range: a scatter of 0, a friction of 0, a yield fraction of 1);
//  - at a fitted model (the factors plus the effects kept so far), the sensitivity of every
//    condition to each parameter at "absent" (forward differences into the range, common
//    seeds), taken through the slope of the specimen adjustment (the fits minimise the
//    adjusted χ², so its residuals' sensitivity is the raw one times dz*/dz), parameters that
//    change nothing or nothing new dropped;
//  - the score test of the model's residuals against them after projecting out the model's
//    own sensitivities (doe/score_test.hpp), one-sided for a parameter absent at an end of its
//    range: a column whose one-step estimate points out of the range is dropped (the
//    constrained score is 0 there) and the p-value is the χ̄² mixture (doe/chi_bar_squared.hpp,
//    Self & Liang 1987); Holm-adjusted over the candidates of the round.
#include <Eigen/Dense>
#include <string>
#include <vector>

#include "calibration/diagnosis/condition_runs.hpp"
#include "doe/score_test.hpp"

namespace ricecal::calibration {

// The factors plus the effects kept so far, fitted to every condition.
struct ModelFit {
  ConditionFitSpec spec;              // what produced it (extra: the kept effects' parameters)
  ConditionFit fit;                   // fit.fit.chi2 and residuals are specimen-adjusted
  std::vector<std::string> effects;   // the kept effects, in the order added
  std::vector<std::size_t> effect_of; // per extra parameter: its index in `effects`
  std::vector<bool> boundary;         // per extra parameter: "absent" is an end of its range
  std::vector<double> absent;         // per extra parameter: its "absent" value
  std::vector<double> start;          // every factor where the diagnosis started (the calibrated point)
  int parameters() const { return static_cast<int>(spec.factors.size() + spec.extra.size()); }
  double chi2() const { return fit.fit.chi2; }
};

struct Candidate {
  std::string name, description;
  std::vector<ExtraParameter> params;
  std::vector<int> boundary;          // per parameter: +1 absent at low, −1 at high, 0 inside
  std::vector<std::string> reads;     // the covariates it reads (catalog: pointers or names)
  // At the model of the round:
  std::vector<std::size_t> kept;      // parameters that change the responses, independent of each other
  Eigen::MatrixXd g;                  // their sensitivities (n × kept), in the adjusted whitening
  Eigen::MatrixXd J;                  // the model's own parameters' sensitivities (n × parameters), likewise
  std::vector<std::size_t> tested;    // the columns of g the (one-sided) score test took
  doe::ScoreTest score;
  std::string reason;                 // why not testable
  double rho2 = 0, p = 1, p_holm = 1; // p: one-sided where a tested parameter is on its boundary
  bool testable = false;
};

// Every effect of the catalogs of the observations' tests not switched on nor driven by a factor.
std::vector<Candidate> list_candidates(StudyContext& context, const std::vector<Observation>& observations);

// The covariates `candidate` reads (not settings) that no measurements file declares; such a
// candidate is not testable here (score_candidates runs nothing for it).
std::vector<std::string> missing_covariates(const Study& study, const Candidate& candidate);

// The step of a fitted factor's sensitivity in the score tests, in its actual units (up; the
// caller turns it at a limit): 1e-3 of its range, or, when the fit's finite-difference step
// was given (`spec.options.stop_below_step`: a DEM test, whose response moves in steps below
// it, e.g. one grain in 68), the fit's own step, so the factor's column is not a ripple.
double factor_sensitivity_step(const StudyFactor& factor, double at, const ConditionFitSpec& spec);

// The score tests of `candidates` at `model` (all their sensitivities in one batch), Holm-adjusted.
void score_candidates(StudyContext& context, const std::vector<Observation>& observations, const ModelFit& model,
                      std::vector<Candidate>& candidates, double step_fraction);

// The measurement covariates an effect reads (by setting pointer or by name).
std::vector<std::string> read_covariates(const Study& study, const Candidate& candidate);

}  // namespace ricecal::calibration
