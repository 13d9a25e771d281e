#include "calibration/diagnosis/effect_candidates.hpp"

#include <algorithm>
#include <cmath>

#include "calibration/study/design_runs.hpp"
#include "calibration/study/study.hpp"

#include "calibration/diagnosis/model_comparison.hpp"
#include "doe/chi_bar_squared.hpp"
#include "doe/model_selection.hpp"

namespace ricecal::calibration {

std::vector<std::string> read_covariates(const Study& s, const Candidate& c) {
  std::vector<std::string> out;
  for (const auto& m : s.measurements)
    for (const auto& cv : m.data.covariates)
      for (const auto& r : c.reads)
        if ((cv.setting && *cv.setting == r) || cv.name == r)
          if (std::find(out.begin(), out.end(), cv.name) == out.end()) out.push_back(cv.name);
  return out;
}

std::vector<std::string> missing_covariates(const Study& s, const Candidate& c) {
  std::vector<std::string> out;
  for (const auto& r : c.reads) {
    if (r.rfind('/', 0) == 0) continue;  // a setting: read from the settings or the test's defaults
    bool given = false;
    for (const auto& m : s.measurements)
      for (const auto& cv : m.data.covariates) given |= cv.name == r;
    if (!given) out.push_back(r);
  }
  return out;
}

std::vector<Candidate> list_candidates(StudyContext& ctx, const std::vector<Observation>& obs) {
  const Study& s = ctx.study();
  std::vector<Candidate> cands;
  std::vector<std::size_t> tests;
  for (const auto& x : obs)
    if (std::find(tests.begin(), tests.end(), x.test) == tests.end()) tests.push_back(x.test);
  for (std::size_t t : tests)
    for (const auto& e : ctx.effect_catalog(t)) {
      const std::string name = e.value("name", "");
      if (s.effects.contains(name)) continue;  // switched on by the study
      if (std::any_of(cands.begin(), cands.end(), [&](const Candidate& c) { return c.name == name; })) continue;
      bool driven = false;
      for (const auto& f : s.factors)
        for (const auto& ptr : f.settings) driven |= ptr.rfind("/effects/" + name + "/", 0) == 0;
      if (driven) continue;
      Candidate c;
      c.name = name;
      c.description = e.value("description", "");
      for (const auto& q : e["parameters"]) {
        ExtraParameter x;
        x.name = q["name"].get<std::string>();
        x.pointer = "/effects/" + name + "/" + x.name;
        x.unit = q.value("unit", "");
        x.low = q["low"].get<double>();
        x.high = q["high"].get<double>();
        x.start = q["absent"].get<double>();
        // "Absent" at an end of the range: the effect acts one way only (a scatter ≥ 0).
        const double tol = 1e-12 * (x.high - x.low);
        c.boundary.push_back(std::abs(x.start - x.low) <= tol ? 1 : std::abs(x.start - x.high) <= tol ? -1 : 0);
        c.params.push_back(x);
      }
      if (e.contains("covariates"))
        for (const auto& r : e["covariates"]) c.reads.push_back(r.get<std::string>());
      cands.push_back(std::move(c));
    }
  return cands;
}

double factor_sensitivity_step(const StudyFactor& x, double at, const ConditionFitSpec& spec) {
  if (!spec.options.stop_below_step) return 1e-3 * (x.high - x.low);
  // The fit's own forward-difference step (condition_runs.cpp codes the factor over ±box half
  // ranges, clipped at its limits, and steps relative_step of that box), back in actual units.
  const doe::Coding c = factor_coding(x, x.low, x.high);
  double lo = -spec.box_half_ranges, hi = spec.box_half_ranges;
  if (x.limit_low > 0 || (!x.log && std::isfinite(x.limit_low))) lo = std::max(lo, c.to_coded(x.scale(x.limit_low)));
  if (std::isfinite(x.limit_high)) hi = std::min(hi, c.to_coded(x.scale(x.limit_high)));
  const double scaled = x.scale(at), step = spec.options.relative_step * (hi - lo) * c.half_range;
  return x.unscale(scaled + step) - at;
}

namespace {

// The score test on the columns `cols` of c.g; columns of boundary parameters whose one-step
// estimate points out of the range are dropped until none does.
void one_sided_score(const Eigen::VectorXd& r, const Eigen::MatrixXd& J, Candidate& c) {
  std::vector<std::size_t> cols;
  for (std::size_t u = 0; u < c.kept.size(); ++u) cols.push_back(u);
  while (!cols.empty()) {
    Eigen::MatrixXd g(c.g.rows(), static_cast<Eigen::Index>(cols.size()));
    for (std::size_t u = 0; u < cols.size(); ++u)
      g.col(static_cast<Eigen::Index>(u)) = c.g.col(static_cast<Eigen::Index>(cols[u]));
    c.score = doe::score_test(r, J, g);
    if (!c.score.testable) break;
    // g of a parameter absent at the top is ∂/∂(−γ) (score_candidates), so a positive
    // one-step estimate points into the range for every boundary parameter.
    std::vector<std::size_t> inward;
    for (std::size_t u = 0; u < cols.size(); ++u)
      if (c.boundary[c.kept[cols[u]]] == 0 || c.score.effect_estimate(static_cast<Eigen::Index>(u)) > 0)
        inward.push_back(cols[u]);
    if (inward.size() == cols.size()) break;
    cols = inward;
  }
  c.tested = cols;
  if (cols.empty()) {  // every parameter would have to leave its range: the constrained score is 0
    c.testable = true;
    c.score.lm = 0;
    c.p = 1;
    return;
  }
  c.testable = c.score.testable;
  if (!c.testable) return;
  int on_boundary = 0;
  for (std::size_t u : cols) on_boundary += c.boundary[c.kept[u]] != 0;
  c.p = doe::chi_bar_squared_p(c.score.lm, static_cast<int>(cols.size()) - on_boundary, on_boundary);
}

}  // namespace

void score_candidates(StudyContext& ctx, const std::vector<Observation>& obs, const ModelFit& m,
                      std::vector<Candidate>& cands, double step_fraction) {
  const int n = static_cast<int>(obs.size());
  const Study& s = ctx.study();
  std::vector<std::vector<double>> pts{m.fit.point};
  std::vector<SettingValues> extra{m.fit.settings};
  // The model's own sensitivities, by forward differences of the model (not of the adjusted
  // residuals, whose map z → z* curves over a fit's finite-difference step when |z| is large):
  // one step per fitted factor (factor_sensitivity_step, into its limits) and per kept parameter.
  std::vector<double> own_steps;
  for (std::size_t f : m.spec.factors) {
    const StudyFactor& x = s.factors[f];
    double h = factor_sensitivity_step(x, m.fit.point[f], m.spec);
    if (std::isfinite(x.limit_high) && m.fit.point[f] + h > x.limit_high) h = -h;
    own_steps.push_back(h);
    pts.push_back(m.fit.point);
    pts.back()[f] += h;
    extra.push_back(m.fit.settings);
  }
  for (std::size_t e = 0; e < m.spec.extra.size(); ++e) {
    const ExtraParameter& x = m.spec.extra[e];
    const double v = m.fit.extra_values[e];
    double h = step_fraction * (x.high - x.low);
    if (v + h > x.high) h = -h;
    own_steps.push_back(h);
    pts.push_back(m.fit.point);
    SettingValues sv = m.fit.settings;
    for (auto& [ptr, val] : sv)
      if (ptr == x.pointer) val = v + h;
    extra.push_back(sv);
  }
  std::vector<double> steps;
  // A candidate that reads a covariate the measurements do not give keeps its reference at
  // every condition (sims/effects/README.md): its sensitivities are zero, so none is run.
  std::vector<std::vector<std::string>> missing;
  for (const auto& c : cands) missing.push_back(missing_covariates(s, c));
  for (std::size_t ci = 0; ci < cands.size(); ++ci)
    for (std::size_t k = 0; k < cands[ci].params.size() && missing[ci].empty(); ++k) {
      const Candidate& c = cands[ci];
      const ExtraParameter& x = c.params[k];
      // Into the range: up from "absent" unless absent is the top (or too close to it).
      double h = step_fraction * (x.high - x.low);
      if (c.boundary[k] == -1 || (c.boundary[k] == 0 && x.start + h > x.high)) h = -h;
      steps.push_back(h);
      pts.push_back(m.fit.point);
      SettingValues sv = m.fit.settings;
      sv.emplace_back(x.pointer, x.start + h);
      extra.push_back(sv);
    }
  const auto sens = model_at_conditions(ctx, obs, pts, extra, m.spec.seeds, "diagnose: sensitivities");
  const Eigen::VectorXd& r = m.fit.fit.residuals;  // specimen-adjusted (the fit's objective)
  const Eigen::VectorXd slope = specimen_adjusted_slope(r, obs);
  const std::vector<double>& sigma = m.spec.sigma;
  // J: the adjusted residuals' sensitivities to the model's parameters, slope ⊙ ∂f/∂θ / σ.
  Eigen::MatrixXd J(n, static_cast<Eigen::Index>(own_steps.size()));
  for (std::size_t j = 0; j < own_steps.size(); ++j)
    for (int i = 0; i < n; ++i) {
      const auto I = static_cast<std::size_t>(i);
      J(i, static_cast<Eigen::Index>(j)) = slope(i) * (sens[1 + j].mean[I] - sens[0].mean[I]) / own_steps[j] / sigma[I];
    }
  std::size_t col = 1 + own_steps.size();
  std::vector<double> ps;
  for (std::size_t ci = 0; ci < cands.size(); ++ci) {
    Candidate& c = cands[ci];
    c = Candidate{c.name, c.description, c.params, c.boundary, c.reads, {}, {}, J, {}, {}, {}, 0, 1, 1, false};
    if (!missing[ci].empty()) {
      std::string names;
      for (const auto& x : missing[ci]) names += (names.empty() ? "" : ", ") + x;
      c.reason = "it reads the covariate " + names +
                 ", which these measurements do not give: without it the effect keeps its reference at every "
                 "condition (measure it, or give it as a covariate of every condition)";
      continue;
    }
    std::vector<Eigen::VectorXd> cols;
    for (std::size_t k = 0; k < c.params.size(); ++k, ++col) {
      Eigen::VectorXd g(n);
      double largest = 0;
      for (int i = 0; i < n; ++i) {
        const auto I = static_cast<std::size_t>(i);
        const double d = sens[col].mean[I] - sens[0].mean[I];
        // ∂(model)/∂γ, for a parameter absent at the top of its range ∂/∂(−γ): a positive
        // one-step estimate then points into the range for every boundary parameter.
        g(i) = (c.boundary[k] == -1 ? -1.0 : 1.0) * slope(i) * d / steps[col - 1 - own_steps.size()] / sigma[I];
        largest = std::max(largest, std::abs(d) / sigma[I]);
      }
      if (largest < 1e-9) continue;  // the parameter does not change these responses
      // Keep it only when it adds a direction to the model's and the kept parameters'.
      Eigen::MatrixXd A(n, J.cols() + static_cast<Eigen::Index>(cols.size()));
      A << J, Eigen::MatrixXd::Zero(n, static_cast<Eigen::Index>(cols.size()));
      for (std::size_t u = 0; u < cols.size(); ++u) A.col(J.cols() + static_cast<Eigen::Index>(u)) = cols[u];
      const Eigen::VectorXd res = g - A * A.colPivHouseholderQr().solve(g);
      if (cols.empty() || res.norm() > 1e-6 * g.norm()) {
        cols.push_back(g);
        c.kept.push_back(k);
      }
    }
    if (cols.empty()) {
      c.reason = "its parameters do not change the measured responses";
      continue;
    }
    c.g.resize(n, static_cast<Eigen::Index>(cols.size()));
    for (std::size_t u = 0; u < cols.size(); ++u) c.g.col(static_cast<Eigen::Index>(u)) = cols[u];
    one_sided_score(r, J, c);
    for (const auto& q : c.score.confounding)
      if (q) c.rho2 = std::max(c.rho2, *q);
    if (!c.testable) c.reason = c.score.reason;
    if (c.testable) ps.push_back(c.p);
  }
  const auto holm = doe::holm_adjust(ps);
  std::size_t hk = 0;
  for (auto& c : cands)
    if (c.testable) c.p_holm = holm[hk++];
}

}  // namespace ricecal::calibration
