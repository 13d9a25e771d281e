#include "calibration/diagnosis/discriminating_conditions.hpp"

#include <algorithm>
#include <cmath>

#include "doe/discrimination_design.hpp"

namespace ricecal::calibration {

using Json = nlohmann::ordered_json;

namespace {

double median(std::vector<double> v) {
  std::sort(v.begin(), v.end());
  const std::size_t m = v.size() / 2;
  return v.size() % 2 ? v[m] : 0.5 * (v[m - 1] + v[m]);
}

}  // namespace

Json discriminating_conditions(StudyContext& ctx, const std::vector<Observation>& obs,
                               const std::vector<const ModelFit*>& rivals, const std::vector<std::string>& names,
                               int k) {
  if (rivals.size() < 2 || k < 1 || obs.empty()) return Json::array();
  const Study& s = ctx.study();
  const std::size_t file = obs[0].file;
  const Measurements& m = s.measurements[file].data;
  if (m.covariates.empty()) return Json::array();
  std::vector<doe::DesignAxis> axes;
  for (std::size_t c = 0; c < m.covariates.size(); ++c) {
    double lo = INFINITY, hi = -INFINITY;
    for (const auto& cond : m.conditions) lo = std::min(lo, cond.covariates[c]), hi = std::max(hi, cond.covariates[c]);
    if (m.covariates[c].range) lo = m.covariates[c].range->first, hi = m.covariates[c].range->second;
    if (!(lo < hi)) hi = lo + std::max(1e-12, 1e-6 * std::abs(lo));  // one measured value: a point
    axes.push_back({m.covariates[c].name, lo, hi, lo > 0 && hi / lo >= 10});
  }
  std::vector<double> rel_se, specimens;
  for (const auto& o : obs)
    if (o.file == file && o.mean != 0) rel_se.push_back(o.se / std::abs(o.mean)), specimens.push_back(o.n);
  const double rse = rel_se.empty() ? 0.05 : median(rel_se);
  const double n_new = specimens.empty() ? 1 : std::round(median(specimens));
  // As many seeds as the file's measured conditions run (a deterministic test: one).
  auto seeds = rivals[0]->spec.seeds;
  int per_condition = 1;
  for (const auto& o : obs)
    if (o.file == file) per_condition = std::max(per_condition, o.seeds);
  if (seeds.size() > static_cast<std::size_t>(per_condition)) seeds.resize(static_cast<std::size_t>(per_condition));
  auto predict = [&](const std::vector<double>& x) {
    std::vector<double> p;
    for (const ModelFit* r : rivals)
      p.push_back(model_at_covariates(ctx, file, {x}, r->fit.point, r->fit.settings, seeds, "diagnose: design")[0]);
    return p;
  };
  auto se = [&](const std::vector<double>&, const std::vector<double>& p) {
    double mean = 0;
    for (double v : p) mean += std::abs(v) / static_cast<double>(p.size());
    return rse * mean;
  };
  doe::DiscriminationOptions o;
  o.conditions = k;
  const auto design = doe::discrimination_design(axes, static_cast<int>(rivals.size()), predict, se, o);
  Json out = Json::array();
  for (const auto& d : design) {
    Json cov = Json::object(), pred = Json::object();
    for (std::size_t c = 0; c < axes.size(); ++c) cov[axes[c].name] = d.covariates[c];
    for (std::size_t r = 0; r < rivals.size(); ++r) pred[names[r]] = d.predicted[r];
    out.push_back({{"covariates", cov},
                   {"predicted", pred},
                   {"standard_error", d.standard_error},
                   {"specimens", static_cast<int>(n_new)},
                   {"separation_se", d.separation_se}});
  }
  return out;
}

}  // namespace ricecal::calibration
