// Least squares: the factors fitted directly to the measured values, without a
// response surface: minimise χ² = Σ ((measured − simulated)/σ)² over the factors
// (σ = se = sd/√n of each measurement; for measured conditions with the model's seed
// scatter added, fit_measurements) by bounded Levenberg-Marquardt with finite-
// difference sensitivities (doe/levenberg_marquardt.hpp); every Jacobian's runs go
// to the runner as one batch and all runs share their seeds (common random numbers,
// so a difference quotient sees the parameter, not the seed). The parameters'
// standard errors come from (JᵀJ)⁻¹ at the estimate. Parameters are coded as in
// the screening (log10 for log factors); the search box is ±box_half_ranges around
// the screening centre, cut at the physical limits.
#include <algorithm>
#include <cmath>

#include "calibration/analysis/atomic_write.hpp"
#include "calibration/analysis/printed_value.hpp"
#include "calibration/diagnosis/condition_runs.hpp"
#include "calibration/diagnosis/model_comparison.hpp"
#include "calibration/error.hpp"
#include "calibration/study/design_runs.hpp"
#include "calibration/study/detail/refused_trials.hpp"
#include "calibration/study/identifiability_record.hpp"
#include "calibration/study/stages.hpp"
#include "doe/error.hpp"
#include "doe/levenberg_marquardt.hpp"

namespace ricecal::calibration {

using Json = nlohmann::ordered_json;

namespace {

// A factor the responses do not follow at the fit's finite-difference step has a zero column
// in the Jacobian: (JᵀJ)⁻¹ has no finite entry for it.
constexpr const char* kNoStandardError =
    "the responses do not determine this factor at the estimate (its column of the Jacobian is 0, or it acts only "
    "through a combination with other factors: see identifiability), so its standard error is undefined";

// The fit's own diagnosis beside its parameters: the decrease it stopped at, the factors whose
// sensitivity vanished, those pinned at a limit by measurements beyond their reach, and what
// the responses determine (study_result.cpp lifts it to the result's "identifiability").
void put_fit_diagnosis(Json& rec, const doe::LeastSquaresFit& fit, const Study& s,
                       const std::vector<std::size_t>& factors, const std::vector<doe::Coding>& coding,
                       const std::vector<double>& point) {
  rec["predicted_chi2_decrease"] = fit.predicted_chi2_decrease;
  rec["rank"] = fit.rank;
  Json vanished = Json::array(), pinned = Json::array();
  for (std::size_t j = 0; j < factors.size() && j < fit.vanished.size(); ++j) {
    if (fit.vanished[j]) vanished.push_back(s.factors[factors[j]].name);
    if (fit.pinned[j]) pinned.push_back(s.factors[factors[j]].name);
  }
  rec["sensitivity_vanished"] = vanished;
  rec["beyond_reach"] = pinned;
  // The extra (non-factor) columns of a diagnosis fit are not study factors: only the factors'.
  const Eigen::MatrixXd j = fit.jacobian.leftCols(static_cast<Eigen::Index>(factors.size()));
  rec["identifiability"] = least_squares_identifiability(s, j, factors, coding, point);
}

// rec["correlation"]: the estimates' correlation matrix, null (with the reason) where a
// standard error is undefined.
void put_correlations(Json& rec, const Eigen::MatrixXd& cov) {
  Json corr = Json::array();
  bool undefined = false;
  for (Eigen::Index a = 0; a < cov.rows(); ++a) {
    Json row = Json::array();
    for (Eigen::Index b = 0; b < cov.cols(); ++b) {
      const double d = std::sqrt(cov(a, a) * cov(b, b));
      const double c = d > 0 ? cov(a, b) / d : 0.0;
      undefined = undefined || !std::isfinite(c);
      row.push_back(std::isfinite(c) ? Json(c) : Json(nullptr));
    }
    corr.push_back(row);
  }
  rec["correlation"] = corr;
  if (undefined) rec["undefined"]["correlation"] = kNoStandardError;
}

// "data": "measurements": the factors fitted to every condition of the study's measurements
// files, each residual divided by the σ `compare` takes, σ² = SE² + seed sd²/seeds (the
// model's scatter from the start point's runs: a seed-dependent test runs kConditionSeeds
// seeds per condition unless the study gives "seeds"), so a fit and its comparison judge alike.
void fit_measurements(const StageSpec& spec, StudyContext& ctx, StudyState& state,
                      const std::vector<std::size_t>& factors, const std::vector<double>& base) {
  const auto& o = std::get<LeastSquaresOptions>(spec.options);
  const Study& s = ctx.study();
  std::vector<Observation> obs = study_observations(s);
  decide_condition_seeds(ctx, obs, base);
  ConditionFitSpec fs;
  fs.factors = factors;
  fs.base = base;
  fs.seeds = o.seed ? std::vector<std::uint64_t>{o.seed} : condition_seeds(s);
  const auto at_start = model_at_conditions(ctx, obs, {base}, {}, fs.seeds, "least squares: start");
  obs = with_model_scatter(obs, at_start[0]);
  fs.sigma = observation_sigma(obs, at_start[0]);
  fs.box_half_ranges = o.box_half_ranges;
  fs.options.relative_step = o.relative_step;
  fs.options.max_iterations = o.max_iterations;
  fs.options.tolerance = o.tolerance;
  fs.options.central_differences = o.central_differences;
  fs.options.stop_below_step = o.stop_below_step;
  fs.stage = "least squares";
  const auto t0 = std::chrono::steady_clock::now();
  const double runner_before = ctx.timing().runner;
  ConditionFit cf;
  try {
    cf = fit_to_conditions(ctx, obs, fs);
  } catch (const Error& e) {
    if (e.id() != "study.stage.302") throw;
    throw Error("study.stage.302", spec.pointer, e.message());
  }
  ctx.timing().statistics += seconds_since(t0) - (ctx.timing().runner - runner_before);
  PointOutcome p;
  p.from = "least_squares";
  p.point = cf.point;
  Json params = Json::array();
  for (std::size_t j = 0; j < factors.size(); ++j) {
    const StudyFactor& f = s.factors[factors[j]];
    Json j2 = {{"factor", f.name}, {"value", p.point[factors[j]]}, {"unit", f.unit}};
    put_statistic(j2, "std_error", cf.factor_se[j], kNoStandardError);
    j2["coded"] = cf.fit.estimate(static_cast<Eigen::Index>(j));
    put_statistic(j2, "coded_std_error", cf.fit.standard_errors(static_cast<Eigen::Index>(j)), kNoStandardError);
    j2["at_bound"] = static_cast<bool>(cf.fit.at_bound[j]);
    if (f.article) j2["article"] = *f.article;
    params.push_back(j2);
  }
  Json residuals = Json::array();
  for (std::size_t i = 0; i < obs.size(); ++i) {
    const double res = cf.fit.residuals(static_cast<Eigen::Index>(i));
    residuals.push_back({{"condition", obs[i].label},
                         {"response", obs[i].response},
                         {"measured", obs[i].mean},
                         {"se", obs[i].se},
                         {"seed_sd", obs[i].seed_sd},
                         {"seeds", obs[i].seeds},
                         {"sigma", fs.sigma[i]},
                         {"simulated", obs[i].mean - res * fs.sigma[i]},
                         {"standardized", res}});
  }
  Json rec;
  rec["kind"] = "least_squares";
  rec["pointer"] = spec.pointer;
  rec["data"] = "measurements";
  rec["seed"] = fs.seeds.front();
  // The seeds the conditions ran (a deterministic test: the first one only).
  std::size_t used = 1;
  for (const auto& x : obs) used = std::max(used, static_cast<std::size_t>(x.seeds));
  const auto last = fs.seeds.begin() + static_cast<std::ptrdiff_t>(std::min(used, fs.seeds.size()));
  rec["seeds"] = std::vector<std::uint64_t>(fs.seeds.begin(), last);
  rec["seeds_per_condition"] = seeds_json(obs);
  rec["parameters"] = params;
  put_correlations(rec, cf.fit.covariance);
  rec["residuals"] = residuals;
  rec["chi2"] = cf.fit.chi2;
  rec["dof"] = cf.fit.dof;
  rec["converged"] = cf.fit.converged;
  rec["stop_reason"] = cf.fit.stop_reason;
  rec["iterations"] = cf.fit.iterations;
  rec["evaluations"] = cf.fit.evaluations;
  std::vector<doe::Coding> coding;
  for (std::size_t f : factors) coding.push_back(factor_coding(s.factors[f], s.factors[f].low, s.factors[f].high));
  put_fit_diagnosis(rec, cf.fit, s, factors, coding, p.point);
  rec["point"] = point_json(s, p.point);
  state.stages.push_back(rec);
  if (!cf.fit.converged) state.notes.push_back("least_squares: not converged (" + cf.fit.stop_reason + ")");
  state.least_squares = std::move(p);
}

}  // namespace

void run_least_squares(const StageSpec& spec, StudyContext& ctx, StudyState& state) {
  const auto& o = std::get<LeastSquaresOptions>(spec.options);
  const Study& s = ctx.study();
  std::vector<std::size_t> factors;
  if (!o.factors.empty())
    for (const auto& n : o.factors) factors.push_back(s.factor_index(n));
  else if (state.surface)
    factors = state.surface->factors;
  else if (state.screening)
    factors = state.screening->significant;
  else
    for (std::size_t f = 0; f < s.factors.size(); ++f) factors.push_back(f);
  const std::size_t k = factors.size();
  std::vector<doe::Coding> coding;
  for (std::size_t f : factors) coding.push_back(factor_coding(s.factors[f], s.factors[f].low, s.factors[f].high));

  // The start: the optimum (or the last calibrated point), else the held values; overrides on top.
  std::vector<double> base = ctx.held_point();
  if ((o.start == "optimum" || o.start.empty()) && state.optimum) base = state.optimum->point;
  for (const auto& [name, v] : o.start_point) base[s.factor_index(name)] = v;
  if (o.data == "measurements") return fit_measurements(spec, ctx, state, factors, base);

  doe::LeastSquaresProblem problem;
  problem.lower.resize(static_cast<Eigen::Index>(k));
  problem.upper.resize(static_cast<Eigen::Index>(k));
  problem.start.resize(static_cast<Eigen::Index>(k));
  for (std::size_t j = 0; j < k; ++j) {
    const StudyFactor& f = s.factors[factors[j]];
    double lo = -o.box_half_ranges, hi = o.box_half_ranges;
    if (f.limit_low > 0 || (!f.log && std::isfinite(f.limit_low)))
      lo = std::max(lo, coding[j].to_coded(f.scale(f.limit_low)));
    if (std::isfinite(f.limit_high)) hi = std::min(hi, coding[j].to_coded(f.scale(f.limit_high)));
    const auto J = static_cast<Eigen::Index>(j);
    problem.lower(J) = lo;
    problem.upper(J) = hi;
    problem.start(J) = std::clamp(coding[j].to_coded(f.scale(base[factors[j]])), lo, hi);
  }
  std::vector<std::size_t> measured;
  for (std::size_t q = 0; q < s.responses.size(); ++q)
    if (s.responses[q].measured) measured.push_back(q);
  auto se = [&](std::size_t q) {
    const Measured& m = *s.responses[q].measured;
    return *m.sd / std::sqrt(static_cast<double>(m.n.value_or(1)));
  };
  const std::uint64_t seed = o.seed ? o.seed : s.seeds.base;
  auto to_point = [&](const Eigen::VectorXd& theta) { return point_from_coded(s, base, factors, coding, theta); };
  // A trial point whose run fails is a failed step of the fit (detail/refused_trials.hpp).
  detail::RefusedTrials refusals("study.run.201");
  problem.evaluate = [&](const std::vector<Eigen::VectorXd>& thetas) {
    return refusals.evaluate(thetas.size(), [&] {
      std::vector<std::vector<double>> pts;
      for (const auto& t : thetas) pts.push_back(to_point(t));
      const Evaluation e = ctx.evaluate_common(pts, {seed}, "least squares");
      std::vector<Eigen::VectorXd> out;
      for (std::size_t i = 0; i < thetas.size(); ++i) {
        Eigen::VectorXd r(static_cast<Eigen::Index>(measured.size()));
        for (std::size_t m = 0; m < measured.size(); ++m)
          r(static_cast<Eigen::Index>(m)) =
              (s.responses[measured[m]].measured->mean - e.mean(measured[m], i)) / se(measured[m]);
        out.push_back(r);
      }
      return out;
    });
  };
  doe::LeastSquaresOptions lo;
  lo.relative_step = o.relative_step;
  lo.max_iterations = o.max_iterations;
  lo.tolerance = o.tolerance;
  lo.central_differences = o.central_differences;
  lo.stop_below_step = o.stop_below_step;
  doe::LeastSquaresFit fit;
  const auto t0 = std::chrono::steady_clock::now();
  const double runner_before = ctx.timing().runner;
  try {
    fit = doe::levenberg_marquardt(problem, lo);
  } catch (const doe::Error& e) {
    refusals.rethrow_refused_start(e);
    throw Error("study.stage.302", spec.pointer,
                std::string("the least-squares fit cannot go on: ") + e.what() + refusals.note("the last failed run"));
  }
  fit.stop_reason += refusals.note("the last failed run");
  // The fit's own time, without the simulations it asked for.
  ctx.timing().statistics += seconds_since(t0) - (ctx.timing().runner - runner_before);

  PointOutcome p;
  p.from = "least_squares";
  p.point = to_point(fit.estimate);
  Json params = Json::array();
  for (std::size_t j = 0; j < k; ++j) {
    const StudyFactor& f = s.factors[factors[j]];
    const auto J = static_cast<Eigen::Index>(j);
    const double v = p.point[factors[j]], se_coded = fit.standard_errors(J);
    // Delta method: d actual / d coded = half-range (linear) or ln(10)·half-range·value (log10).
    const double se_actual =
        f.log ? std::log(10.0) * coding[j].half_range * v * se_coded : coding[j].half_range * se_coded;
    Json j2 = {{"factor", f.name}, {"value", v}, {"unit", f.unit}};
    put_statistic(j2, "std_error", se_actual, kNoStandardError);
    j2["coded"] = fit.estimate(J);
    put_statistic(j2, "coded_std_error", se_coded, kNoStandardError);
    j2["at_bound"] = static_cast<bool>(fit.at_bound[j]);
    if (f.log) put_statistic(j2, "factor_of_one_se", std::pow(10.0, coding[j].half_range * se_coded), kNoStandardError);
    if (f.article) j2["article"] = *f.article;
    params.push_back(j2);
  }
  Json residuals = Json::array();
  for (std::size_t m = 0; m < measured.size(); ++m) {
    const StudyResponse& r = s.responses[measured[m]];
    const double res = fit.residuals(static_cast<Eigen::Index>(m));
    const double simulated = r.measured->mean - res * se(measured[m]);
    residuals.push_back({{"response", r.name},
                         {"measured", r.measured->mean},
                         {"se", se(measured[m])},
                         {"simulated", simulated},
                         {"standardized", res}});
    p.predicted[r.name] = {{"mean", simulated}};
  }
  Json rec;
  rec["kind"] = "least_squares";
  rec["pointer"] = spec.pointer;
  rec["seed"] = seed;
  rec["parameters"] = params;
  put_correlations(rec, fit.covariance);
  rec["residuals"] = residuals;
  rec["chi2"] = fit.chi2;
  rec["dof"] = fit.dof;
  rec["converged"] = fit.converged;
  rec["stop_reason"] = fit.stop_reason;
  rec["iterations"] = fit.iterations;
  rec["evaluations"] = fit.evaluations;
  put_fit_diagnosis(rec, fit, s, factors, coding, p.point);
  rec["point"] = point_json(s, p.point);
  state.stages.push_back(rec);
  if (!fit.converged) state.notes.push_back("least_squares: not converged (" + fit.stop_reason + ")");
  state.least_squares = std::move(p);
}

}  // namespace ricecal::calibration
