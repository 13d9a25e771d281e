#include "calibration/diagnosis/model_comparison.hpp"

#include <algorithm>
#include <cmath>
#include <cstdio>
#include <cstdlib>
#include <map>
#include <set>

#include "calibration/analysis/atomic_write.hpp"
#include "calibration/analysis/printed_value.hpp"
#include "calibration/diagnosis/detail/diagnosis_words.hpp"
#include "calibration/error.hpp"
#include "doe/variance_ratio.hpp"

#include <gsl/gsl_cdf.h>
#include <gsl/gsl_randist.h>

namespace ricecal::calibration {

using Json = nlohmann::ordered_json;

namespace {

std::string g3(double v) { return detail::g3(v, "comparison"); }

// "too stiff"/"too soft" for forces and stiffnesses, else "too high"/"too low".
std::string direction(const std::string& response, bool high) {
  const bool mech = response.find("force") != std::string::npos || response.find("stiffness") != std::string::npos;
  return mech ? (high ? "too stiff" : "too soft") : (high ? "too high" : "too low");
}

std::string verdict(const ComparedCondition& c, const std::string& where) {
  const double a = std::abs(c.z);
  const std::string size = g3(std::abs(c.relative_pct)) + " %";
  if (a < 2)
    return "agrees within the noise (model " + size + (c.relative_pct >= 0 ? " high" : " low") + ", z = " + g3(c.z) +
           ")";
  const std::string d = direction(c.observation.response, c.relative_pct > 0);
  return "model " + size + " " + d + where + (a < 3 ? " (marginal, z = " : " (z = ") + g3(c.z) + ")";
}

}  // namespace

std::vector<double> observation_sigma(const std::vector<Observation>& obs, const ConditionValues& v) {
  std::vector<double> s;
  for (std::size_t i = 0; i < obs.size(); ++i) {
    const double seeds = static_cast<double>(std::max<std::size_t>(1, v.values[i].size()));
    s.push_back(std::sqrt(obs[i].se * obs[i].se + v.seed_sd[i] * v.seed_sd[i] / seeds));
  }
  return s;
}

std::vector<Observation> with_model_scatter(std::vector<Observation> obs, const ConditionValues& v) {
  for (std::size_t i = 0; i < obs.size(); ++i) {
    obs[i].seed_sd = v.seed_sd[i];
    obs[i].seeds = static_cast<int>(std::max<std::size_t>(1, v.values[i].size()));
  }
  return obs;
}

double specimen_dof(const Observation& o) {
  if (o.n <= 1) return 0;
  if (o.seeds < 2 || !(o.seed_sd > 0)) return o.n - 1.0;
  const double m = o.seeds;
  return doe::welch_satterthwaite_dof({{o.se * o.se, o.n - 1.0}, {o.seed_sd * o.seed_sd / m, m - 1}});
}

Eigen::VectorXd specimen_adjusted_z(const Eigen::VectorXd& z, const std::vector<Observation>& obs,
                                    const std::vector<bool>& use) {
  Eigen::VectorXd out(z.size());
  Eigen::Index k = 0;
  for (std::size_t i = 0; i < obs.size(); ++i) {
    if (!use.empty() && !use[i]) continue;
    const double x = z(k);
    double y = x;
    if (obs[i].n > 1) {
      // The upper tail for x > 0 keeps precision far out (P near 1 loses it).
      const double nu = specimen_dof(obs[i]);
      y = x > 0 ? -gsl_cdf_ugaussian_Pinv(gsl_cdf_tdist_Q(x, nu)) : gsl_cdf_ugaussian_Pinv(gsl_cdf_tdist_P(x, nu));
      if (!std::isfinite(y)) y = x;  // beyond double range in the tail: as large as it is
    }
    out(k++) = y;
  }
  return out.head(k);
}

double specimen_adjusted_chi2(const Eigen::VectorXd& z, const std::vector<Observation>& obs,
                              const std::vector<bool>& use) {
  return specimen_adjusted_z(z, obs, use).squaredNorm();
}

Eigen::VectorXd specimen_unadjusted_z(const Eigen::VectorXd& za, const std::vector<Observation>& obs,
                                      const std::vector<bool>& use) {
  Eigen::VectorXd out(za.size());
  Eigen::Index k = 0;
  for (std::size_t i = 0; i < obs.size() && k < za.size(); ++i) {
    if (!use.empty() && !use[i]) continue;
    const double y = za(k);
    double x = y;
    if (obs[i].n > 1) {
      const double nu = specimen_dof(obs[i]);
      x = y > 0 ? gsl_cdf_tdist_Qinv(gsl_cdf_ugaussian_Q(y), nu) : gsl_cdf_tdist_Pinv(gsl_cdf_ugaussian_P(y), nu);
      if (!std::isfinite(x)) x = y;  // as specimen_adjusted_z keeps a value beyond double range
    }
    out(k++) = x;
  }
  return out;
}

Eigen::VectorXd specimen_adjusted_slope(const Eigen::VectorXd& za, const std::vector<Observation>& obs,
                                        const std::vector<bool>& use) {
  const Eigen::VectorXd z = specimen_unadjusted_z(za, obs, use);
  Eigen::VectorXd out = Eigen::VectorXd::Ones(za.size());
  Eigen::Index k = 0;
  for (std::size_t i = 0; i < obs.size() && k < za.size(); ++i) {
    if (!use.empty() && !use[i]) continue;
    if (obs[i].n > 1) {
      const double phi = gsl_ran_ugaussian_pdf(za(k));
      if (phi > 0) out(k) = gsl_ran_tdist_pdf(z(k), specimen_dof(obs[i])) / phi;  // else far in the tail: 1
    }
    ++k;
  }
  return out;
}

Comparison compare_conditions(const Study& study, const std::vector<Observation>& measured, const ConditionValues& v,
                              int fitted_parameters) {
  // σ and the t's degrees of freedom from the model's scatter at the compared point.
  const std::vector<Observation> obs = with_model_scatter(measured, v);
  Comparison c;
  c.fitted_parameters = fitted_parameters;
  const std::vector<double> sigma = observation_sigma(obs, v);
  double chi2 = 0;
  for (std::size_t i = 0; i < obs.size(); ++i) {
    ComparedCondition r;
    r.observation = obs[i];
    const Measurements& m = study.measurements[obs[i].file].data;
    for (std::size_t k = 0; k < m.covariates.size(); ++k)
      r.covariates.emplace_back(m.covariates[k].name, m.conditions[obs[i].condition].covariates[k]);
    r.model = v.mean[i];
    r.seed_sd = v.seed_sd[i];
    r.residual = obs[i].mean - r.model;
    r.sigma = sigma[i];
    r.z = r.residual / r.sigma;
    r.dof = specimen_dof(obs[i]);
    r.relative_pct = obs[i].mean != 0 ? 100 * (r.model - obs[i].mean) / std::abs(obs[i].mean) : 0;
    r.warnings = v.warnings[i];
    chi2 += r.z * r.z;
    c.conditions.push_back(std::move(r));
  }
  // Where a condition sits: the lowest or highest value of a covariate that varies.
  std::map<std::string, std::pair<double, double>> span;
  for (const auto& r : c.conditions)
    for (const auto& [n, x] : r.covariates) {
      auto it = span.find(n);
      if (it == span.end())
        span[n] = {x, x};
      else
        it->second = {std::min(it->second.first, x), std::max(it->second.second, x)};
    }
  for (auto& r : c.conditions) {
    std::string where;
    for (const auto& [n, x] : r.covariates) {
      const auto [lo, hi] = span[n];
      if (lo == hi) continue;
      if (x == lo) where = " at the lowest " + n;
      if (x == hi) where = " at the highest " + n;
      if (!where.empty()) break;
    }
    if (where.empty()) where = " at " + r.observation.label;
    r.verdict = verdict(r, where);
  }
  const int n = static_cast<int>(obs.size());
  c.chi2_raw = chi2;
  Eigen::VectorXd z(n);
  for (int i = 0; i < n; ++i) z(i) = c.conditions[static_cast<std::size_t>(i)].z;
  c.fit = doe::chi2_goodness_of_fit(specimen_adjusted_chi2(z, obs), std::max(0, n - fitted_parameters));

  std::vector<doe::ConditionSample> samples;
  Eigen::VectorXd predicted(n);
  for (int i = 0; i < n; ++i) {
    const MeasuredCondition& mc = study.measurements[obs[i].file].data.conditions[obs[i].condition];
    samples.push_back({mc.mean, mc.n > 1 ? mc.sd : 0.0, mc.n});
    predicted(i) = v.mean[i];
  }
  c.lack_of_fit = doe::lack_of_fit(samples, predicted, fitted_parameters);
  c.scatter = compare_scatter(obs, v);

  // Trends: one per covariate name, over the conditions that have it.
  std::vector<std::string> names;
  std::map<std::string, std::string> units;
  for (const auto& f : study.measurements)
    for (const auto& cv : f.data.covariates)
      if (std::find(names.begin(), names.end(), cv.name) == names.end())
        names.push_back(cv.name), units[cv.name] = cv.unit;
  std::vector<double> ps;
  for (const auto& name : names) {
    std::vector<double> x, e, s;
    for (const auto& r : c.conditions)
      for (const auto& [cn, val] : r.covariates)
        if (cn == name) x.push_back(val), e.push_back(r.residual), s.push_back(r.sigma);
    CovariateTrend t;
    t.name = name;
    t.unit = units[name];
    const double lo = *std::min_element(x.begin(), x.end()), hi = *std::max_element(x.begin(), x.end());
    t.log10 = lo > 0 && hi / lo >= 10;
    Eigen::VectorXd X(static_cast<Eigen::Index>(x.size())), E = X, S = X;
    for (std::size_t i = 0; i < x.size(); ++i) {
      const auto I = static_cast<Eigen::Index>(i);
      X(I) = t.log10 ? std::log10(x[i]) : x[i];
      E(I) = e[i];
      S(I) = s[i];
    }
    t.trend = x.size() >= 3 ? doe::residual_trend(E, S, X) : doe::TrendTest{};
    if (x.size() < 3) t.trend.reason = "fewer than 3 conditions";
    if (t.trend.testable) ps.push_back(t.trend.p_value);
    c.trends.push_back(std::move(t));
  }
  const std::vector<double> holm = doe::holm_adjust(ps);
  std::size_t k = 0;
  for (auto& t : c.trends) {
    const std::string against = t.log10 ? "log10(" + t.name + ")" : t.name;
    if (!t.trend.testable) {
      t.words = "no trend test against " + t.name + ": " + t.trend.reason;
      continue;
    }
    t.p_holm = holm[k++];
    t.words = t.p_holm < 0.05 ? "the residuals (measured − model) follow " + against + ": slope " + g3(t.trend.slope) +
                                    " per unit, Holm p = " + g3(t.p_holm)
                              : "no trend against " + against + " (Holm p = " + g3(t.p_holm) + ")";
  }
  int bad = 0;
  for (const auto& r : c.conditions) bad += std::abs(r.z) >= 3;
  if (c.fit.p_value && *c.fit.p_value >= 0.05)
    c.words = "the model agrees with the measurements within their noise (χ²/dof = " + g3(*c.fit.ratio) +
              ", p = " + g3(*c.fit.p_value) + ")";
  else if (c.fit.p_value)
    c.words = "the model misses the measurements beyond their noise (χ²/dof = " + g3(*c.fit.ratio) +
              ", p = " + g3(*c.fit.p_value) + "); " + std::to_string(bad) + " of " + std::to_string(n) +
              " conditions are off by 3 standard errors or more";
  else
    c.words = "χ² = " + g3(chi2) + " with no degrees of freedom left (" + c.fit.note + ")";
  return c;
}

Json comparison_json(const Comparison& c) {
  Json j;
  j["format"] = kComparisonFormat;
  Json rows = Json::array();
  for (const auto& r : c.conditions) {
    Json cov = Json::object();
    for (const auto& [n, x] : r.covariates) cov[n] = x;
    rows.push_back({{"where", r.observation.where},
                    {"label", r.observation.label},
                    {"response", r.observation.response},
                    {"unit", r.observation.unit},
                    {"covariates", cov},
                    {"measured", r.observation.mean},
                    {"measured_se", r.observation.se},
                    {"model", r.model},
                    {"model_seed_sd", r.seed_sd},
                    {"model_seeds", r.observation.seeds},
                    {"dof", r.dof},
                    {"residual", r.residual},
                    {"sigma", r.sigma},
                    {"z", r.z},
                    {"relative_pct", r.relative_pct},
                    {"verdict", r.verdict},
                    {"warnings", r.warnings}});
  }
  j["conditions"] = rows;
  std::vector<Observation> obs;
  for (const auto& r : c.conditions) obs.push_back(r.observation);
  j["seeds"] = seeds_json(obs);
  auto opt = [](const std::optional<double>& v) { return v ? Json(*v) : Json(nullptr); };
  j["fit"] = {{"chi2", c.fit.chi2},      {"chi2_raw", c.chi2_raw},
              {"dof", c.fit.dof},        {"chi2_per_dof", opt(c.fit.ratio)},
              {"p", opt(c.fit.p_value)}, {"fitted_parameters", c.fitted_parameters}};
  const auto& l = c.lack_of_fit;
  j["lack_of_fit"] = l.testable ? Json{{"testable", true},
                                       {"f", l.f},
                                       {"p", l.p_value},
                                       {"df_lack_of_fit", l.df_lack_of_fit},
                                       {"df_pure_error", l.df_pure_error},
                                       {"ss_lack_of_fit", l.ss_lack_of_fit},
                                       {"ss_pure_error", l.ss_pure_error}}
                                : Json{{"testable", false}, {"reason", l.reason}};
  Json tr = Json::array();
  for (const auto& t : c.trends) {
    Json x = {{"covariate", t.name}, {"unit", t.unit}, {"log10", t.log10}, {"testable", t.trend.testable}};
    if (t.trend.testable) {
      x["slope"] = t.trend.slope;
      x["slope_se"] = t.trend.standard_error;
      x["z"] = t.trend.statistic;
      x["p"] = t.trend.p_value;
      x["p_holm"] = t.p_holm;
    } else {
      x["reason"] = t.trend.reason;
    }
    x["words"] = t.words;
    tr.push_back(x);
  }
  j["trends"] = tr;
  j["scatter"] = scatter_json(c.scatter);
  j["words"] = c.words;
  return j;
}

namespace {
const Json* before_row(const Json* before, const std::string& where) {
  if (!before) return nullptr;
  for (const auto& r : (*before)["conditions"])
    if (r["where"] == where) return &r;
  return nullptr;
}
}  // namespace

std::string comparison_text(const Comparison& c, const Json* before) {
  std::string t = "| condition | measured ± SE | model ± seed sd | residual | z |" +
                  std::string(before ? " z before |" : "") + " verdict |\n|---|---|---|---|---|" +
                  (before ? "---|" : "") + "---|\n";
  for (const auto& r : c.conditions) {
    t += "| " + r.observation.label + " | " + g3(r.observation.mean) + " ± " + g3(r.observation.se) + " " +
         r.observation.unit + " | " + g3(r.model) + " ± " + g3(r.seed_sd) + " | " + g3(r.residual) + " | " + g3(r.z) +
         " |";
    if (before) {
      const Json* b = before_row(before, r.observation.where);
      t += " " + (b ? g3((*b)["z"].get<double>()) : std::string("–")) + " |";
    }
    t += " " + r.verdict + " |\n";
  }
  t += "\n**Overall:** " + c.words + ".";
  if (before && (*before)["fit"]["chi2_per_dof"].is_number())
    t += " Before: χ²/dof = " + g3((*before)["fit"]["chi2_per_dof"].get<double>()) + " (χ² " +
         g3((*before)["fit"]["chi2"].get<double>()) + " → " + g3(c.fit.chi2) + ").";
  std::vector<Observation> obs;
  for (const auto& r : c.conditions) obs.push_back(r.observation);
  t += " The model ran " + seeds_json(obs)["words"].get<std::string>() + " (σ² = SE² + seed sd²/seeds).";
  t += "\n\n**Lack of fit:** ";
  const auto& l = c.lack_of_fit;
  t += l.testable ? "F = " + g3(l.f) + " on " + std::to_string(l.df_lack_of_fit) + " and " +
                        std::to_string(l.df_pure_error) + " df, p = " + g3(l.p_value) +
                        (l.p_value < 0.05 ? ": the model's form misses the condition means beyond the replicate scatter"
                                          : ": no lack of fit beyond the replicate scatter")
                  : "not testable (" + l.reason + ")";
  t += "\n\n" + scatter_text(c.scatter);
  t += "\n**Trends of the residuals:**\n";
  for (const auto& tr : c.trends) t += "- " + tr.words + "\n";
  return t;
}

std::vector<std::string> write_comparison_plots(const Comparison& c, const Json* before,
                                                const std::filesystem::path& folder, bool draw, std::string& note) {
  std::vector<std::string> scripts;
  std::error_code ec;
  std::filesystem::create_directories(folder, ec);
  std::set<std::string> names;
  for (const auto& r : c.conditions)
    for (const auto& [n, x] : r.covariates) names.insert(n);
  for (const auto& name : names) {
    std::string data = "# " + name + " measured se model model_before z\n";
    std::vector<std::pair<double, std::string>> rows;
    std::vector<std::string> responses;  // "name (unit)" of each measured response on this plot
    for (const auto& r : c.conditions)
      for (const auto& [n, x] : r.covariates)
        if (n == name) {
          const std::string label =
              r.observation.response + (r.observation.unit.empty() ? "" : " (" + r.observation.unit + ")");
          if (std::find(responses.begin(), responses.end(), label) == responses.end()) responses.push_back(label);
          const Json* b = before_row(before, r.observation.where);
          // A condition the comparison before did not have: '?', gnuplot's missing value (set below).
          char before_model[32] = "?";
          if (b) std::snprintf(before_model, sizeof before_model, "%.10g", (*b)["model"].get<double>());
          char line[256];
          std::snprintf(line, sizeof line, "%.10g %.10g %.10g %.10g %s %.10g\n", x, r.observation.mean,
                        r.observation.se, r.model, before_model, r.z);
          rows.emplace_back(x, line);
        }
    std::sort(rows.begin(), rows.end());
    for (const auto& [x, l] : rows) data += l;
    const std::string stem = "compare_" + name;
    write_file_atomically(folder / (stem + ".dat"), data);
    std::string gp = "# model and measurement against " + name + "\n# redraw: gnuplot " + stem + ".gp\n";
    gp += "set terminal pngcairo size 900,420 noenhanced font 'Sans,10'\nset output '" + stem + ".png'\n";
    std::string response;
    for (const auto& l : responses) response += (response.empty() ? "" : ", ") + l;
    // The same axis as the trend test: log10 when the covariate spans a decade or more.
    const bool log_x = std::any_of(c.trends.begin(), c.trends.end(),
                                   [&](const CovariateTrend& t) { return t.name == name && t.log10; });
    gp += "set datafile missing '?'\nset grid\nset multiplot layout 1,2\n" +
          std::string(log_x ? "set logscale x\n" : "") + "set xlabel '" + name + "'\nset ylabel '" + response + "'\n";
    gp += "set key top left\nplot '" + stem +
          ".dat' using 1:2:3 with yerrorbars pt 7 title 'measured ± SE', '' using 1:4 "
          "with linespoints pt 5 title 'model'";
    if (before) gp += ", '' using 1:5 with linespoints dt 2 pt 4 title 'model before'";
    gp += "\nset ylabel 'z = (measured - model)/sigma'\nplot '" + stem +
          ".dat' using 1:6 with points pt 7 title 'z', 0 with lines lc rgb 'black' notitle, 2 with lines dt 2 lc rgb "
          "'gray' notitle, -2 with lines dt 2 lc rgb 'gray' notitle\nunset multiplot\n";
    write_file_atomically(folder / (stem + ".gp"), gp);
    scripts.push_back(stem + ".gp");
  }
  if (!draw) {
    note = "plots not drawn (--no-plots); scripts in " + folder.string();
  } else if (std::system("command -v gnuplot >/dev/null 2>&1") != 0) {
    note = "gnuplot is not installed (Debian: gnuplot-nox); the scripts are in " + folder.string();
  } else {
    for (const auto& s : scripts) {
      const std::string cmd = "cd '" + folder.string() + "' && gnuplot " + s + " >/dev/null 2>&1";
      if (std::system(cmd.c_str()) != 0) note = "gnuplot failed on " + s;
    }
  }
  return scripts;
}

}  // namespace ricecal::calibration
