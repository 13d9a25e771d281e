#include "calibration/diagnosis/diagnosis.hpp"

#include <algorithm>
#include <cmath>

#include "calibration/analysis/atomic_write.hpp"
#include "calibration/analysis/printed_value.hpp"
#include "calibration/diagnosis/detail/diagnosis_words.hpp"
#include "calibration/diagnosis/model_comparison.hpp"
#include "calibration/error.hpp"
#include "doe/model_selection.hpp"
#include "doe/score_test.hpp"

namespace ricecal::calibration {

using Json = nlohmann::ordered_json;
using detail::g3;
using detail::interval;

namespace {

Json opt(const std::optional<double>& v) { return v ? Json(*v) : Json(nullptr); }

struct Candidate {
  std::string name, description;
  std::vector<ExtraParameter> params;
  std::vector<double> absent;
  std::vector<std::string> reads;  // the covariates it reads (catalog: pointers or names)
  std::vector<std::size_t> kept;   // parameters that change the responses, independent of each other
  Eigen::MatrixXd g;               // their whitened model sensitivities (n × kept)
  doe::ScoreTest score;
  std::string reason;  // why not testable
  double rho2 = 0, p_holm = 1;
  bool testable = false;
};

// The measurement covariates an effect reads (by setting pointer or by name).
std::vector<std::string> read_covariates(const Study& s, const Candidate& c) {
  std::vector<std::string> out;
  for (const auto& m : s.measurements)
    for (const auto& cv : m.data.covariates)
      for (const auto& r : c.reads)
        if ((cv.setting && *cv.setting == r) || cv.name == r)
          if (std::find(out.begin(), out.end(), cv.name) == out.end()) out.push_back(cv.name);
  return out;
}

std::string suggestion(const Study& s, const std::vector<Observation>& obs, const Candidate& c) {
  const auto names = read_covariates(s, c);
  if (names.empty())
    return c.reads.empty() ? "it acts alike at every condition, so no condition separates it from the calibrated "
                             "factors: measure another response it changes differently"
                           : "it reads a covariate the measurements do not vary: measure conditions that vary it";
  std::string out;
  for (const auto& n : names) {
    double lo = INFINITY, hi = -INFINITY;
    for (const auto& o : obs) {
      const Measurements& m = s.measurements[o.file].data;
      if (auto k = m.covariate_index(n)) {
        lo = std::min(lo, m.conditions[o.condition].covariates[*k]);
        hi = std::max(hi, m.conditions[o.condition].covariates[*k]);
      }
    }
    out += (out.empty() ? "" : "; or ") + std::string("add a condition with ") + n + " below " + g3(lo) + " or above " +
           g3(hi) + " (measured: " + g3(lo) + " to " + g3(hi) + ")";
  }
  return out;
}

}  // namespace

Json diagnose_conditions(StudyContext& ctx, const std::vector<Observation>& obs,
                         const std::vector<std::size_t>& factors, const std::vector<double>& start,
                         const DiagnoseOptions& o) {
  const Study& s = ctx.study();
  const int n = static_cast<int>(obs.size()), p = static_cast<int>(factors.size());
  if (n <= p)
    throw Error("study.stage.302", "/measurements",
                "a diagnosis needs more measured conditions (" + std::to_string(n) + ") than calibrated factors (" +
                    std::to_string(p) + ")");
  const auto seeds = condition_seeds(s);
  const auto at_start = model_at_conditions(ctx, obs, {start}, {}, seeds, "diagnose");
  const std::vector<double> sigma = observation_sigma(obs, at_start[0]);

  // 1. The base fit to every condition.
  ConditionFitSpec base;
  base.factors = factors;
  base.base = start;
  base.sigma = sigma;
  base.seeds = seeds;
  base.options.max_iterations = o.max_iterations;
  base.options.relative_step = o.relative_step;
  base.options.stop_below_step = o.stop_below_step;
  base.stage = "diagnose: base fit";
  const ConditionFit bf = fit_to_conditions(ctx, obs, base);
  const auto at_fit = model_at_conditions(ctx, obs, {bf.point}, {}, seeds, "diagnose");
  const Comparison cmp = compare_conditions(s, obs, at_fit[0], p);
  // The tests on the fits use the specimen-adjusted χ² (model_comparison.hpp): a condition's
  // SE estimated from 5 specimens makes the plain χ² of a correct model twice too large.
  const doe::GoodnessOfFit before = doe::chi2_goodness_of_fit(specimen_adjusted_chi2(bf.fit.residuals, obs), n - p);

  // 2. Candidates and their sensitivities at "absent", all in one batch.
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
        c.params.push_back(x);
        c.absent.push_back(x.start);
      }
      if (e.contains("covariates"))
        for (const auto& r : e["covariates"]) c.reads.push_back(r.get<std::string>());
      cands.push_back(std::move(c));
    }
  std::vector<std::vector<double>> pts{bf.point};
  std::vector<SettingValues> extra{{}};
  std::vector<double> steps;
  for (const auto& c : cands)
    for (const auto& x : c.params) {
      double h = o.step_fraction * (x.high - x.low);
      if (x.start + h > x.high) h = -h;
      steps.push_back(h);
      pts.push_back(bf.point);
      extra.push_back({{x.pointer, x.start + h}});
    }
  const auto sens = model_at_conditions(ctx, obs, pts, extra, seeds, "diagnose: sensitivities");
  const Eigen::MatrixXd& J = bf.fit.jacobian;
  // The score test on the specimen-adjusted residuals: with SEs from 5-10 specimens the plain
  // residuals have t tails and the test would reject a correct model too often.
  const Eigen::VectorXd r_adjusted = specimen_adjusted_z(bf.fit.residuals, obs);
  std::size_t col = 1;
  std::vector<double> ps;
  for (auto& c : cands) {
    std::vector<Eigen::VectorXd> cols;
    for (std::size_t k = 0; k < c.params.size(); ++k, ++col) {
      Eigen::VectorXd g(n);
      double largest = 0;
      for (int i = 0; i < n; ++i) {
        const double d = sens[col].mean[static_cast<std::size_t>(i)] - sens[0].mean[static_cast<std::size_t>(i)];
        g(i) = d / steps[col - 1] / sigma[static_cast<std::size_t>(i)];
        largest = std::max(largest, std::abs(d) / sigma[static_cast<std::size_t>(i)]);
      }
      if (largest < 1e-9) continue;  // the parameter does not change these responses
      // Keep it only when it adds a direction to the factors' and the kept parameters'.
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
    c.score = doe::score_test(r_adjusted, J, c.g);
    c.testable = c.score.testable;
    for (const auto& q : c.score.confounding)
      if (q) c.rho2 = std::max(c.rho2, *q);
    if (!c.testable) c.reason = c.score.reason;
    if (c.testable) ps.push_back(c.score.p_value);
  }
  const auto holm = doe::holm_adjust(ps);
  std::size_t hk = 0;
  for (auto& c : cands)
    if (c.testable) c.p_holm = holm[hk++];

  // 3. Refits of the strongest candidates.
  const auto ic_base = doe::information_criteria(bf.fit.chi2, n, p);
  std::optional<doe::CrossValidation> cv_base;
  auto cross_validate = [&](const std::vector<ExtraParameter>& ex, const ConditionFit& full) {
    return doe::leave_one_group_out(n, [&](int held) {
      ConditionFitSpec f = base;
      f.use.assign(static_cast<std::size_t>(n), true);
      f.use[static_cast<std::size_t>(held)] = false;
      f.base = full.point;
      f.extra = ex;
      for (std::size_t e = 0; e < ex.size(); ++e) f.extra[e].start = full.extra_values[e];
      f.stage = "diagnose: cross-validation";
      const ConditionFit cf = fit_to_conditions(ctx, obs, f);
      const auto v = model_at_conditions(ctx, obs, {cf.point}, {cf.settings}, seeds, "diagnose: cross-validation");
      const auto h = static_cast<std::size_t>(held);
      return Eigen::VectorXd::Constant(1, (obs[h].mean - v[0].mean[h]) / sigma[h]);
    });
  };
  std::vector<std::size_t> order;
  for (std::size_t i = 0; i < cands.size(); ++i) order.push_back(i);
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
    if (cands[a].testable != cands[b].testable) return cands[a].testable;
    return cands[a].score.lm > cands[b].score.lm;
  });
  Json list = Json::array();
  int refits = 0;
  std::optional<std::size_t> best;
  double best_chi2 = INFINITY;
  std::vector<Json> refit_json(cands.size(), Json::object());
  const Eigen::ColPivHouseholderQR<Eigen::MatrixXd> qj(J);  // projects a sensitivity off the factors'
  for (std::size_t idx : order) {
    Candidate& c = cands[idx];
    if (!c.testable || c.p_holm >= o.alpha || refits >= o.max_refits) continue;
    ++refits;
    // Forward selection inside the effect: the refit starts with the parameter that predicts
    // the largest χ² drop alone, beyond the factors and within its physical range, then adds
    // the others in turn, each kept when the fit succeeds and lowers χ² significantly (1 df,
    // alpha). Freeing every parameter at once lets a weakly felt one (a friction in a
    // bending test, felt through the DEM's ripple only) take Gauss–Newton steps to the edge
    // of its range, where the simulator refuses the settings and the fit stalls. The range
    // matters for the order: the unbounded drop (p·r)²/‖p‖² does not depend on the size of
    // the sensitivity p, so a ripple that happens to line up with the residuals would rank
    // as high as the physics; within the range, a parameter that can move the conditions by
    // a fraction of a σ predicts a drop of that size. A parameter that does nothing at
    // "absent" (a strength while no bond breaks) may act once the others have moved, so it
    // is tried last.
    std::vector<std::size_t> trial_order;
    {
      std::vector<std::pair<double, std::size_t>> drops;
      for (std::size_t u = 0; u < c.kept.size(); ++u) {
        const ExtraParameter& x = c.params[c.kept[u]];
        const Eigen::VectorXd gu = c.g.col(static_cast<Eigen::Index>(u));
        const Eigen::VectorXd perp = gu - J * qj.solve(gu);
        const double pn = perp.squaredNorm(), pr = perp.dot(r_adjusted);
        // χ²(δ) ≈ ‖r − p δ‖²: the best δ = p·r/‖p‖², clamped to the parameter's range.
        const double d = pn > 0 ? std::clamp(pr / pn, x.low - x.start, x.high - x.start) : 0.0;
        drops.emplace_back(2 * d * pr - d * d * pn, c.kept[u]);
      }
      std::stable_sort(drops.begin(), drops.end(), [](const auto& a, const auto& b) { return a.first > b.first; });
      for (const auto& d : drops) trial_order.push_back(d.second);
      for (std::size_t k = 0; k < c.params.size(); ++k)
        if (std::find(c.kept.begin(), c.kept.end(), k) == c.kept.end()) trial_order.push_back(k);
    }
    ConditionFitSpec f = base;
    f.base = bf.point;
    f.extra.push_back(c.params[trial_order[0]]);
    f.stage = "diagnose: refit with " + c.name;
    Json rj;
    try {
      ConditionFit ef = fit_to_conditions(ctx, obs, f);
      for (std::size_t t = 1; t < trial_order.size(); ++t) {
        const std::size_t k = trial_order[t];
        ConditionFitSpec g = f;
        g.base = ef.point;
        for (std::size_t e = 0; e < f.extra.size(); ++e) g.extra[e].start = ef.extra_values[e];
        g.extra.push_back(c.params[k]);
        try {
          ConditionFit gf = fit_to_conditions(ctx, obs, g);
          // On the specimen-adjusted χ², as the candidate's own likelihood ratio below.
          const auto lr = doe::likelihood_ratio_test(specimen_adjusted_chi2(ef.fit.residuals, obs),
                                                     specimen_adjusted_chi2(gf.fit.residuals, obs), 1);
          if (lr.p_value && *lr.p_value < o.alpha) f = g, ef = std::move(gf);
        } catch (const Error&) {  // still no influence, or dependent on the others: left out
        }
      }
      const int q = static_cast<int>(f.extra.size());
      const auto ic = doe::information_criteria(ef.fit.chi2, n, p + q);
      // The likelihood ratio on the specimen-adjusted χ² (as the goodness of fit): with SEs from
      // 5-10 specimens the plain χ² drop of a useless parameter exceeds χ²₁ too often.
      const auto lr = doe::likelihood_ratio_test(specimen_adjusted_chi2(bf.fit.residuals, obs),
                                                 specimen_adjusted_chi2(ef.fit.residuals, obs), q);
      const auto ev = doe::bic_evidence(ic_base.bic, ic.bic);
      const auto after = doe::chi2_goodness_of_fit(specimen_adjusted_chi2(ef.fit.residuals, obs), n - p - q);
      rj["chi2_after"] = ef.fit.chi2;
      rj["dof_after"] = n - p - q;
      rj["p_after"] = opt(after.p_value);
      rj["chi2_after_adjusted"] = after.chi2;
      rj["actual_chi2_drop"] = bf.fit.chi2 - ef.fit.chi2;
      rj["lr_p"] = opt(lr.p_value);
      rj["delta_aicc"] = ic.aicc && ic_base.aicc ? Json(*ic.aicc - *ic_base.aicc) : Json(nullptr);
      rj["delta_aic"] = ic.aic - ic_base.aic;
      rj["delta_bic"] = ic.bic - ic_base.bic;
      rj["evidence"] = ev.words;
      rj["refit_converged"] = ef.fit.converged;
      rj["refit_stop_reason"] = ef.fit.stop_reason;
      Json params = Json::object();
      for (std::size_t e = 0; e < f.extra.size(); ++e) {
        const double v = ef.extra_values[e], se = ef.extra_se[e];
        // An effect parameter the conditions do not feel has no standard error (nor interval).
        const std::string no_se =
            "the conditions do not change with this parameter at the refit's step, so its "
            "standard error is undefined";
        Json q = {{"value", v}};
        put_statistic(q, "std_error", se, no_se);
        q["ci95"] = std::isfinite(se) ? Json{v - 1.96 * se, v + 1.96 * se} : Json(nullptr);
        if (!std::isfinite(se)) q["undefined"]["ci95"] = no_se;
        q["unit"] = f.extra[e].unit;
        q["at_bound"] = static_cast<bool>(ef.fit.at_bound[static_cast<std::size_t>(p) + e]);
        params[f.extra[e].name] = q;
      }
      rj["parameters"] = params;
      Json fp = Json::object();
      for (std::size_t j = 0; j < factors.size(); ++j) fp[s.factors[factors[j]].name] = ef.point[factors[j]];
      rj["factors"] = fp;
      if (o.cross_validation) {
        if (!cv_base) cv_base = cross_validate({}, bf);
        const auto cv = cross_validate(f.extra, ef);
        rj["cv_rms"] = opt(cv.cv_rms);
        rj["cv_rms_base"] = opt(cv_base->cv_rms);
        rj["cv_error_ratio"] =
            cv.cv_rms && cv_base->cv_rms && *cv_base->cv_rms > 0 ? Json(*cv.cv_rms / *cv_base->cv_rms) : Json(nullptr);
        if (!cv.note.empty()) rj["cv_note"] = cv.note;
      }
      const bool significant = lr.p_value && *lr.p_value < o.alpha && ic.bic - ic_base.bic < -2;
      rj["significant"] = significant;
      rj["within_noise_after"] = after.p_value && *after.p_value >= o.explained_p;
      if (significant && ef.fit.chi2 < best_chi2) best = idx, best_chi2 = ef.fit.chi2;
    } catch (const Error& e) {
      rj["refit_error"] = e.what();
    }
    refit_json[idx] = rj;
  }
  for (std::size_t idx : order) {
    const Candidate& c = cands[idx];
    Json j = {{"effect", c.name}, {"description", c.description}, {"testable", c.testable}};
    Json used = Json::array();
    for (std::size_t k : c.kept) used.push_back(c.params[k].name);
    j["tested_parameters"] = used;
    if (c.testable) {
      j["lm"] = c.score.lm;
      j["df"] = c.score.q;
      j["score_p"] = c.score.p_value;
      j["score_p_holm"] = c.p_holm;
      j["predicted_chi2_drop"] = c.score.predicted_chi2_drop;
      j["one_step_estimate"] = std::vector<double>(c.score.effect_estimate.data(),
                                                   c.score.effect_estimate.data() + c.score.effect_estimate.size());
    } else {
      j["reason"] = c.reason;
    }
    j["rho2"] = c.rho2;
    j["chi2_before"] = bf.fit.chi2;
    const bool confounded = c.rho2 > o.confounded_rho2 || (!c.testable && !c.kept.empty());
    j["confounded"] = confounded;
    if (confounded) j["suggested_condition"] = suggestion(s, obs, c);
    for (auto it = refit_json[idx].begin(); it != refit_json[idx].end(); ++it) j[it.key()] = it.value();
    list.push_back(j);
  }

  // 4. The verdict.
  std::optional<std::string> follows;
  double follows_p = o.alpha;
  for (const auto& t : cmp.trends)
    if (t.trend.testable && t.p_holm < follows_p) follows = t.name, follows_p = t.p_holm;
  Json verdict;
  // The omnibus χ² test has little power against one specific departure: a model may pass it
  // while its residuals follow a covariate just as an effect predicts. So the model counts as
  // fitting within the noise only when the χ² test passes and no candidate's targeted tests
  // (the Holm-adjusted score test, then the refit's likelihood ratio and ΔBIC) find it.
  // A candidate confounded with the calibrated factors (ρ² above confounded_rho2) moves every
  // condition nearly alike: it cannot overrule a passing χ² test.
  const bool omnibus_within = before.p_value && *before.p_value >= o.alpha;
  const bool within = omnibus_within && (!best || cands[*best].rho2 > o.confounded_rho2);
  const bool explains = best && refit_json[*best].value("within_noise_after", false);
  // Without degrees of freedom there is no χ²/dof and no p: the words say so instead.
  const std::string fit_words = before.ratio && before.p_value
                                    ? "χ²/dof = " + g3(*before.ratio) + ", p = " + g3(*before.p_value)
                                    : "χ² = " + g3(before.chi2) + "; " + before.note;
  if (within) {
    verdict = {{"missing_effect", nullptr}, {"explains_misfit", false}, {"follows_covariate", nullptr}};
    verdict["words"] = "the calibrated model fits the measurements within their noise (" + fit_words +
                       "): no missing effect is indicated";
  } else if (explains) {
    const Candidate& c = cands[*best];
    const auto reads = read_covariates(s, c);
    const Json& rj = refit_json[*best];
    verdict = {{"missing_effect", c.name},
               {"explains_misfit", true},
               {"follows_covariate", !reads.empty() ? Json(reads[0])
                                     : follows      ? Json(*follows)
                                                    : Json(nullptr)}};
    std::string w = omnibus_within ? "the overall fit is within the noise (" + fit_words +
                                         "), but the residuals follow what the missing effect " + c.name +
                                         " predicts (score test Holm p = " + g3(c.p_holm) + ")"
                                   : "the misfit (" + fit_words + ") is explained by the missing effect " + c.name;
    w += ": adding it lowers χ² from " + g3(bf.fit.chi2) + " to " + g3(rj["chi2_after"].get<double>()) + " (" +
         rj["evidence"].get<std::string>() + ")";
    for (auto it = rj["parameters"].begin(); it != rj["parameters"].end(); ++it)
      w += "; " + it.key() + " = " + g3((*it)["value"].get<double>()) + " " + interval((*it)["ci95"]);
    for (std::size_t idx : order)
      if (idx != *best && refit_json[idx].value("significant", false) &&
          refit_json[idx]["chi2_after"].get<double>() < best_chi2 + 2)
        w += "; " + cands[idx].name + " fits almost as well and cannot be told apart with these conditions";
    verdict["words"] = w;
  } else {
    verdict = {{"missing_effect", nullptr},
               {"explains_misfit", false},
               {"follows_covariate", follows ? Json(*follows) : Json(nullptr)}};
    std::string w = "no effect in the library explains the misfit (" + fit_words + ")";
    if (best)
      w += "; the best candidate, " + cands[*best].name + ", lowers χ² from " + g3(bf.fit.chi2) + " to " +
           g3(best_chi2) + " but not to the noise";
    w += follows ? "; the residuals follow " + *follows : "; the residuals follow none of the measured covariates";
    verdict["words"] = w;
  }

  Json out;
  out["format"] = kDiagnosisFormat;
  out["fit_before"] = {
      {"chi2", bf.fit.chi2}, {"dof", n - p}, {"p", opt(before.p_value)}, {"converged", bf.fit.converged}};
  Json fp = Json::object();
  for (std::size_t j = 0; j < factors.size(); ++j) {
    Json q = {{"value", bf.point[factors[j]]}};
    put_statistic(q, "std_error", bf.factor_se[j],
                  "the conditions do not change with this factor at the fit's step, so its standard error is "
                  "undefined");
    fp[s.factors[factors[j]].name] = q;
  }
  out["calibrated_factors"] = fp;
  out["verdict"] = verdict;
  out["candidates"] = list;
  out["comparison"] = comparison_json(cmp);
  out["alpha"] = o.alpha;
  out["fit_step"] = o.relative_step;
  out["stop_below_step"] = o.stop_below_step;
  out["sensitivity_step"] = o.step_fraction;
  return out;
}

}  // namespace ricecal::calibration
