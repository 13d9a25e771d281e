#include "calibration/diagnosis/diagnosis.hpp"

#include <algorithm>
#include <cmath>

#include "calibration/analysis/atomic_write.hpp"
#include "calibration/diagnosis/detail/diagnosis_words.hpp"
#include "calibration/diagnosis/discriminating_conditions.hpp"
#include "calibration/diagnosis/effect_refit.hpp"
#include "calibration/diagnosis/model_comparison.hpp"
#include "calibration/error.hpp"
#include "doe/chi_bar_squared.hpp"
#include "doe/model_selection.hpp"
#include "doe/non_nested.hpp"

namespace ricecal::calibration {

using Json = nlohmann::ordered_json;
using detail::g3;
using detail::interval;

namespace {

Json opt(const std::optional<double>& v) { return v ? Json(*v) : Json(nullptr); }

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

// One candidate's row of a round: its score test, confounding and refit.
Json candidate_json(const Study& s, const std::vector<Observation>& obs, const Candidate& c, const ModelFit& m,
                    const Json& refit, double confounded_rho2) {
  Json j = {{"effect", c.name}, {"description", c.description}, {"testable", c.testable}};
  Json used = Json::array();
  for (std::size_t k : c.kept) used.push_back(c.params[k].name);
  j["tested_parameters"] = used;
  if (c.testable) {
    Json one_sided = Json::array();
    for (std::size_t u : c.tested)
      if (c.boundary[c.kept[u]] != 0) one_sided.push_back(c.params[c.kept[u]].name);
    j["lm"] = c.score.lm;
    j["df"] = static_cast<int>(c.tested.size());
    j["one_sided"] = one_sided;  // parameters absent at an end of their range: χ̄² mixture
    j["score_p"] = c.p;
    j["score_p_holm"] = c.p_holm;
    j["predicted_chi2_drop"] = c.tested.empty() ? 0.0 : c.score.predicted_chi2_drop;
    // In the parameters' own units (a top-boundary parameter's column is ∂/∂(−γ)).
    std::vector<double> est;
    for (std::size_t u = 0; u < c.tested.size() && u < static_cast<std::size_t>(c.score.effect_estimate.size()); ++u)
      est.push_back((c.boundary[c.kept[c.tested[u]]] == -1 ? -1.0 : 1.0) *
                    c.score.effect_estimate(static_cast<Eigen::Index>(u)));
    j["one_step_estimate"] = est;
  } else {
    j["reason"] = c.reason;
  }
  j["rho2"] = c.rho2;
  j["chi2_before"] = m.chi2();
  const bool confounded = c.rho2 > confounded_rho2 || (!c.testable && !c.kept.empty());
  j["confounded"] = confounded;
  if (confounded) j["suggested_condition"] = suggestion(s, obs, c);
  for (auto it = refit.begin(); it != refit.end(); ++it) j[it.key()] = it.value();
  return j;
}

// −½ z*² per condition: each condition's log-likelihood contribution (constants dropped).
Eigen::VectorXd log_likelihoods(const ModelFit& m) { return -0.5 * m.fit.fit.residuals.array().square().matrix(); }

std::string names_or(const std::vector<std::string>& v, const char* word) {
  std::string out;
  for (std::size_t i = 0; i < v.size(); ++i)
    out += (i == 0 ? "" : i + 1 == v.size() ? std::string(" ") + word + " " : ", ") + v[i];
  return out;
}

}  // namespace

Json diagnose_conditions(StudyContext& ctx, const std::vector<Observation>& measured,
                         const std::vector<std::size_t>& factors, const std::vector<double>& start,
                         const DiagnoseOptions& o) {
  const Study& s = ctx.study();
  const int n = static_cast<int>(measured.size()), p = static_cast<int>(factors.size());
  if (n <= p)
    throw Error("study.stage.302", "/measurements",
                "a diagnosis needs more measured conditions (" + std::to_string(n) + ") than calibrated factors (" +
                    std::to_string(p) + ")");
  // Seeds per condition decided at the start (a seed-dependent test: kConditionSeeds), kept
  // by every refit; the model's scatter there gives σ and the t's df of every fit below.
  std::vector<Observation> decided = measured;
  decide_condition_seeds(ctx, decided, start);
  const auto seeds = condition_seeds(s);
  const auto at_start = model_at_conditions(ctx, decided, {start}, {}, seeds, "diagnose");
  const std::vector<Observation> obs = with_model_scatter(decided, at_start[0]);

  // 1. The base fit to every condition, on the specimen-adjusted χ² (model_comparison.hpp): a
  // condition's SE estimated from 5 specimens makes the plain χ² of a correct model twice too
  // large, and every test below takes that one statistic.
  ConditionFitSpec base;
  base.factors = factors;
  base.base = start;
  base.sigma = observation_sigma(obs, at_start[0]);
  base.seeds = seeds;
  base.specimen_adjusted = true;
  base.options.max_iterations = o.max_iterations;
  base.options.relative_step = o.relative_step;
  base.options.stop_below_step = o.stop_below_step;
  base.stage = "diagnose: base fit";
  ModelFit current{base, fit_to_conditions(ctx, obs, base), {}, {}, {}, {}, start};
  const ModelFit base_model = current;
  const auto at_fit = model_at_conditions(ctx, obs, {current.fit.point}, {}, seeds, "diagnose");
  const Comparison cmp = compare_conditions(s, obs, at_fit[0], p);
  const doe::GoodnessOfFit before = doe::chi2_goodness_of_fit(current.chi2(), n - p);

  // 2-3. Forward selection over the effects: score every remaining candidate on the current
  // model's residuals, refit the strongest, keep the best significant one (lowest BIC), repeat.
  std::vector<Candidate> all = list_candidates(ctx, obs);
  const RefitOptions ro{o.alpha, o.cross_validation};
  std::optional<doe::CrossValidation> cv_current;
  Json first_round = Json::array(), rounds = Json::array(), kept = Json::array();
  std::vector<Refit> kept_refits;
  std::vector<std::string> ambiguous, scatter_vetoed;
  std::vector<std::string> scatter_veto_words;
  Json ambiguity = Json::object();
  bool within = false;
  for (int round = 0; round < o.max_effects; ++round) {
    std::vector<Candidate> pool;
    for (const auto& c : all)
      if (std::find(current.effects.begin(), current.effects.end(), c.name) == current.effects.end())
        pool.push_back(c);
    if (pool.empty()) break;
    score_candidates(ctx, obs, current, pool, o.step_fraction);
    std::vector<std::size_t> order;
    for (std::size_t i = 0; i < pool.size(); ++i) order.push_back(i);
    std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) {
      if (pool[a].testable != pool[b].testable) return pool[a].testable;
      return pool[a].score.lm > pool[b].score.lm;
    });
    // Refitted: the strongest by score; all of them (up to max_refits) while the model misses
    // the measurements beyond their noise. With a large misfit the score test, a local test
    // at the model's residuals, loses power on the adjusted χ² (a condition far off has a
    // small slope dz*/dz), while the refit's likelihood ratio sees the whole drop. The
    // likelihood ratios of a round are then Holm-adjusted over the refitted candidates.
    const auto now = doe::chi2_goodness_of_fit(current.chi2(), n - current.parameters());
    const bool misfit = !(now.p_value && *now.p_value >= o.alpha);
    std::vector<std::optional<Refit>> refits(pool.size());
    int tried = 0;
    for (std::size_t idx : order) {
      const Candidate& c = pool[idx];
      if (!c.testable || c.tested.empty() || tried >= o.max_refits) continue;
      if (c.p_holm >= o.alpha && !misfit) continue;
      ++tried;
      if (o.cross_validation && !cv_current) cv_current = cross_validate(ctx, obs, current);
      refits[idx] = refit_candidate(ctx, obs, current, c, ro, cv_current);
    }
    {
      std::vector<double> lr;
      for (const auto& r : refits)
        if (r && r->ok) lr.push_back(r->lr_p.value_or(1.0));
      const auto adj = doe::holm_adjust(lr);
      std::size_t k = 0;
      for (auto& r : refits)
        if (r && r->ok) {
          r->json["lr_p_holm"] = adj[k];
          r->significant = r->significant && adj[k] < o.alpha;
          r->means_significant = r->means_significant && adj[k] < o.alpha;
          r->json["significant"] = r->significant;
          ++k;
        }
    }
    Json table = Json::array();
    for (std::size_t idx : order)
      table.push_back(candidate_json(s, obs, pool[idx], current, refits[idx] ? refits[idx]->json : Json::object(),
                                     o.confounded_rho2));
    if (round == 0) first_round = table;
    Json rj = {{"round", round + 1}, {"model_effects", current.effects}, {"chi2", current.chi2()},
               {"dof", n - current.parameters()}, {"candidates", table}};
    std::optional<std::size_t> best;
    for (std::size_t i = 0; i < pool.size(); ++i)
      if (refits[i] && refits[i]->significant && (!best || refits[i]->joint_delta_bic < refits[*best]->joint_delta_bic))
        best = i;
    // A refit that the means alone would keep but whose scatter got significantly worse: said.
    for (std::size_t i = 0; i < pool.size(); ++i)
      if (refits[i] && refits[i]->means_significant && !refits[i]->significant &&
          std::find(scatter_vetoed.begin(), scatter_vetoed.end(), pool[i].name) == scatter_vetoed.end()) {
        scatter_vetoed.push_back(pool[i].name);
        scatter_veto_words.push_back(refits[i]->json["scatter_words"].get<std::string>());
      }
    if (round == 0) {
      // The omnibus χ² test has little power against one specific departure: a model may pass
      // it while its residuals follow a covariate just as an effect predicts. So the model
      // counts as within the noise only when the χ² test passes and no candidate's targeted
      // tests find it; one confounded with the factors (ρ² above confounded_rho2) moves every
      // condition nearly alike and cannot overrule a passing χ² test.
      within = before.p_value && *before.p_value >= o.alpha && (!best || pool[*best].rho2 > o.confounded_rho2);
      if (within) {
        rounds.push_back(rj);
        break;
      }
    }
    if (!best) {
      rj["added"] = nullptr;
      rounds.push_back(rj);
      break;
    }
    // Honest ambiguity: another significant refit that a test for non-nested models cannot
    // tell from the best (Vuong p ≥ alpha on the per-condition log-likelihoods) with
    // |ΔBIC| < 2 between them. Neither is then named as certain.
    const Refit& b = *refits[*best];
    std::vector<std::size_t> rivals{*best};
    Json rival_tests = Json::array();
    for (std::size_t idx : order) {
      if (idx == *best || !refits[idx] || !refits[idx]->significant) continue;
      const Refit& r = *refits[idx];
      const auto v = doe::vuong_test(log_likelihoods(b.model), log_likelihoods(r.model), b.model.parameters(),
                                     r.model.parameters());
      // On the joint ΔBIC: the scatter evidence can tell apart what the means cannot.
      const double dbic = r.joint_delta_bic - b.joint_delta_bic;
      const bool tied = v.p_value >= o.alpha && std::abs(dbic) < 2;
      rival_tests.push_back({{"effect", pool[idx].name}, {"against", pool[*best].name}, {"vuong_statistic", v.statistic},
                             {"vuong_p", v.p_value}, {"delta_bic", dbic}, {"indistinguishable", tied}});
      if (!v.note.empty()) rival_tests.back()["note"] = v.note;
      if (tied) rivals.push_back(idx);
    }
    if (!rival_tests.empty()) rj["rival_tests"] = rival_tests;
    if (rivals.size() > 1) {
      for (std::size_t idx : rivals) ambiguous.push_back(pool[idx].name);
      ambiguity = {{"round", round + 1}, {"effects", ambiguous}, {"tests", rival_tests}};
      Json fits = Json::array();
      for (std::size_t idx : rivals)
        fits.push_back({{"effect", pool[idx].name},
                        {"chi2_after", refits[idx]->model.chi2()},
                        {"delta_bic", refits[idx]->delta_bic},
                        {"within_noise_after", refits[idx]->within_noise},
                        {"parameters", refits[idx]->json["parameters"]}});
      ambiguity["fits"] = fits;
      // The conditions that would tell them apart, from the rivals' fitted models.
      std::vector<const ModelFit*> models;
      for (std::size_t idx : rivals) models.push_back(&refits[idx]->model);
      ambiguity["discriminating_conditions"] =
          discriminating_conditions(ctx, obs, models, ambiguous, o.discriminating_conditions);
      rj["added"] = nullptr;
      rounds.push_back(rj);
      break;
    }
    rj["added"] = pool[*best].name;
    rounds.push_back(rj);
    Json entry = {{"effect", pool[*best].name},
                  {"round", round + 1},
                  {"chi2_before", current.chi2()},
                  {"chi2_after", b.model.chi2()},
                  {"dof_after", n - b.model.parameters()},
                  {"p_after", opt(b.p_after)},
                  {"kept_by",
                   {{"score_p_holm", pool[*best].p_holm},
                    {"lr_p", opt(b.lr_p)},
                    {"lr_p_holm", b.json["lr_p_holm"]},
                    {"lr_null", b.json["lr_null"]},
                    {"delta_bic", b.delta_bic},
                    {"joint_delta_bic", b.joint_delta_bic},
                    {"scatter_chi2_before", b.scatter.applies ? Json(b.scatter.chi2_before) : Json(nullptr)},
                    {"scatter_chi2_after", b.scatter.applies ? Json(b.scatter.chi2_after) : Json(nullptr)},
                    {"scatter_dof", b.scatter.dof},
                    {"cv_error_ratio", opt(b.cv_ratio)}}}};
    kept.push_back(entry);
    kept_refits.push_back(b);
    current = b.model;
    cv_current.reset();
    if (b.within_noise) break;
  }

  // Backward check: every kept effect must still earn its place beside the others (the
  // likelihood ratio of the model without it, same α); the weakest that does not is dropped,
  // then the check repeats.
  while (current.effects.size() >= 2) {
    std::optional<std::size_t> weakest;
    double weakest_p = -1;
    std::vector<ModelFit> without(current.effects.size());
    for (std::size_t e = 0; e < current.effects.size(); ++e) {
      ModelFit w = current;
      w.spec.extra.clear();
      w.effect_of.clear(), w.boundary.clear(), w.absent.clear();
      w.effects.erase(w.effects.begin() + static_cast<std::ptrdiff_t>(e));
      int q = 0, qb = 0;
      for (std::size_t x = 0; x < current.spec.extra.size(); ++x) {
        if (current.effect_of[x] == e) {
          ++q, qb += current.boundary[x];
          continue;
        }
        ExtraParameter ep = current.spec.extra[x];
        ep.start = current.fit.extra_values[x];
        w.spec.extra.push_back(ep);
        w.effect_of.push_back(current.effect_of[x] - (current.effect_of[x] > e ? 1 : 0));
        w.boundary.push_back(current.boundary[x]);
        w.absent.push_back(current.absent[x]);
      }
      w.spec.base = current.fit.point;
      w.spec.stage = "diagnose: backward check without " + current.effects[e];
      double pv = 0;
      try {
        w.fit = fit_to_conditions(ctx, obs, w.spec);
        pv = doe::chi_bar_squared_p(std::max(0.0, w.chi2() - current.chi2()), q - qb, qb);
      } catch (const Error&) {
        pv = 0;  // the model without it cannot be fitted: it stays
      }
      for (auto& k : kept)
        if (k["effect"] == current.effects[e])
          k["backward_check"] = {{"chi2_without", w.fit.fit.residuals.size() ? Json(w.chi2()) : Json(nullptr)},
                                 {"lr_p", pv},
                                 {"kept", pv < o.alpha}};
      if (pv >= o.alpha && pv > weakest_p) weakest = e, weakest_p = pv;
      without[e] = std::move(w);
    }
    if (!weakest) break;
    const std::string gone = current.effects[*weakest];
    for (auto it = kept.begin(); it != kept.end(); ++it)
      if ((*it)["effect"] == gone) {
        kept.erase(it);
        break;
      }
    current = std::move(without[*weakest]);
  }

  // The kept effects' parameters at the final joint fit, with their intervals.
  const auto after_all = doe::chi2_goodness_of_fit(current.chi2(), n - current.parameters());
  const bool final_within = after_all.p_value && *after_all.p_value >= o.alpha;
  for (auto& k : kept) {
    std::size_t e = 0;
    while (current.effects[e] != k["effect"].get<std::string>()) ++e;
    std::size_t first = 0, count = 0;
    for (std::size_t x = 0; x < current.effect_of.size(); ++x)
      if (current.effect_of[x] == e) {
        if (count == 0) first = x;
        ++count;
      }
    k["parameters"] = parameter_json(current, first, count, n);
    k["interval_rule"] = interval_rule(current.chi2(), n - current.parameters());
  }

  // 4. The verdict.
  std::optional<std::string> follows;
  double follows_p = o.alpha;
  for (const auto& t : cmp.trends)
    if (t.trend.testable && t.p_holm < follows_p) follows = t.name, follows_p = t.p_holm;
  const bool omnibus_within = before.p_value && *before.p_value >= o.alpha;
  // Without degrees of freedom there is no χ²/dof and no p: the words say so instead.
  const std::string fit_words = before.ratio && before.p_value
                                    ? "χ²/dof = " + g3(*before.ratio) + ", p = " + g3(*before.p_value)
                                    : "χ² = " + g3(before.chi2) + "; " + before.note;
  Json verdict;
  std::vector<std::string> named;
  for (const auto& k : kept) named.push_back(k["effect"].get<std::string>());
  std::optional<std::string> reads_first;
  for (const auto& c : all)
    if (!named.empty() && c.name == named[0]) {
      const auto r = read_covariates(s, c);
      if (!r.empty()) reads_first = r[0];
    }
  verdict["missing_effect"] = named.empty() ? Json(nullptr) : Json(named[0]);
  verdict["missing_effects"] = kept;
  verdict["explains_misfit"] = !within && !named.empty() && final_within && ambiguous.empty();
  verdict["ambiguous_with"] = ambiguous.empty() ? Json(nullptr) : Json(ambiguous);
  verdict["next_effect"] = nullptr;
  verdict["discriminating_conditions"] =
      ambiguity.contains("discriminating_conditions") ? ambiguity["discriminating_conditions"] : Json(nullptr);
  verdict["follows_covariate"] = reads_first ? Json(*reads_first) : follows ? Json(*follows) : Json(nullptr);
  auto params_words = [&](const Json& k) {
    std::string w;
    for (auto it = k["parameters"].begin(); it != k["parameters"].end(); ++it)
      w += "; " + it.key() + " = " + g3((*it)["value"].get<double>()) + " " + interval((*it)["ci95"]);
    return w;
  };
  auto chain_words = [&] {
    std::string w = "adding " + named[0] + " lowers χ² from " + g3(kept[0]["chi2_before"].get<double>()) + " to " +
                    g3(kept[0]["chi2_after"].get<double>());
    for (std::size_t i = 1; i < kept.size(); ++i)
      w += ", then " + named[i] + " to " + g3(kept[i]["chi2_after"].get<double>());
    if (kept.size() > 1 && std::abs(current.chi2() - kept.back()["chi2_after"].get<double>()) > 1e-9)
      w += " (" + g3(current.chi2()) + " after the backward check)";
    for (const auto& k : kept) w += params_words(k);
    return w;
  };
  std::string w;
  if (within) {
    verdict["follows_covariate"] = nullptr;
    w = "the calibrated model fits the measurements within their noise (" + fit_words +
        "): no missing effect is indicated";
  } else if (!ambiguous.empty()) {
    if (!named.empty()) w = "the misfit (" + fit_words + ") is explained in part by " + names_or(named, "and") + " (" + chain_words() + "); beyond it, ";
    w += names_or(ambiguous, "or") + ": these conditions cannot tell them apart (";
    std::string fits;
    for (const auto& f : ambiguity["fits"])
      fits += (fits.empty() ? "" : ", ") + f["effect"].get<std::string>() + " χ² " + g3(f["chi2_after"].get<double>());
    std::string vp;
    for (const auto& t : ambiguity["tests"])
      if (t["indistinguishable"].get<bool>()) vp += (vp.empty() ? "" : ", ") + std::string("Vuong p = ") + g3(t["vuong_p"].get<double>()) + ", ΔBIC = " + g3(t["delta_bic"].get<double>());
    w += fits + "; " + vp + ")";
    const Json& dc = verdict["discriminating_conditions"];
    if (dc.is_array() && !dc.empty()) {
      std::string at;
      for (auto it = dc[0]["covariates"].begin(); it != dc[0]["covariates"].end(); ++it)
        at += (at.empty() ? "" : ", ") + it.key() + " = " + g3(it->get<double>());
      w += "; measure at " + at + " (predicted " + g3(dc[0]["separation_se"].get<double>()) +
           " standard errors apart) and the other discriminating conditions, then diagnose again";
    } else {
      w += "; measure conditions that separate them";
    }
  } else if (!named.empty() && final_within) {
    w = omnibus_within ? "the overall fit is within the noise (" + fit_words +
                             "), but the residuals follow what the missing effect " + named[0] +
                             " predicts (score test Holm p = " + g3(kept[0]["kept_by"]["score_p_holm"].get<double>()) + ")"
        : named.size() == 1 ? "the misfit (" + fit_words + ") is explained by the missing effect " + named[0]
                            : "the misfit (" + fit_words + ") is explained by the missing effects " + names_or(named, "and") + ", added in this order";
    w += ": " + chain_words() + " (" + kept_refits[0].json["evidence"].get<std::string>() + ")";
  } else if (!named.empty()) {
    verdict["next_effect"] = named[0];
    w = "add " + names_or(named, "and") + " first, then diagnose again: " + chain_words() +
        ", but not to the noise (p = " + (after_all.p_value ? g3(*after_all.p_value) : std::string("undefined")) +
        ") and no other effect in the library is significant on the residuals yet";
    w += follows ? "; before, the residuals followed " + *follows : "";
  } else {
    w = "no effect in the library explains the misfit (" + fit_words + ")";
    w += follows ? "; the residuals follow " + *follows : "; the residuals follow none of the measured covariates";
  }
  verdict["scatter_vetoed"] = scatter_vetoed;
  for (const auto& sw : scatter_veto_words) w += "; " + sw;
  verdict["words"] = w;

  Json out;
  out["format"] = kDiagnosisFormat;
  out["fit_before"] = {{"chi2", base_model.chi2()},
                       {"chi2_raw", specimen_unadjusted_z(base_model.fit.fit.residuals, obs).squaredNorm()},
                       {"dof", n - p},
                       {"p", opt(before.p_value)},
                       {"converged", base_model.fit.fit.converged}};
  Json fp = Json::object();
  for (std::size_t j = 0; j < factors.size(); ++j) {
    Json q = {{"value", base_model.fit.point[factors[j]]}};
    put_statistic(q, "std_error", base_model.fit.factor_se[j],
                  "the conditions do not change with this factor at the fit's step, so its standard error is "
                  "undefined");
    fp[s.factors[factors[j]].name] = q;
  }
  out["calibrated_factors"] = fp;
  out["fit_after"] = {{"effects", current.effects},
                      {"chi2", current.chi2()},
                      {"dof", n - current.parameters()},
                      {"p", opt(after_all.p_value)}};
  out["verdict"] = verdict;
  out["candidates"] = first_round;
  out["selection"] = rounds;
  if (!ambiguous.empty()) out["ambiguity"] = ambiguity;
  out["comparison"] = comparison_json(cmp);
  out["seeds"] = seeds_json(obs);
  out["alpha"] = o.alpha;
  out["statistic"] =
      "specimen-adjusted chi2 (each z through its Student t, n - 1 df or the Welch-Satterthwaite df with seed scatter, "
      "to the normal quantile)";
  out["scatter_rule"] =
      "log-variance chi2 of specimen sd against model seed sd (scatter_chi2_before/after) added to delta BIC "
      "(joint_delta_bic) where both are estimated; a refit whose scatter chi2 grows beyond chi2_{1-alpha}(1) is not "
      "kept";
  out["fit_step"] = o.relative_step;
  out["stop_below_step"] = o.stop_below_step;
  out["sensitivity_step"] = o.step_fraction;
  return out;
}

}  // namespace ricecal::calibration
