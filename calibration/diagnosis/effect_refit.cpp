#include "calibration/diagnosis/effect_refit.hpp"

#include <gsl/gsl_cdf.h>

#include <algorithm>
#include <cmath>

#include "calibration/analysis/atomic_write.hpp"
#include "calibration/diagnosis/detail/diagnosis_words.hpp"
#include "calibration/diagnosis/model_comparison.hpp"
#include "calibration/error.hpp"
#include "doe/chi_bar_squared.hpp"

namespace ricecal::calibration {

using Json = nlohmann::ordered_json;

namespace {

Json opt(const std::optional<double>& v) { return v ? Json(*v) : Json(nullptr); }

// t quantile and Birge scale of a fit's intervals (effect_refit.hpp).
struct IntervalScale {
  double t = NAN, scale = 1;
  bool scaled = false;
};
IntervalScale interval_scale(double chi2, int dof) {
  IntervalScale s;
  if (dof < 1) return s;
  s.t = gsl_cdf_tdist_Pinv(0.975, dof);
  const double ratio = chi2 / dof;
  s.scaled = ratio > 1;
  s.scale = s.scaled ? std::sqrt(ratio) : 1.0;
  return s;
}

// The scatter evidence of a refit in its JSON (scatter_evidence.hpp).
void put_scatter(Json& rj, const ScatterChange& sc) {
  rj["scatter_applies"] = sc.applies;
  if (!sc.applies) {
    rj["scatter_reason"] = sc.reason;
    return;
  }
  rj["scatter_chi2_before"] = sc.chi2_before;
  rj["scatter_chi2_after"] = sc.chi2_after;
  rj["scatter_dof"] = sc.dof;
  rj["scatter_p_before"] = sc.p_before;
  rj["scatter_p_after"] = sc.p_after;
  rj["scatter_change"] = sc.change;
  rj["scatter_worse"] = sc.worse;
}

}  // namespace

Json interval_rule(double chi2, int dof) {
  const IntervalScale s = interval_scale(chi2, dof);
  return {{"level", 0.95},
          {"quantile", "Student t"},
          {"dof", dof},
          {"t", std::isfinite(s.t) ? Json(s.t) : Json(nullptr)},
          {"scaled_by_chi2_dof", s.scaled},
          {"scale", s.scale}};
}

Json parameter_json(const ModelFit& m, std::size_t first, std::size_t count, int n) {
  const int dof = n - m.parameters();
  const IntervalScale is = interval_scale(m.chi2(), dof);
  const std::size_t p = m.spec.factors.size();
  Json params = Json::object();
  for (std::size_t e = first; e < first + count; ++e) {
    const double v = m.fit.extra_values[e], se = m.fit.extra_se[e];
    // A parameter the conditions do not feel has no standard error (nor interval).
    const std::string no_se =
        "the conditions do not change with this parameter at the refit's step, so its standard error is undefined";
    Json q = {{"value", v}};
    put_statistic(q, "std_error", se, no_se);
    const bool ok = std::isfinite(se) && std::isfinite(is.t);
    const double w = ok ? is.t * se * is.scale : 0;
    q["ci95"] = ok ? Json{v - w, v + w} : Json(nullptr);
    if (!ok) q["undefined"]["ci95"] = std::isfinite(se) ? "no degrees of freedom are left for an interval" : no_se;
    q["unit"] = m.spec.extra[e].unit;
    q["at_bound"] = static_cast<bool>(m.fit.fit.at_bound[p + e]);
    q["absent_at_range_end"] = static_cast<bool>(m.boundary[e]);
    params[m.spec.extra[e].name] = q;
  }
  return params;
}

doe::CrossValidation cross_validate(StudyContext& ctx, const std::vector<Observation>& obs, const ModelFit& m) {
  const int n = static_cast<int>(obs.size());
  const ConditionFitSpec& spec = m.spec;
  return doe::leave_one_group_out(n, [&](int held) {
    // Not from the full-data optimum, which has seen the held-out condition.
    ConditionFitSpec f = spec;
    f.base = m.start;
    for (std::size_t e = 0; e < f.extra.size(); ++e) f.extra[e].start = m.absent[e];
    f.use.assign(static_cast<std::size_t>(n), true);
    f.use[static_cast<std::size_t>(held)] = false;
    f.stage = "diagnose: cross-validation";
    const ConditionFit cf = fit_to_conditions(ctx, obs, f);
    const auto v = model_at_conditions(ctx, obs, {cf.point}, {cf.settings}, spec.seeds, "diagnose: cross-validation");
    const auto h = static_cast<std::size_t>(held);
    // The held-out error on the same scale as the fits' residuals (specimen-adjusted).
    Eigen::VectorXd z = Eigen::VectorXd::Constant(1, (obs[h].mean - v[0].mean[h]) / spec.sigma[h]);
    std::vector<bool> only(static_cast<std::size_t>(n), false);
    only[h] = true;
    return specimen_adjusted_z(z, obs, only);
  });
}

Refit refit_candidate(StudyContext& ctx, const std::vector<Observation>& obs, const ModelFit& m, const Candidate& c,
                      const RefitOptions& o, const std::optional<doe::CrossValidation>& model_cv) {
  const int n = static_cast<int>(obs.size());
  Refit out;
  // The order of the parameters: the one predicting the largest χ² drop alone, beyond the
  // model and within its physical range, first. Freeing every parameter at once lets a
  // weakly felt one (a friction in a bending test, felt through the DEM's ripple only) take
  // Gauss–Newton steps to the edge of its range, where the simulator refuses the settings.
  // The unbounded drop (p·r)²/‖p‖² does not depend on the size of the sensitivity p, so a
  // ripple lined up with the residuals would rank as high as the physics; within the range,
  // a parameter that moves the conditions by a fraction of a σ predicts a drop of that size.
  // A parameter that does nothing at "absent" is tried last (it may act once others moved).
  const Eigen::MatrixXd& J = c.J;
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qj(J);
  const Eigen::VectorXd& r = m.fit.fit.residuals;
  std::vector<std::size_t> order;
  {
    std::vector<std::pair<double, std::size_t>> drops;
    for (std::size_t u = 0; u < c.kept.size(); ++u) {
      const std::size_t k = c.kept[u];
      const ExtraParameter& x = c.params[k];
      const double dir = c.boundary[k] == -1 ? -1.0 : 1.0;  // g of a top-boundary parameter is ∂/∂(−γ)
      const Eigen::VectorXd gu = dir * c.g.col(static_cast<Eigen::Index>(u));
      const Eigen::VectorXd perp = gu - J * qj.solve(gu);
      const double pn = perp.squaredNorm(), pr = perp.dot(r);
      // χ²(δ) ≈ ‖r − p δ‖²: the best δ = p·r/‖p‖², clamped to the parameter's range.
      const double d = pn > 0 ? std::clamp(pr / pn, x.low - x.start, x.high - x.start) : 0.0;
      drops.emplace_back(2 * d * pr - d * d * pn, k);
    }
    std::stable_sort(drops.begin(), drops.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
    for (const auto& d : drops) order.push_back(d.second);
    for (std::size_t k = 0; k < c.params.size(); ++k)
      if (std::find(c.kept.begin(), c.kept.end(), k) == c.kept.end()) order.push_back(k);
  }
  ConditionFitSpec f = m.spec;
  f.base = m.fit.point;
  for (std::size_t e = 0; e < f.extra.size(); ++e) f.extra[e].start = m.fit.extra_values[e];
  const std::size_t first = f.extra.size();
  f.extra.push_back(c.params[order[0]]);
  f.stage = "diagnose: refit with " + c.name;
  auto with = [&](const ConditionFitSpec& spec, ConditionFit fit, const std::vector<std::size_t>& ks) {
    ModelFit r2{spec, std::move(fit), m.effects, m.effect_of, m.boundary, m.absent, m.start};
    r2.effects.push_back(c.name);
    for (std::size_t k : ks) {
      r2.effect_of.push_back(r2.effects.size() - 1);
      r2.boundary.push_back(c.boundary[k] != 0);
      r2.absent.push_back(c.params[k].start);
    }
    return r2;
  };
  Json& rj = out.json;
  try {
    std::vector<std::size_t> ks{order[0]};
    ConditionFit ef = fit_to_conditions(ctx, obs, f);
    for (std::size_t t = 1; t < order.size(); ++t) {
      const std::size_t k = order[t];
      ConditionFitSpec g = f;
      g.base = ef.point;
      for (std::size_t e = 0; e < f.extra.size(); ++e) g.extra[e].start = ef.extra_values[e];
      g.extra.push_back(c.params[k]);
      try {
        ConditionFit gf = fit_to_conditions(ctx, obs, g);
        const double drop = std::max(0.0, ef.fit.chi2 - gf.fit.chi2);
        const bool b = c.boundary[k] != 0;
        if (doe::chi_bar_squared_p(drop, b ? 0 : 1, b ? 1 : 0) < o.alpha) {
          f.extra.push_back(c.params[k]);
          ef = std::move(gf);
          ks.push_back(k);
        }
      } catch (const Error&) {  // still no influence, or dependent on the others: left out
      }
    }
    out.model = with(f, std::move(ef), ks);
    const ModelFit& em = out.model;
    out.added = static_cast<int>(ks.size());
    for (std::size_t k : ks) out.added_on_boundary += c.boundary[k] != 0;
    const int k0 = m.parameters(), k1 = em.parameters();
    const auto ic0 = doe::information_criteria(m.chi2(), n, k0), ic1 = doe::information_criteria(em.chi2(), n, k1);
    out.lr_statistic = std::max(0.0, m.chi2() - em.chi2());
    out.lr_p = doe::chi_bar_squared_p(out.lr_statistic, out.added - out.added_on_boundary, out.added_on_boundary);
    const auto after = doe::chi2_goodness_of_fit(em.chi2(), n - k1);
    out.p_after = after.p_value;
    out.delta_bic = ic1.bic - ic0.bic;
    rj["chi2_after"] = em.chi2();
    rj["chi2_after_raw"] = specimen_unadjusted_z(em.fit.fit.residuals, obs).squaredNorm();
    rj["dof_after"] = n - k1;
    rj["p_after"] = opt(after.p_value);
    rj["actual_chi2_drop"] = m.chi2() - em.chi2();
    rj["lr_p"] = opt(out.lr_p);
    rj["lr_null"] = doe::chi_bar_squared_name(out.added - out.added_on_boundary, out.added_on_boundary);
    rj["delta_aicc"] = ic1.aicc && ic0.aicc ? Json(*ic1.aicc - *ic0.aicc) : Json(nullptr);
    rj["delta_aic"] = ic1.aic - ic0.aic;
    rj["delta_bic"] = out.delta_bic;
    rj["evidence"] = doe::bic_evidence(ic0.bic, ic1.bic).words;
    rj["refit_converged"] = em.fit.fit.converged;
    rj["refit_stop_reason"] = em.fit.fit.stop_reason;
    rj["parameters"] = parameter_json(em, first, ks.size(), n);
    rj["interval_rule"] = interval_rule(em.chi2(), n - k1);
    Json fp = Json::object();
    for (std::size_t j = 0; j < em.spec.factors.size(); ++j)
      fp[ctx.study().factors[em.spec.factors[j]].name] = em.fit.point[em.spec.factors[j]];
    rj["factors"] = fp;
    if (o.cross_validation && model_cv) {
      const auto cv = cross_validate(ctx, obs, em);
      rj["cv_rms"] = opt(cv.cv_rms);
      rj["cv_rms_base"] = opt(model_cv->cv_rms);
      if (cv.cv_rms && model_cv->cv_rms && *model_cv->cv_rms > 0) out.cv_ratio = *cv.cv_rms / *model_cv->cv_rms;
      rj["cv_error_ratio"] = opt(out.cv_ratio);
      if (!cv.note.empty()) rj["cv_note"] = cv.note;
    }
    // The model's scatter before and after, on the same conditions (the runs at both points
    // are the fits' own: from the store).
    const auto sv = model_at_conditions(ctx, obs, {m.fit.point, em.fit.point}, {m.fit.settings, em.fit.settings},
                                        m.spec.seeds, "diagnose: scatter");
    out.scatter = scatter_change(obs, sv[0], sv[1], o.alpha);
    out.joint_delta_bic = out.delta_bic + (out.scatter.applies ? out.scatter.change : 0.0);
    put_scatter(rj, out.scatter);
    rj["joint_delta_bic"] = out.joint_delta_bic;
    // Kept: a significant likelihood ratio, positive evidence by BIC and, when computed, a
    // better prediction of held-out conditions than the model without it; and a scatter no
    // significantly further from the specimens' than before.
    out.means_significant = out.lr_p && *out.lr_p < o.alpha && out.delta_bic < -2 &&
                            (!o.cross_validation || !model_cv || (out.cv_ratio && *out.cv_ratio < 1));
    out.significant = out.means_significant && !(out.scatter.applies && out.scatter.worse);
    if (out.means_significant && !out.significant)
      rj["scatter_words"] = c.name + " fits the means (LR p = " + detail::g3(*out.lr_p) +
                            ") but makes the model's scatter agree worse with the specimens' (scatter χ² " +
                            detail::g3(out.scatter.chi2_before) + " → " + detail::g3(out.scatter.chi2_after) +
                            " on " + std::to_string(out.scatter.dof) + " conditions): not kept";
    out.within_noise = after.p_value && *after.p_value >= o.alpha;
    rj["significant"] = out.significant;
    rj["within_noise_after"] = out.within_noise;
    out.ok = true;
  } catch (const Error& e) {
    rj["refit_error"] = e.what();
  }
  return out;
}

}  // namespace ricecal::calibration
