#include "calibration/diagnosis/scatter_evidence.hpp"

#include <gsl/gsl_cdf.h>

#include <algorithm>
#include <cmath>
#include <map>

#include "calibration/diagnosis/detail/diagnosis_words.hpp"
#include "doe/model_selection.hpp"

namespace ricecal::calibration {

using Json = nlohmann::ordered_json;

namespace {

std::string g3(double v) { return detail::g3(v, "comparison"); }

std::string seeds_words(int m) { return std::to_string(m) + (m == 1 ? " seed" : " seeds") + " per condition"; }

// Why the two scatters cannot be compared at a condition ("" when they can).
std::string not_comparable(const Observation& o, std::size_t seeds, double seed_sd) {
  if (o.n < 2) return "one specimen: its sd is the instrument's, not a scatter of specimens";
  if (seeds < 2)
    return "one seed per condition: the model's scatter is not estimated; its test is deterministic here, or the "
           "study gives seeds.replicates = 1";
  if (!(seed_sd > 0)) return "the model gives the same value for every seed here: it has no scatter of its own";
  return "";
}

}  // namespace

double specimen_sd(const Observation& o) { return o.se * std::sqrt(static_cast<double>(std::max(1, o.n))); }

ScatterComparison compare_scatter(const std::vector<Observation>& obs, const ConditionValues& v, double alpha) {
  ScatterComparison out;
  out.alpha = alpha;
  std::vector<double> ps;
  for (std::size_t i = 0; i < obs.size(); ++i) {
    ScatterTest t;
    t.specimen_sd = specimen_sd(obs[i]);
    t.seed_sd = v.seed_sd[i];
    t.specimens = obs[i].n;
    t.seeds = static_cast<int>(v.values[i].size());
    t.reason = not_comparable(obs[i], v.values[i].size(), t.seed_sd);
    if (t.reason.empty()) {
      t.f =
          doe::variance_ratio_test(t.specimen_sd * t.specimen_sd, t.specimens - 1, t.seed_sd * t.seed_sd, t.seeds - 1);
      t.applies = t.f.testable;
      if (!t.applies) t.reason = t.f.reason;
    }
    if (t.applies) ps.push_back(t.f.p_two_sided);
    out.conditions.push_back(std::move(t));
  }
  const std::vector<double> holm = doe::holm_adjust(ps);
  std::size_t k = 0;
  double log_ratio = 0;
  for (std::size_t i = 0; i < obs.size(); ++i) {
    ScatterTest& t = out.conditions[i];
    if (!t.applies) {
      t.words = "the scatter test does not apply at " + obs[i].label + ": " + t.reason;
      continue;
    }
    t.p_holm = holm[k++];
    ++out.tested;
    out.differ += t.p_holm < alpha;
    const double ratio = t.specimen_sd / t.seed_sd;
    log_ratio += std::log(ratio);
    const std::string how = ratio >= 1 ? g3(ratio) + "× less than" : g3(1 / ratio) + "× more than";
    t.words = "the model scatters " + how + " the specimens at " + obs[i].label + ": F = " + g3(t.f.f) + " on " +
              std::to_string(t.f.df1) + " and " + std::to_string(t.f.df2) + " df, p = " + g3(t.f.p_two_sided) +
              " (Holm " + g3(t.p_holm) + ")";
  }
  if (out.tested == 0) {
    const std::string why = out.conditions.empty() ? std::string("no condition") : out.conditions.front().reason;
    out.words = "the scatter test does not apply (" + why + ")";
    return out;
  }
  const double typical = std::exp(log_ratio / out.tested);  // geometric mean of sd_spec/s_seed
  const std::string how = typical >= 1 ? g3(typical) + "× less than" : g3(1 / typical) + "× more than";
  out.words = out.differ == 0
                  ? "the model's seed scatter agrees with the specimens' at the " + std::to_string(out.tested) +
                        " conditions tested (Holm p ≥ " + g3(alpha) + "; typically it scatters " + how +
                        " the specimens)"
                  : "the model's seed scatter differs from the specimens' at " + std::to_string(out.differ) + " of " +
                        std::to_string(out.tested) + " conditions (Holm p < " + g3(alpha) +
                        "); typically it scatters " + how + " the specimens";
  return out;
}

Json scatter_json(const ScatterComparison& s) {
  Json rows = Json::array();
  for (const auto& t : s.conditions) {
    Json r = {{"applies", t.applies},
              {"specimen_sd", t.specimen_sd},
              {"seed_sd", t.seed_sd},
              {"specimens", t.specimens},
              {"seeds", t.seeds}};
    if (t.applies) {
      r["f"] = t.f.f;
      r["df_specimens"] = t.f.df1;
      r["df_seeds"] = t.f.df2;
      r["sd_ratio"] = t.specimen_sd / t.seed_sd;
      r["p"] = t.f.p_two_sided;
      r["p_holm"] = t.p_holm;
    } else {
      r["reason"] = t.reason;
    }
    r["words"] = t.words;
    rows.push_back(r);
  }
  return {{"test", "F = specimen sd² / model seed sd², two-sided, Holm over the conditions tested"},
          {"alpha", s.alpha},
          {"tested", s.tested},
          {"differ", s.differ},
          {"conditions", rows},
          {"words", s.words}};
}

std::string scatter_text(const ScatterComparison& s) {
  std::string t = "**Scatter (the model's seeds against the specimens):** " + s.words + ".\n";
  for (const auto& c : s.conditions)
    if (c.applies) t += "- " + c.words + "\n";
  return t;
}

ScatterChange scatter_change(const std::vector<Observation>& obs, const ConditionValues& before,
                             const ConditionValues& after, double alpha) {
  ScatterChange out;
  std::string first_reason;
  for (std::size_t i = 0; i < obs.size(); ++i) {
    const std::string rb = not_comparable(obs[i], before.values[i].size(), before.seed_sd[i]);
    const std::string ra = not_comparable(obs[i], after.values[i].size(), after.seed_sd[i]);
    if (!rb.empty() || !ra.empty()) {
      if (first_reason.empty()) first_reason = !rb.empty() ? "before: " + rb : "after: " + ra;
      continue;
    }
    const double v = std::pow(specimen_sd(obs[i]), 2);
    const int n1 = obs[i].n - 1;
    const int mb = static_cast<int>(before.values[i].size()) - 1, ma = static_cast<int>(after.values[i].size()) - 1;
    out.residuals_before.push_back(doe::log_variance_residual(v, n1, before.seed_sd[i] * before.seed_sd[i], mb));
    out.residuals_after.push_back(doe::log_variance_residual(v, n1, after.seed_sd[i] * after.seed_sd[i], ma));
  }
  out.dof = static_cast<int>(out.residuals_before.size());
  if (out.dof == 0) {
    out.reason = first_reason.empty() ? "no condition" : first_reason;
    return out;
  }
  out.applies = true;
  for (std::size_t k = 0; k < out.residuals_before.size(); ++k) {
    out.chi2_before += out.residuals_before[k] * out.residuals_before[k];
    out.chi2_after += out.residuals_after[k] * out.residuals_after[k];
  }
  out.p_before = gsl_cdf_chisq_Q(out.chi2_before, out.dof);
  out.p_after = gsl_cdf_chisq_Q(out.chi2_after, out.dof);
  out.change = out.chi2_after - out.chi2_before;
  out.worse = out.change > gsl_cdf_chisq_Qinv(alpha, 1);
  return out;
}

Json seeds_json(const std::vector<Observation>& obs) {
  int lo = 0, hi = 0;
  std::map<std::string, std::pair<int, int>> by_response;  // response: min, max seeds
  for (const auto& o : obs) {
    const int m = std::max(1, o.seeds);
    lo = lo == 0 ? m : std::min(lo, m), hi = std::max(hi, m);
    auto it = by_response.find(o.response);
    if (it == by_response.end())
      by_response[o.response] = {m, m};
    else
      it->second = {std::min(it->second.first, m), std::max(it->second.second, m)};
  }
  std::string words;
  if (lo == hi) {
    words = seeds_words(lo);
  } else {
    for (const auto& [response, mm] : by_response)
      words += (words.empty() ? "" : "; ") + response + ": " +
               (mm.first == mm.second
                    ? seeds_words(mm.first)
                    : std::to_string(mm.first) + " to " + std::to_string(mm.second) + " seeds per condition");
  }
  return {{"per_condition", lo == hi ? Json(lo) : Json(nullptr)}, {"min", lo}, {"max", hi}, {"words", words}};
}

}  // namespace ricecal::calibration
