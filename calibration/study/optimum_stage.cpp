// Optimum: Derringer-Suich desirability toward every response's goal on the
// surface's final (reduced) models, maximised by NLopt from every design point
// plus random starts (doe::optimize, through calibration/analysis so the
// result JSON is `analyze --json`'s). The best solution, with prediction
// intervals, is the calibrated point; one on the region's boundary is flagged.
#include <cmath>

#include "calibration/analysis/printed_value.hpp"
#include "calibration/analysis/result_json.hpp"
#include "calibration/error.hpp"
#include "calibration/study/design_runs.hpp"
#include "calibration/study/reachability.hpp"
#include "calibration/study/stages.hpp"

namespace ricecal::calibration {

using Json = nlohmann::ordered_json;

void run_optimum(const StageSpec& spec, StudyContext& ctx, StudyState& state) {
  const auto& o = std::get<OptimumOptions>(spec.options);
  const Study& s = ctx.study();
  const SurfaceOutcome& surf = *state.surface;
  AnalyzeFile file = surf.file;
  file.title = "surface optimum";
  file.options.fit().confidence = o.confidence;
  file.optimizer.seed = o.seed;
  file.optimizer.random_starts = static_cast<std::size_t>(o.random_starts);
  file.optimizer.max_solutions = static_cast<std::size_t>(o.max_solutions);
  for (std::size_t q = 0; q < s.responses.size(); ++q) {
    const StudyResponse& r = s.responses[q];
    if (r.goal == doe::Goal::none) continue;
    GoalSpec g;
    g.response = r.name;
    g.goal = r.goal;
    g.target = r.target;
    g.low = r.low;
    g.high = r.high;
    g.weight_lower = r.weight_lower;
    g.weight_upper = r.weight_upper;
    g.importance = r.importance;
    g.measured = r.measured;
    // Design-Expert's limits for maximise/minimise are the observed range, so every prediction
    // beyond the best run has d = 1 and the optimum is not unique. The study wants the model's
    // own best: the limit is the surface's reachable extreme in its region.
    if ((r.goal == doe::Goal::minimize && !r.low) || (r.goal == doe::Goal::maximize && !r.high)) {
      const auto t0 = std::chrono::steady_clock::now();
      const ReachableRange rr = reachable_range(surf.analysis.responses[q].final_fit(), 0.0);
      ctx.timing().statistics += seconds_since(t0);
      if (r.goal == doe::Goal::minimize)
        g.low = rr.low;
      else
        g.high = rr.high;
      double lo = INFINITY, hi = -INFINITY;
      for (double v : surf.file.responses[q].values) lo = std::min(lo, v), hi = std::max(hi, v);
      if (r.goal == doe::Goal::minimize)
        g.high = std::max(hi, rr.low + 1e-12 * std::max(1.0, std::abs(rr.low)));
      else
        g.low = std::min(lo, rr.high - 1e-12 * std::max(1.0, std::abs(rr.high)));
      state.notes.push_back(
          "optimum: the " + std::string(r.goal == doe::Goal::minimize ? "lower" : "upper") + " limit of " + r.name +
          "'s desirability is the surface's own extreme in the region, " +
          shortest_text(r.goal == doe::Goal::minimize ? rr.low : rr.high) +
          " (Design-Expert's default, the best run, makes every better prediction equally desirable)");
    }
    file.goals.push_back(g);
  }
  const Analysis a = timed_analysis(ctx, file, spec.pointer);
  if (!a.optimum || a.optimum->solutions.empty())
    throw Error("study.stage.302", spec.pointer, "the optimiser found no solution on the surface");
  const doe::Solution& best = a.optimum->solutions.front();
  PointOutcome p;
  p.from = "optimum";
  p.point = point_from_coded(s, surf.base, surf.factors, surf.coding, best.coded);
  const Json full = result_json(file, a);
  // The best solution's predictions as the result gives them: mean, prediction interval
  // (null beside its reason where the surface leaves it undefined) and desirability.
  p.predicted = full["optimum"]["predicted"];
  const bool boundary = best.coded.cwiseAbs().maxCoeff() > 0.999;
  Json rec;
  rec["kind"] = "optimum";
  rec["pointer"] = spec.pointer;
  rec["point"] = point_json(s, p.point);
  rec["predicted"] = p.predicted;
  rec["desirability"] = best.desirability;
  rec["on_boundary"] = boundary;
  rec["flagged"] = !surf.reached;
  rec["optimum"] = full["optimum"];
  rec["solutions"] = full["optimum_solutions"];
  rec["goals"] = full["goals"];
  if (boundary)
    state.notes.push_back("optimum: the best solution lies on the surface region's boundary (a coded setting at ±1)");
  state.stages.push_back(rec);
  state.optimum = std::move(p);
}

}  // namespace ricecal::calibration
