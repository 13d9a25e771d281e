#include "calibration/study/study_result.hpp"

#include <cmath>

#include "calibration/study/responses_at_calibration.hpp"
#include "calibration/study/identifiability_record.hpp"

namespace ricecal::calibration {

using Json = nlohmann::ordered_json;

namespace {

Json finite_or_null(double v) { return std::isfinite(v) ? Json(v) : Json(nullptr); }

const char* goal_name(doe::Goal g) {
  switch (g) {
    case doe::Goal::target: return "target";
    case doe::Goal::maximize: return "maximize";
    case doe::Goal::minimize: return "minimize";
    case doe::Goal::in_range: return "in_range";
    case doe::Goal::none: return "none";
  }
  return "none";
}

// What the responses determine at the calibrated point: the least-squares fit's record when
// the point comes from it, else the surface's gradients at the optimum (null without either).
Json identifiability(const Study& s, const StudyState& st) {
  const PointOutcome* p = st.verified ? &*st.verified : st.least_squares ? &*st.least_squares : nullptr;
  if (p && p->from == "least_squares")
    for (auto it = st.stages.rbegin(); it != st.stages.rend(); ++it)
      if ((*it)["kind"] == "least_squares" && it->contains("identifiability")) return (*it)["identifiability"];
  return surface_identifiability(s, st);
}

// The calibrated point beside the published values; which factors the study varied, and
// which of them the responses determine.
Json calibration_summary(const Study& s, const StudyState& st, const Json& ident) {
  const PointOutcome* p = st.verified        ? &*st.verified
                          : st.least_squares ? &*st.least_squares
                          : st.optimum       ? &*st.optimum
                                             : nullptr;
  Json out;
  out["from"] = p ? p->from : "none";
  if (!p) return out;
  std::vector<bool> varied(s.factors.size(), false), no_effect(s.factors.size(), false);
  if (st.surface)
    for (std::size_t f : st.surface->factors) varied[f] = true;
  for (const auto& stage : st.stages)
    if (stage["kind"] == "screening")
      for (const auto& n : stage["no_effect"]) no_effect[s.factor_index(n.get<std::string>())] = true;
  Json factors = Json::array();
  for (std::size_t f = 0; f < s.factors.size(); ++f) {
    const StudyFactor& fac = s.factors[f];
    Json j = {{"name", fac.name},
              {"unit", fac.unit},
              {"value", p->point[f]},
              {"varied", varied[f]},
              {"no_effect", no_effect[f]}};
    if (fac.article) {
      j["article"] = *fac.article;
      j["ratio_to_article"] = p->point[f] / *fac.article;
    }
    if (ident.is_object() && ident["identified"].contains(fac.name)) {
      j["varied"] = true;  // fitted by the least-squares stage even without a surface
      j["identified"] = ident["identified"][fac.name];
    }
    factors.push_back(j);
  }
  out["factors"] = factors;
  out["flagged"] = st.surface && !st.surface->reached;
  return out;
}

}  // namespace

Json study_result(const Study& s, const StudyState& st, const StudyContext& ctx, const std::string& status,
                  const std::string& error, double wall) {
  Json r;
  r["format"] = "ricecal-study-result/1";
  r["ricecal_version"] = RICECAL_VERSION;
  r["status"] = status;
  if (!error.empty()) r["error"] = error;
  r["study_file"] = s.file;
  r["title"] = s.title;
  r["description"] = s.description;
  Json sims = Json::array();
  for (std::size_t t = 0; t < s.tests.size(); ++t)
    sims.push_back({{"name", s.tests[t].name},
                    {"spec", s.tests[t].spec},
                    {"identity", ctx.identity(t)},
                    {"settings_file", s.tests[t].settings_file}});
  r["simulators"] = sims;
  Json factors = Json::array();
  for (const auto& f : s.factors) {
    Json j = {{"name", f.name},
              {"label", f.label},
              {"unit", f.unit},
              {"low", f.low},
              {"high", f.high},
              {"scale", f.log ? "log" : "linear"},
              {"settings", f.settings},
              {"to_setting", f.to_setting},
              {"limits", {finite_or_null(f.limit_low), finite_or_null(f.limit_high)}},
              {"held", f.held()}};
    if (!std::isfinite(f.limit_low) || !std::isfinite(f.limit_high))
      j["undefined"]["limits"] = std::string("null where the factor has no limit on that side (") +
                                 (std::isfinite(f.limit_low) ? "above" : std::isfinite(f.limit_high) ? "below" : "either side") +
                                 "): the path and the fits may move it without bound there; give \"limits\" to bound it";
    if (f.article) j["article"] = *f.article;
    factors.push_back(j);
  }
  r["factors"] = factors;
  Json responses = Json::array();
  for (const auto& q : s.responses) {
    Json j = {{"name", q.name}, {"key", q.key},     {"test", q.test},
              {"unit", q.unit}, {"label", q.label}, {"goal", goal_name(q.goal)}};
    if (q.target) j["target"] = *q.target;
    if (q.low) j["low"] = *q.low;
    if (q.high) j["high"] = *q.high;
    if (q.measured) {
      Json m = {{"mean", q.measured->mean}, {"source", q.measured->source}};
      if (q.measured->sd) m["sd"] = *q.measured->sd;
      if (q.measured->n) m["n"] = *q.measured->n;
      j["measured"] = m;
    }
    responses.push_back(j);
  }
  r["responses"] = responses;
  r["seeds"] = {{"base", s.seeds.base}, {"replicates", s.seeds.replicates}};
  r["stages"] = st.stages;
  r["reachability"] = st.reachability;
  // The runs' own warnings beside the stages' notes: a stage used every run's number, so a run
  // that says its number is not measurable (a bending peak that was not quasi-static) is named here.
  Json notes = st.notes, warnings = Json::array();
  for (const RunWarning& w : ctx.run_warnings()) {
    warnings.push_back({{"test", w.test}, {"warning", w.text}, {"runs", w.runs}, {"first_run", w.first_run}});
    notes.push_back(std::to_string(w.runs) + " run" + (w.runs == 1 ? "" : "s") + " of test " + w.test +
                    " warned (first: " + w.first_run + "): " + w.text);
  }
  r["notes"] = notes;
  r["run_warnings"] = warnings;
  const Json ident = identifiability(s, st);
  r["identifiability"] = ident;
  r["calibration"] = calibration_summary(s, st, ident);
  r["responses_at_calibration"] = responses_at_calibration(r);
  const StudyTiming& t = ctx.timing();
  r["timing"] = {{"wall_s", wall},
                 {"runner_s", t.runner},
                 {"simulation_s", t.simulation},
                 {"statistics_s", t.statistics},
                 {"idle_core_s", t.idle_core},
                 {"other_s", std::max(0.0, wall - t.runner - t.statistics)},
                 {"cpu_s", process_cpu_seconds() - ctx.cpu_at_start()},
                 {"jobs", ctx.jobs()}};
  r["runs"] = {{"executed", t.executed}, {"from_store", t.from_store}, {"retried", t.retried}};
  r["study"] = s.source;
  return r;
}

}  // namespace ricecal::calibration
