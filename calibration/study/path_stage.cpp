// Path: from the screening centre toward the target along a straight line in
// coded units (Myers, Montgomery & Anderson-Cook, RSM §5.2), one step at a
// time in batches of the runner's width, until the response passes the target
// (or, for maximise/minimise, stops improving), a factor's physical limit is
// in the way, or max_steps are used.
//   steepest: Δx_j = b_j · base_step / |b_base| (doe::steepest_path), base = largest |b|
//   corner:   equal coded steps from the corner the target lies away from to the
//             opposite one (the article's Tables 6 and 12), continued past it if needed
// The table stops at the first step that passes, whatever the batch width, so
// the result is the same on any number of jobs.
#include <algorithm>
#include <cmath>
#include <cstdio>
#include <map>

#include "calibration/analysis/printed_value.hpp"
#include "calibration/error.hpp"
#include "calibration/study/design_runs.hpp"
#include "calibration/study/stages.hpp"
#include "doe/steepest_path.hpp"

namespace ricecal::calibration {

using Json = nlohmann::ordered_json;

namespace {

struct Goal {
  doe::Goal kind;
  double target = 0;
  // Distance of y from what is wanted (smaller is better).
  double miss(double y) const {
    return kind == doe::Goal::maximize ? -y : kind == doe::Goal::minimize ? y : std::abs(y - target);
  }
};

Goal goal_of(const StudyResponse& r) {
  Goal g{r.goal};
  if (r.goal == doe::Goal::in_range) {
    g.kind = doe::Goal::target;
    g.target = 0.5 * (*r.low + *r.high);
  } else if (r.target) {
    g.target = *r.target;
  }
  if (g.kind == doe::Goal::none) g.kind = doe::Goal::target, g.target = r.target.value_or(0);
  return g;
}

}  // namespace

void run_path(const StageSpec& spec, StudyContext& ctx, StudyState& state) {
  const auto& o = std::get<PathOptions>(spec.options);
  const Study& s = ctx.study();
  const ScreeningOutcome& scr = *state.screening;
  PathOutcome out;
  out.response = o.response.empty() ? scr.response : s.response_index(o.response);
  const StudyResponse& resp = s.responses[out.response];
  const Goal goal = goal_of(resp);
  if (resp.goal == doe::Goal::none)
    throw Error("study.schema.102", resp.pointer, "the path follows this response toward its goal: give it a \"goal\"");
  if (!o.factors.empty())
    for (const auto& n : o.factors) out.factors.push_back(s.factor_index(n));
  else
    out.factors = scr.significant;
  const std::size_t k = out.factors.size();
  Eigen::VectorXd b(static_cast<Eigen::Index>(k));
  std::vector<doe::Coding> coding;
  for (std::size_t j = 0; j < k; ++j) {
    b(static_cast<Eigen::Index>(j)) = scr.linear(static_cast<Eigen::Index>(out.factors[j]));
    coding.push_back(scr.coding[out.factors[j]]);
  }
  // Which way: from the screening fit's prediction at the centre.
  const bool ascend =
      goal.kind == doe::Goal::maximize || (goal.kind == doe::Goal::target && scr.intercept < goal.target);
  int corner_n = 0;
  if (o.method == "steepest") {
    doe::SteepestPathOptions po;
    po.base_step = o.base_step;
    po.steps = 1;
    po.descent = !ascend;
    if (!o.base_factor.empty())
      po.base_factor = static_cast<std::size_t>(
          std::find(out.factors.begin(), out.factors.end(), s.factor_index(o.base_factor)) - out.factors.begin());
    doe::Design d;
    try {
      d = doe::steepest_path(b, coding, po);
    } catch (const std::exception& e) {
      throw Error("study.stage.302", spec.pointer, std::string("no steepest path: ") + e.what());
    }
    out.origin = d.coded.row(0).transpose();
    out.delta = d.coded.row(1).transpose() - out.origin;
  } else {
    corner_n = o.corner_steps;
    Eigen::VectorXd to(static_cast<Eigen::Index>(k));
    for (std::size_t j = 0; j < k; ++j) {
      const double bj = b(static_cast<Eigen::Index>(j));
      to(static_cast<Eigen::Index>(j)) = (bj >= 0) == ascend ? 1.0 : -1.0;
    }
    const doe::Design d = doe::corner_path(-to, to, coding, static_cast<std::size_t>(corner_n));
    out.origin = -to;
    out.delta = (d.coded.row(1) - d.coded.row(0)).transpose();
  }

  std::vector<double> base;
  for (const auto& f : s.factors) base.push_back(f.held());
  for (std::size_t j = 0; j < k; ++j) base[out.factors[j]] = s.factors[out.factors[j]].centre();
  auto point_at = [&](int step) {
    return point_from_coded(s, base, out.factors, coding, out.origin + static_cast<double>(step) * out.delta);
  };
  auto inside = [&](const std::vector<double>& p, std::string& why) {
    for (std::size_t j : out.factors) {
      const StudyFactor& f = s.factors[j];
      if (p[j] < f.limit_low || p[j] > f.limit_high || (f.log && !(p[j] > 0)) || !std::isfinite(p[j])) {
        char b[96];
        std::snprintf(b, sizeof b, "%.4g%s%s, outside its limits [%.4g, %.4g]", p[j], f.unit.empty() ? "" : " ",
                      f.unit.c_str(), f.limit_low, f.limit_high);
        why = f.name + " would be " + b;
        return false;
      }
    }
    return true;
  };

  std::map<int, double> y;  // every step evaluated so far (batches may run ahead)
  const int width = std::max(1, ctx.jobs());
  std::string stop_reason;
  auto evaluate = [&](std::vector<int> steps) {
    std::vector<std::vector<double>> pts;
    for (int st : steps) pts.push_back(point_at(st));
    const Evaluation e = ctx.evaluate_common(pts, design_seeds(s), "path");
    for (std::size_t i = 0; i < steps.size(); ++i) y[steps[i]] = e.mean(out.response, i);
  };
  // Evaluate the walk from `from` in direction `dir` until it passes, is blocked or runs out.
  auto walk = [&](int from, int dir, double y_ref) {
    int st = from;
    int used = std::abs(from);
    while (true) {
      if (used > o.max_steps) {
        stop_reason = "max_steps (" + std::to_string(o.max_steps) + ") used";
        return;
      }
      std::vector<int> batch;
      std::string why;
      for (int b2 = 0, t = st; b2 < width && std::abs(t) <= o.max_steps; ++b2, t += dir) {
        if (!inside(point_at(t), why)) break;
        if (!y.count(t)) batch.push_back(t);
      }
      if (batch.empty() && !y.count(st)) {
        inside(point_at(st), why);
        stop_reason = "step " + std::to_string(st) + ": " + why;
        return;
      }
      if (!batch.empty()) evaluate(batch);
      for (; y.count(st); st += dir, ++used) {
        out.steps.push_back(st);
        out.responses.push_back(y[st]);
        const std::size_t n = out.responses.size();
        const bool passed = goal.kind == doe::Goal::target
                                ? (y[st] - goal.target) * (y_ref - goal.target) <= 0
                                : n > 1 && goal.miss(out.responses[n - 1]) > goal.miss(out.responses[n - 2]);
        if (passed) {
          out.reached = true;
          stop_reason = goal.kind == doe::Goal::target ? "passed the target" : "stopped improving";
          return;
        }
        if (used + 1 > o.max_steps) {
          stop_reason = "max_steps (" + std::to_string(o.max_steps) + ") used";
          return;
        }
      }
    }
  };

  if (o.method == "steepest") {
    evaluate({0});
    out.steps.push_back(0);
    out.responses.push_back(y[0]);
    int dir = 1;
    if (goal.kind == doe::Goal::target && (y[0] < goal.target) != ascend) {
      dir = -1;  // the centre run lies on the other side of the target than the screening fit predicted
      state.notes.push_back("path: the centre run gave " + shortest_text(y[0]) + " against the fit's " +
                            shortest_text(scr.intercept) +
                            ", on the other side of the target; the path goes the other way");
    }
    if (goal.kind == doe::Goal::target && y[0] == goal.target) {
      out.reached = true;
      stop_reason = "the centre hits the target";
    } else {
      walk(dir, dir, y[0]);
    }
  } else {
    std::vector<int> all;
    for (int st = 0; st <= corner_n; ++st) all.push_back(st);
    std::string why;
    for (int st : all)
      if (!inside(point_at(st), why))
        throw Error("study.stage.302", spec.pointer, "the corner path leaves the limits: " + why);
    evaluate(all);
    for (int st : all) out.steps.push_back(st), out.responses.push_back(y[st]);
    for (int st = 1; st <= corner_n && !out.reached; ++st)
      if (goal.kind == doe::Goal::target && (y[st] - goal.target) * (y[0] - goal.target) <= 0) out.reached = true;
    if (goal.kind != doe::Goal::target) out.reached = true;
    if (out.reached) {
      stop_reason = "the corner path spans the target";
    } else {
      // Continue past the end that is nearer the target.
      const bool forward = goal.miss(y[corner_n]) <= goal.miss(y[0]);
      state.notes.push_back(std::string("path: the corner path does not span the target; it is continued past its ") +
                            (forward ? "far" : "near") + " end");
      const double y_ref = forward ? y[corner_n] : y[0];
      const std::size_t before = out.steps.size();
      walk(forward ? corner_n + 1 : -1, forward ? 1 : -1, y_ref);
      if (!forward) {
        // Keep the table in step order: the backward steps go first.
        std::vector<int> st(out.steps.begin() + static_cast<long>(before), out.steps.end());
        std::vector<double> rs(out.responses.begin() + static_cast<long>(before), out.responses.end());
        out.steps.resize(before);
        out.responses.resize(before);
        std::reverse(st.begin(), st.end());
        std::reverse(rs.begin(), rs.end());
        out.steps.insert(out.steps.begin(), st.begin(), st.end());
        out.responses.insert(out.responses.begin(), rs.begin(), rs.end());
      }
    }
  }
  std::size_t best = 0;
  for (std::size_t i = 1; i < out.responses.size(); ++i)
    if (goal.miss(out.responses[i]) < goal.miss(out.responses[best])) best = i;
  out.chosen = out.steps[best];

  Json table = Json::array();
  for (std::size_t i = 0; i < out.steps.size(); ++i) {
    const Eigen::VectorXd c = out.origin + static_cast<double>(out.steps[i]) * out.delta;
    table.push_back({{"step", out.steps[i]},
                     {"coded", std::vector<double>(c.data(), c.data() + c.size())},
                     {"actual", point_json(s, point_at(out.steps[i]))},
                     {"response", out.responses[i]},
                     {"chosen", out.steps[i] == out.chosen}});
  }
  Json names = Json::array();
  for (std::size_t j : out.factors) names.push_back(s.factors[j].name);
  const auto [lo, hi] = std::minmax_element(out.responses.begin(), out.responses.end());
  Json rec;
  rec["kind"] = "path";
  rec["pointer"] = spec.pointer;
  rec["method"] = o.method;
  rec["direction"] = ascend ? "ascent" : "descent";
  rec["response"] = resp.name;
  if (goal.kind == doe::Goal::target) rec["target"] = goal.target;
  rec["factors"] = names;
  rec["delta_coded"] = std::vector<double>(out.delta.data(), out.delta.data() + out.delta.size());
  rec["steps"] = table;
  rec["chosen_step"] = out.chosen;
  rec["reached"] = out.reached;
  rec["stop"] = stop_reason;
  state.reachability.push_back({{"stage", "path"},
                                {"reached", out.reached},
                                {"response", resp.name},
                                {"target", goal.kind == doe::Goal::target ? Json(goal.target) : Json(nullptr)},
                                {"range", {*lo, *hi}},
                                {"why", stop_reason}});
  state.stages.push_back(rec);
  state.path = std::move(out);
}

}  // namespace ricecal::calibration
