// Screening: a two-level design over every factor (Plackett-Burman by default,
// as the article's Tables 4 and 10), the linear fit with its Type III ANOVA,
// each factor's effect (the response change from its low to its high level,
// 2·b in coded units) with t and p, the significant factors, and the seed
// scatter at the centre so effects can be read against the noise of one run.
#include <algorithm>
#include <cmath>

#include "calibration/analysis/atomic_write.hpp"
#include "calibration/analysis/printed_value.hpp"
#include "calibration/analysis/result_json.hpp"
#include "calibration/error.hpp"
#include "calibration/study/design_runs.hpp"
#include "calibration/study/stages.hpp"
#include "doe/factorial.hpp"
#include "doe/plackett_burman.hpp"

namespace ricecal::calibration {

using Json = nlohmann::ordered_json;

namespace {

doe::Design screening_design(const ScreeningOptions& o, std::vector<doe::Coding> coding, const std::string& where) {
  try {
    if (o.design == "plackett_burman")
      return doe::plackett_burman(std::move(coding), static_cast<std::size_t>(o.runs),
                                  static_cast<std::size_t>(o.centre_points));
    if (o.design == "fractional_factorial")
      return doe::fractional_factorial(std::move(coding), o.generators, static_cast<std::size_t>(o.centre_points));
    return doe::full_factorial(std::move(coding), static_cast<std::size_t>(o.centre_points));
  } catch (const std::exception& e) {
    throw Error("study.schema.104", where, std::string("the screening design cannot be built: ") + e.what());
  }
}

// Seed scatter of every response: pooled over replicated design points, or from
// `n` seeds at the centre when the design has one seed per point.
Json seed_scatter(const ScreeningOptions& o, StudyContext& ctx, const Evaluation& design, std::size_t rows,
                  const std::vector<double>& probe) {
  const Study& s = ctx.study();
  Json out = Json::object();
  if (s.seeds.replicates > 1) {
    for (std::size_t q = 0; q < s.responses.size(); ++q) {
      double ss = 0;
      std::size_t df = 0;
      for (std::size_t p = 0; p < design.points.size(); ++p) {
        ss += std::pow(design.sd(q, p), 2) * static_cast<double>(design.seeds[p].size() - 1);
        df += design.seeds[p].size() - 1;
      }
      const double sd = std::sqrt(ss / static_cast<double>(df));
      out[s.responses[q].name] = {{"sd", sd},
                                  {"from", "replicates"},
                                  {"seeds", s.seeds.replicates},
                                  {"effect_se", 2 * sd / std::sqrt(static_cast<double>(rows))}};
    }
    return out;
  }
  if (o.scatter_seeds < 2) return out;
  std::vector<std::uint64_t> seeds;
  for (int r = 0; r < o.scatter_seeds; ++r) seeds.push_back(s.seeds.base + static_cast<std::uint64_t>(r));
  const Evaluation e = ctx.evaluate_common({probe}, seeds, "screening scatter");
  for (std::size_t q = 0; q < s.responses.size(); ++q) {
    // Round-off of a seed-independent simulator is no scatter.
    const double sd = e.sd(q, 0) > 1e-12 * std::abs(e.mean(q, 0)) ? e.sd(q, 0) : 0.0;
    out[s.responses[q].name] = {{"sd", sd},
                                {"mean", e.mean(q, 0)},
                                {"values", e.values[q][0]},
                                {"from", o.probe.empty() ? "centre seeds" : "seeds at the probe point"},
                                {"seeds", seeds},
                                // An effect is a difference of two means of N/2 runs: se = 2·sd/√N.
                                {"effect_se", 2 * sd / std::sqrt(static_cast<double>(rows))}};
  }
  return out;
}

}  // namespace

void run_screening(const StageSpec& spec, StudyContext& ctx, StudyState& state) {
  const auto& o = std::get<ScreeningOptions>(spec.options);
  const Study& s = ctx.study();
  std::vector<std::size_t> all;
  std::vector<doe::Coding> coding;
  for (std::size_t f = 0; f < s.factors.size(); ++f) {
    all.push_back(f);
    coding.push_back(factor_coding(s.factors[f], s.factors[f].low, s.factors[f].high));
  }
  const doe::Design design = screening_design(o, coding, spec.pointer);
  std::vector<std::vector<double>> points;
  std::vector<double> centre;
  for (const auto& f : s.factors) centre.push_back(f.centre());
  for (std::size_t i = 0; i < design.runs(); ++i)
    points.push_back(point_from_coded(s, centre, all, coding, design.coded.row(static_cast<Eigen::Index>(i))));
  const Evaluation runs = ctx.evaluate(points, design_seeds(s, design.coded), "screening");
  const std::size_t rows = points.size() * static_cast<std::size_t>(s.seeds.replicates);

  const std::size_t q = goal_response(s, o.response);
  const StudyResponse& resp = s.responses[q];
  {
    double lo = INFINITY, hi = -INFINITY;
    for (const auto& p : runs.values[q])
      for (double v : p) lo = std::min(lo, v), hi = std::max(hi, v);
    if (!(hi - lo > 1e-12 * std::max(std::abs(hi), 1e-300)))
      throw Error("study.stage.302", spec.pointer,
                  "the response " + resp.name + " is " + shortest_text(lo) +
                      " at every screening run: no factor changes it inside these ranges. Widen the ranges "
                      "(\"scale\": \"log\" searches orders of magnitude) toward where it changes");
  }
  const AnalyzeFile file =
      analysis_file(s, "screening fit", all, coding, design.coded, runs, "linear", false, 0.10, 1.0 - o.alpha);
  const Analysis analysis = timed_analysis(ctx, file, spec.pointer);
  const doe::Fit& fit = analysis.responses[q].full;

  ScreeningOutcome out;
  out.coding = coding;
  out.response = q;
  out.linear = fit.beta.segment(1, static_cast<Eigen::Index>(s.factors.size()));
  out.intercept = fit.beta(0);
  const double mean = fit.statistics.mean;
  std::vector<double> probe = centre;
  for (const auto& [name, v] : o.probe) probe[s.factor_index(name)] = v;
  const Json scatter = seed_scatter(o, ctx, runs, rows, probe);
  // One factor at a time, the others at the centre: each factor's own effect, which the
  // two-level design mixes with interactions (Plackett-Burman aliasing is partial, not zero).
  std::vector<double> oat_low, oat_high;
  double oat_centre = NAN;
  if (o.one_at_a_time) {
    std::vector<std::vector<double>> pts{probe};
    for (std::size_t f = 0; f < s.factors.size(); ++f) {
      pts.push_back(probe), pts.back()[f] = s.factors[f].low;
      pts.push_back(probe), pts.back()[f] = s.factors[f].high;
    }
    const Evaluation e = ctx.evaluate_common(pts, {s.seeds.base}, "screening one-at-a-time");
    oat_centre = e.mean(q, 0);
    for (std::size_t f = 0; f < s.factors.size(); ++f)
      oat_low.push_back(e.mean(q, 1 + 2 * f)), oat_high.push_back(e.mean(q, 2 + 2 * f));
  }
  const double seed_sd = scatter.contains(resp.name) ? scatter[resp.name]["sd"].get<double>() : 0.0;

  Json effects = Json::array();
  std::vector<std::size_t> order(s.factors.size());
  for (std::size_t f = 0; f < order.size(); ++f) order[f] = f;
  // An exact screening fit (a formula, or a response with no noise: residual at rounding
  // level) leaves t and p undefined; the factors are then ranked by the size of their effect.
  const bool exact_fit = !std::isfinite(fit.coefficients[1].p);
  auto t_of = [&](std::size_t f) {
    const auto& c = fit.coefficients[1 + f];
    return exact_fit ? std::abs(c.estimate) : std::abs(c.t);
  };
  std::stable_sort(order.begin(), order.end(), [&](std::size_t a, std::size_t b) { return t_of(a) > t_of(b); });
  // t critical: the CI half-width over the standard error (the fit's CI level is 1 − alpha).
  const auto& c1 = fit.coefficients[1];
  const double t_crit = c1.std_error > 0 ? (c1.ci_high - c1.estimate) / c1.std_error : NAN;
  // Why t, p and the critical t are undefined when they are (the fit says it in words).
  const std::string no_t =
      !fit.inference_note.empty() ? fit.inference_note : "the standard errors of the screening fit are 0";
  std::vector<std::string> no_effect;
  std::vector<bool> has_effect(s.factors.size(), false);
  for (std::size_t f : order) {
    const auto& c = fit.coefficients[1 + f];
    const double effect = 2 * c.estimate;
    const double pct = mean != 0 ? 100 * effect / std::abs(mean) : NAN;
    Json e = {{"factor", s.factors[f].name}, {"coefficient", c.estimate}, {"effect", effect}};
    put_statistic(e, "effect_pct_of_mean", pct, "the mean response of the screening is 0");
    e["std_error"] = c.std_error;
    put_statistic(e, "t", c.t, no_t);
    put_statistic(e, "p", c.p, no_t);
    e["significant"] = c.p < o.alpha;
    bool none = std::isfinite(pct) && std::abs(pct) < o.no_effect_pct;
    if (o.one_at_a_time) {
      const double change = oat_high[f] - oat_low[f];
      const double change_pct = oat_centre != 0 ? 100 * change / std::abs(oat_centre) : NAN;
      // Either end against the centre, so that pure curvature (same value at both ends) is an effect too.
      const double deviation = std::max(std::abs(oat_high[f] - oat_centre), std::abs(oat_low[f] - oat_centre));
      const double deviation_pct = oat_centre != 0 ? 100 * deviation / std::abs(oat_centre) : NAN;
      none = std::isfinite(deviation_pct) && deviation_pct < o.no_effect_pct;
      // A difference of two single runs scatters by √2 · sd; within 2 of those it is not seen.
      Json oat = {{"low", oat_low[f]}, {"high", oat_high[f]}, {"change", change}};
      const std::string zero_centre = "the response at the probe point is 0";
      put_statistic(oat, "change_pct", change_pct, zero_centre);
      put_statistic(oat, "largest_deviation_pct", deviation_pct, zero_centre);
      oat["within_seed_scatter"] = seed_sd > 0 && deviation < 2 * std::sqrt(2.0) * seed_sd;
      e["one_at_a_time"] = oat;
    }
    e["no_effect"] = none;
    if (none) no_effect.push_back(s.factors[f].name);
    has_effect[f] = !none && std::isfinite(pct) && std::abs(pct) >= o.no_effect_pct;
    effects.push_back(e);
  }
  if (!o.significant.empty()) {
    for (const auto& n : o.significant) out.significant.push_back(s.factor_index(n));
    state.notes.push_back("screening: significant factors given by the study (" + std::to_string(o.significant.size()) +
                          "), not chosen by p-value");
  } else if (exact_fit) {
    for (std::size_t f : order)
      if (has_effect[f] && static_cast<int>(out.significant.size()) < o.max_significant) out.significant.push_back(f);
    state.notes.push_back(
        "screening: the linear fit is exact (residual at rounding level), so t and p are undefined; "
        "the factors with an effect of " +
        shortest_text(o.no_effect_pct) + " % of the mean or more are carried on, largest first");
    if (out.significant.empty()) out.significant.push_back(order.front());
  } else {
    for (std::size_t f : order)
      if (fit.coefficients[1 + f].p < o.alpha && static_cast<int>(out.significant.size()) < o.max_significant)
        out.significant.push_back(f);
    std::size_t beyond = 0;
    for (std::size_t f : order)
      if (fit.coefficients[1 + f].p < o.alpha) ++beyond;
    if (beyond > out.significant.size())
      state.notes.push_back("screening: " + std::to_string(beyond) + " factors are significant at alpha " +
                            shortest_text(o.alpha) + "; the " + std::to_string(out.significant.size()) +
                            " with the largest |t| are carried on (max_significant)");
    if (out.significant.empty()) {
      out.significant.push_back(order.front());
      state.notes.push_back("screening: no factor is significant at alpha " + shortest_text(o.alpha) +
                            "; the one with the largest |t| (" + s.factors[order.front()].name + ") is carried on");
    }
  }
  Json sig = Json::array();
  for (std::size_t f : out.significant) sig.push_back(s.factors[f].name);

  Json rec;
  rec["kind"] = "screening";
  rec["pointer"] = spec.pointer;
  rec["design"] = {
      {"kind", design.kind}, {"runs", design.runs()}, {"centre_points", design.centre_points}, {"notes", design.notes}};
  rec["response"] = resp.name;
  rec["alpha"] = o.alpha;
  put_statistic(rec, "t_critical", t_crit, no_t);
  rec["table"] = design_table(s, all, design.coded, runs, analysis);
  rec["effects"] = effects;
  rec["seed_scatter"] = scatter;
  rec["significant"] = sig;
  rec["no_effect"] = no_effect;
  rec["no_effect_from"] = o.one_at_a_time ? "one_at_a_time" : "design";
  if (o.one_at_a_time) rec["one_at_a_time_centre"] = oat_centre;
  rec["probe_point"] = point_json(s, probe);
  rec["probe_is_centre"] = o.probe.empty();
  rec["no_effect_pct"] = o.no_effect_pct;
  rec["analysis"] = result_json(file, analysis);
  state.stages.push_back(rec);
  state.screening = std::move(out);
}

}  // namespace ricecal::calibration
