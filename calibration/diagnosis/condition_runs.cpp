#include "calibration/diagnosis/condition_runs.hpp"

#include <cmath>

#include "calibration/analysis/printed_value.hpp"
#include "calibration/diagnosis/model_comparison.hpp"
#include "calibration/error.hpp"
#include "calibration/study/design_runs.hpp"
#include "calibration/study/detail/refused_trials.hpp"
#include "doe/error.hpp"

namespace ricecal::calibration {

using nlohmann::json;

std::vector<Observation> study_observations(const Study& study) {
  std::vector<Observation> out;
  for (std::size_t f = 0; f < study.measurements.size(); ++f) {
    const Measurements& m = study.measurements[f].data;
    for (std::size_t c = 0; c < m.conditions.size(); ++c) {
      const MeasuredCondition& mc = m.conditions[c];
      Observation o;
      o.file = f;
      o.condition = c;
      o.test = study.measurements[f].test;
      o.response = mc.response;
      o.unit = mc.unit;
      o.mean = mc.mean;
      o.se = mc.standard_error();
      o.n = mc.n;
      o.seeds = study.seeds.replicates_given ? study.seeds.replicates : 1;
      o.where = m.origin + ":" + mc.location;
      if (!mc.label.empty()) {
        o.label = mc.label;
      } else {
        for (std::size_t k = 0; k < m.covariates.size(); ++k)
          o.label += (k ? ", " : "") + m.covariates[k].name + " = " + shortest_text(mc.covariates[k]);
        if (o.label.empty()) o.label = "condition " + std::to_string(c + 1);
      }
      out.push_back(std::move(o));
    }
  }
  return out;
}

std::vector<std::uint64_t> condition_seeds(const Study& study) {
  const int count = study.seeds.replicates_given ? study.seeds.replicates : kConditionSeeds;
  std::vector<std::uint64_t> s;
  for (int r = 0; r < count; ++r) s.push_back(study.seeds.base + static_cast<std::uint64_t>(r));
  return s;
}

namespace {

json settings_at(const StudyContext& ctx, std::size_t test, std::size_t file, const std::vector<double>& covariates,
                 const std::vector<double>& point, const SettingValues& extra) {
  const Study& s = ctx.study();
  json settings = ctx.run_settings(test, point);
  for (const auto& [ptr, v] : extra) {
    const json::json_pointer p(ptr);
    if (settings.contains(p)) settings[p] = v;
  }
  const Measurements& m = s.measurements[file].data;
  for (std::size_t k = 0; k < m.covariates.size(); ++k) {
    if (m.covariates[k].setting)
      settings[json::json_pointer(*m.covariates[k].setting)] = covariates[k];
    else if (settings.contains("covariates") && settings["covariates"].is_object())
      settings["covariates"][m.covariates[k].name] = covariates[k];
  }
  return settings;
}

json condition_settings(const StudyContext& ctx, const Observation& o, const std::vector<double>& point,
                        const SettingValues& extra) {
  const MeasuredCondition& c = ctx.study().measurements[o.file].data.conditions[o.condition];
  return settings_at(ctx, o.test, o.file, c.covariates, point, extra);
}

// The seeds observation `o` runs with: the first o.seeds of `seeds` (at least one).
std::size_t seeds_of(const Observation& o, const std::vector<std::uint64_t>& seeds) {
  return std::min(seeds.size(), static_cast<std::size_t>(std::max(1, o.seeds)));
}

}  // namespace

void decide_condition_seeds(const StudyContext& ctx, std::vector<Observation>& obs, const std::vector<double>& point,
                            const SettingValues& extra) {
  const Study& s = ctx.study();
  for (Observation& o : obs)
    o.seeds = s.seeds.replicates_given ? s.seeds.replicates
              : ctx.seed_dependent(o.test, condition_settings(ctx, o, point, extra)) ? kConditionSeeds
                                                                                      : 1;
}

std::vector<ConditionValues> model_at_conditions(StudyContext& ctx, const std::vector<Observation>& obs,
                                                 const std::vector<std::vector<double>>& points,
                                                 const std::vector<SettingValues>& extra,
                                                 const std::vector<std::uint64_t>& seeds, const std::string& stage) {
  const Study& s = ctx.study();
  std::vector<RunRequest> requests;
  for (std::size_t p = 0; p < points.size(); ++p)
    for (std::size_t i = 0; i < obs.size(); ++i)
      for (std::size_t r = 0; r < seeds_of(obs[i], seeds); ++r) {
        const std::uint64_t seed = seeds[r];
        RunRequest rq;
        rq.simulator = s.tests[obs[i].test].spec;
        rq.settings = condition_settings(ctx, obs[i], points[p], extra.empty() ? SettingValues{} : extra[p]);
        rq.seed = seed;
        rq.label = stage + " point " + std::to_string(p + 1) + ", " + obs[i].label + ", seed " + std::to_string(seed);
        requests.push_back(std::move(rq));
      }
  const std::vector<RunResult> results = ctx.run_requests(requests, stage);
  std::vector<ConditionValues> out(points.size());
  std::size_t at = 0;
  for (std::size_t p = 0; p < points.size(); ++p) {
    ConditionValues& cv = out[p];
    for (std::size_t i = 0; i < obs.size(); ++i) {
      std::vector<double> v;
      std::vector<std::string> warnings;
      for (std::size_t r = 0; r < seeds_of(obs[i], seeds); ++r, ++at) {
        const RunResult& res = results[at];
        if (!res.output.ok)
          throw Error("measurements.condition.120", obs[i].where,
                      "the simulator refuses this condition (" + obs[i].label + "): " + res.output.error +
                          "; check the condition's covariates against the test's valid range (`ricecal sim --list`)");
        const json& out_r = res.output.responses;
        if (!out_r.contains(obs[i].response) || !out_r[obs[i].response].is_number()) {
          std::string keys;
          for (auto it = out_r.begin(); it != out_r.end(); ++it) keys += (keys.empty() ? "" : ", ") + it.key();
          throw Error("measurements.condition.121", obs[i].where,
                      "test " + s.tests[obs[i].test].name + " returned no number \"" + obs[i].response +
                          "\"; its responses are: " + keys);
        }
        v.push_back(out_r[obs[i].response].get<double>());
        if (r == 0 && res.output.detail.contains("warnings") && res.output.detail["warnings"].is_array())
          for (const auto& w : res.output.detail["warnings"])
            if (w.is_string()) warnings.push_back(w.get<std::string>());
      }
      double mean = 0;
      for (double x : v) mean += x / static_cast<double>(v.size());
      double ss = 0;
      for (double x : v) ss += (x - mean) * (x - mean);
      cv.mean.push_back(mean);
      cv.seed_sd.push_back(v.size() > 1 ? std::sqrt(ss / static_cast<double>(v.size() - 1)) : 0.0);
      cv.values.push_back(std::move(v));
      cv.warnings.push_back(std::move(warnings));
    }
  }
  return out;
}

std::vector<double> model_at_covariates(StudyContext& ctx, std::size_t file,
                                        const std::vector<std::vector<double>>& covariates,
                                        const std::vector<double>& point, const SettingValues& extra,
                                        const std::vector<std::uint64_t>& seeds, const std::string& stage) {
  const Study& s = ctx.study();
  const std::size_t test = s.measurements[file].test;
  const std::string& response = s.measurements[file].data.response;
  std::vector<RunRequest> requests;
  for (std::size_t c = 0; c < covariates.size(); ++c)
    for (std::uint64_t seed : seeds) {
      RunRequest rq;
      rq.simulator = s.tests[test].spec;
      rq.settings = settings_at(ctx, test, file, covariates[c], point, extra);
      rq.seed = seed;
      rq.label = stage + ", new condition " + std::to_string(c + 1) + ", seed " + std::to_string(seed);
      requests.push_back(std::move(rq));
    }
  const std::vector<RunResult> results = ctx.run_requests(requests, stage);
  std::vector<double> out;
  std::size_t at = 0;
  for (std::size_t c = 0; c < covariates.size(); ++c) {
    double mean = 0;
    for (std::size_t r = 0; r < seeds.size(); ++r, ++at) {
      const RunResult& res = results[at];
      if (!res.output.ok || !res.output.responses.contains(response) || !res.output.responses[response].is_number())
        throw Error("measurements.condition.120", stage,
                    "the simulator refuses a new condition: " + (res.output.ok ? "no number \"" + response + "\"" : res.output.error));
      mean += res.output.responses[response].get<double>() / static_cast<double>(seeds.size());
    }
    out.push_back(mean);
  }
  return out;
}

ConditionFit fit_to_conditions(StudyContext& ctx, const std::vector<Observation>& obs, const ConditionFitSpec& spec) {
  const Study& s = ctx.study();
  const std::size_t k = spec.factors.size(), q = spec.extra.size();
  std::vector<doe::Coding> coding;
  for (std::size_t f : spec.factors) coding.push_back(factor_coding(s.factors[f], s.factors[f].low, s.factors[f].high));
  const auto n = static_cast<Eigen::Index>(k + q);
  doe::LeastSquaresProblem problem;
  problem.lower.resize(n);
  problem.upper.resize(n);
  problem.start.resize(n);
  for (std::size_t j = 0; j < k; ++j) {
    const StudyFactor& f = s.factors[spec.factors[j]];
    double lo = -spec.box_half_ranges, hi = spec.box_half_ranges;
    if (f.limit_low > 0 || (!f.log && std::isfinite(f.limit_low)))
      lo = std::max(lo, coding[j].to_coded(f.scale(f.limit_low)));
    if (std::isfinite(f.limit_high)) hi = std::min(hi, coding[j].to_coded(f.scale(f.limit_high)));
    const auto J = static_cast<Eigen::Index>(j);
    problem.lower(J) = lo;
    problem.upper(J) = hi;
    problem.start(J) = std::clamp(coding[j].to_coded(f.scale(spec.base[spec.factors[j]])), lo, hi);
  }
  // An extra parameter is coded as (value − centre)/half over its physical range.
  for (std::size_t e = 0; e < q; ++e) {
    const auto J = static_cast<Eigen::Index>(k + e);
    problem.lower(J) = -1;
    problem.upper(J) = 1;
    const double c = 0.5 * (spec.extra[e].low + spec.extra[e].high), h = 0.5 * (spec.extra[e].high - spec.extra[e].low);
    problem.start(J) = std::clamp((spec.extra[e].start - c) / h, -1.0, 1.0);
  }
  auto decode = [&](const Eigen::VectorXd& t, std::vector<double>& point, SettingValues& settings) {
    point = point_from_coded(s, spec.base, spec.factors, coding, t.head(static_cast<Eigen::Index>(k)));
    settings = spec.fixed;
    for (std::size_t e = 0; e < q; ++e) {
      const double c = 0.5 * (spec.extra[e].low + spec.extra[e].high),
                   h = 0.5 * (spec.extra[e].high - spec.extra[e].low);
      settings.emplace_back(spec.extra[e].pointer, c + h * t(static_cast<Eigen::Index>(k + e)));
    }
  };
  std::vector<std::size_t> used;
  for (std::size_t i = 0; i < obs.size(); ++i)
    if (spec.use.empty() || spec.use[i]) used.push_back(i);
  // A trial point the simulator refuses is a failed step of the fit (refused_trials.hpp).
  detail::RefusedTrials refusals("measurements.condition.120");
  problem.evaluate = [&](const std::vector<Eigen::VectorXd>& thetas) {
    return refusals.evaluate(thetas.size(), [&] {
      std::vector<std::vector<double>> pts(thetas.size());
      std::vector<SettingValues> extra(thetas.size());
      for (std::size_t i = 0; i < thetas.size(); ++i) decode(thetas[i], pts[i], extra[i]);
      const auto values = model_at_conditions(ctx, obs, pts, extra, spec.seeds, spec.stage);
      std::vector<Eigen::VectorXd> out;
      for (const auto& v : values) {
        Eigen::VectorXd r(static_cast<Eigen::Index>(used.size()));
        for (std::size_t u = 0; u < used.size(); ++u)
          r(static_cast<Eigen::Index>(u)) = (obs[used[u]].mean - v.mean[used[u]]) / spec.sigma[used[u]];
        out.push_back(spec.specimen_adjusted ? specimen_adjusted_z(r, obs, spec.use) : r);
      }
      return out;
    });
  };
  ConditionFit out;
  try {
    out.fit = doe::levenberg_marquardt(problem, spec.options);
  } catch (const doe::Error& e) {
    refusals.rethrow_refused_start(e);
    throw Error("study.stage.302", spec.stage,
                std::string("the fit to the measured conditions cannot go on: ") + e.what() +
                    refusals.note("the simulator's last refusal"));
  }
  out.fit.stop_reason += refusals.note("the last refusal");
  decode(out.fit.estimate, out.point, out.settings);
  for (std::size_t j = 0; j < k; ++j) {
    const StudyFactor& f = s.factors[spec.factors[j]];
    const double se = out.fit.standard_errors(static_cast<Eigen::Index>(j));
    const double v = out.point[spec.factors[j]];
    out.factor_se.push_back(f.log ? std::log(10.0) * coding[j].half_range * v * se : coding[j].half_range * se);
  }
  for (std::size_t e = 0; e < q; ++e) {
    const double h = 0.5 * (spec.extra[e].high - spec.extra[e].low);
    out.extra_values.push_back(out.settings[spec.fixed.size() + e].second);
    out.extra_se.push_back(h * out.fit.standard_errors(static_cast<Eigen::Index>(k + e)));
  }
  return out;
}

}  // namespace ricecal::calibration
