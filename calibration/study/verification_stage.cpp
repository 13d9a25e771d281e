// Verification: fresh seeds (never used by a design) at the calibrated point,
// the mean and the relative error |mean − measured| / measured against the lab
// measurement (and against the target when it differs), beside the surface's
// prediction interval. The simulators' curves (force-displacement) are kept
// for the report's plot.
#include <cmath>

#include "calibration/analysis/atomic_write.hpp"
#include "calibration/study/design_runs.hpp"
#include "calibration/study/stages.hpp"

namespace ricecal::calibration {

using Json = nlohmann::ordered_json;

void run_verification(const StageSpec& spec, StudyContext& ctx, StudyState& state) {
  const auto& o = std::get<VerificationOptions>(spec.options);
  const Study& s = ctx.study();
  PointOutcome at;
  if (o.at == "optimum" || (o.at.empty() && state.optimum && !state.least_squares))
    at = *state.optimum;
  else if (o.at == "least_squares" || (o.at.empty() && state.least_squares))
    at = *state.least_squares;
  else
    at.point = ctx.held_point(), at.from = "point";
  for (const auto& [name, v] : o.point) at.point[s.factor_index(name)] = v;
  if (!o.point.empty()) at.from = "point";
  // Fresh seeds: designs use base + r (r < replicates · centre points), far below base + 1000.
  std::vector<std::uint64_t> seeds = o.seeds;
  if (seeds.empty())
    for (int j = 0; j < o.runs; ++j) seeds.push_back(s.seeds.base + 1000 + static_cast<std::uint64_t>(j));
  const Evaluation e = ctx.evaluate_common({at.point}, seeds, "verification", true);

  Json responses = Json::array();
  for (std::size_t q = 0; q < s.responses.size(); ++q) {
    const StudyResponse& r = s.responses[q];
    Json j;
    j["name"] = r.name;
    j["unit"] = r.unit;
    j["values"] = e.values[q][0];
    j["mean"] = e.mean(q, 0);
    j["sd"] = e.sd(q, 0);
    if (r.measured) {
      j["measured"] = r.measured->mean;
      put_statistic(j, "rel_error_pct", 100 * std::abs(e.mean(q, 0) - r.measured->mean) / std::abs(r.measured->mean),
                    "the measured mean is 0: a relative error is undefined");
    }
    if (r.target && (!r.measured || *r.target != r.measured->mean)) {
      j["target"] = *r.target;
      put_statistic(j, "rel_error_vs_target_pct", 100 * std::abs(e.mean(q, 0) - *r.target) / std::abs(*r.target),
                    "the target is 0: a relative error is undefined");
    }
    if (at.predicted.contains(r.name)) {
      const auto& p = at.predicted[r.name];
      j["predicted"] = p;
      if (p.contains("pi_low") && p["pi_low"].is_number() && p["pi_high"].is_number())
        j["inside_prediction_interval"] =
            e.mean(q, 0) >= p["pi_low"].get<double>() && e.mean(q, 0) <= p["pi_high"].get<double>();
    }
    responses.push_back(j);
  }
  Json curves = Json::array();
  for (std::size_t t = 0; t < s.tests.size(); ++t)
    for (std::size_t i = 0; i < seeds.size(); ++i) {
      if (e.details.empty() || e.details[t][0][i].is_null()) continue;
      const auto& d = e.details[t][0][i];
      if (d.contains("curve")) curves.push_back({{"test", s.tests[t].name}, {"seed", seeds[i]}, {"curve", d["curve"]}});
    }
  Json rec;
  rec["kind"] = "verification";
  rec["pointer"] = spec.pointer;
  rec["at"] = at.from;
  rec["point"] = point_json(s, at.point);
  rec["seeds"] = seeds;
  rec["responses"] = responses;
  rec["curves"] = curves;
  state.stages.push_back(rec);
  state.verified = std::move(at);
}

}  // namespace ricecal::calibration
