#include "calibration/analysis/result_json.hpp"

#include <cmath>

#include "calibration/analysis/term_label.hpp"
#include "doe/error.hpp"

namespace ricecal::calibration {

using Json = nlohmann::ordered_json;

std::string source_name(const std::string& dx_label, const std::vector<FactorSpec>& factors) {
  if (dx_label == "Model" || dx_label == "Residual" || dx_label == "Lack of Fit" || dx_label == "Pure Error" ||
      dx_label == "Cor Total")
    return dx_label;
  std::vector<std::string> letters;
  for (std::size_t i = 0; i < factors.size(); ++i) letters.push_back(doe::factor_letter(i));
  try {
    return term_name(doe::parse_term(dx_label, letters), factors);
  } catch (const doe::Error&) {
    return dx_label;
  }
}

namespace {
// A number; null where the statistic is undefined (NaN inside doe) and the result says why
// (`reason` non-empty: under "undefined", or the fit's notes). A NaN without a reason stays
// NaN, so that the writer refuses the result (base/finite.hpp) instead of hiding it as null.
Json number(double v, const std::string& reason) {
  return std::isfinite(v) || reason.empty() ? Json(v) : Json(nullptr);
}
Json optional_number(const std::optional<double>& v, const std::string& reason) {
  return v ? number(*v, reason) : Json(nullptr);
}

Json anova_json(const doe::AnovaTable& t, const std::vector<FactorSpec>& factors) {
  Json rows = Json::array();
  for (const auto& r : t.rows)
    rows.push_back({{"source", source_name(r.source, factors)},
                    {"ss", r.ss},
                    {"df", r.df},
                    {"ms", r.ms},
                    {"f", optional_number(r.f, t.test_note)},
                    {"p", optional_number(r.p, t.test_note)}});
  return rows;
}

Json fit_json(const doe::FitStatistics& s) {
  Json out = Json::object();
  for (const auto& [name, v] : {std::pair<const char*, double>{"std_dev", s.std_dev},
                                {"mean", s.mean},
                                {"cv_pct", s.cv_pct},
                                {"r2", s.r2},
                                {"adj_r2", s.adj_r2},
                                {"pred_r2", s.pred_r2},
                                {"press", s.press},
                                {"adeq_precision", s.adeq_precision}}) {
    const auto why = s.undefined.find(name);
    out[name] = number(v, why == s.undefined.end() ? "" : why->second);
  }
  return out;
}

// Why the nulls of this model are null: {"fit": {statistic: reason}, "anova": reason,
// "coefficient_details": reason}; only the parts that have a null.
Json undefined_json(const doe::Fit& fit) {
  Json u = Json::object();
  if (!fit.statistics.undefined.empty()) {
    Json f = Json::object();
    for (const auto& [name, why] : fit.statistics.undefined) f[name] = why;
    u["fit"] = f;
  }
  if (!fit.anova.test_note.empty()) u["anova"] = fit.anova.test_note;
  if (!fit.inference_note.empty()) u["coefficient_details"] = fit.inference_note;
  return u;
}

Json polynomial_json(const doe::Polynomial& p, const std::vector<FactorSpec>& factors) {
  Json o = Json::object();
  for (std::size_t i = 0; i < p.terms.size(); ++i) o[term_name(p.terms[i], factors)] = p.coefficients[i];
  return o;
}

Json model_json(const doe::Fit& fit, const doe::Polynomial& coded, const doe::Polynomial& actual,
                const std::vector<FactorSpec>& factors) {
  Json m;
  Json terms = Json::array();
  for (const auto& t : fit.model.terms) terms.push_back(term_name(t, factors));
  m["terms"] = terms;
  m["anova"] = anova_json(fit.anova, factors);
  if (!fit.anova.lack_of_fit_note.empty()) m["lack_of_fit_note"] = fit.anova.lack_of_fit_note;
  m["fit"] = fit_json(fit.statistics);
  if (Json u = undefined_json(fit); !u.empty()) m["undefined"] = u;
  m["warnings"] = fit.warnings;
  m["coefficients"] = {{"coded", polynomial_json(coded, factors)}, {"actual", polynomial_json(actual, factors)}};
  Json details = Json::array();
  for (std::size_t i = 0; i < fit.coefficients.size(); ++i) {
    const auto& c = fit.coefficients[i];
    // Standard errors, t, p and intervals are undefined together, for the reason under
    // undefined/coefficient_details; estimates and VIF never are.
    const std::string& why = fit.inference_note;
    details.push_back({{"term", term_name(fit.model.terms[i], factors)},
                       {"estimate", c.estimate},
                       {"std_error", number(c.std_error, why)},
                       {"t", number(c.t, why)},
                       {"p", number(c.p, why)},
                       {"vif", c.vif},
                       {"ci_low", number(c.ci_low, why)},
                       {"ci_high", number(c.ci_high, why)}});
  }
  m["coefficient_details"] = details;
  return m;
}
}  // namespace

Json result_json(const AnalyzeFile& file, const Analysis& a) {
  Json out;
  out["format"] = "ricecal-result/1";
  out["file"] = file.name;
  out["title"] = file.title;
  Json factors = Json::array();
  for (std::size_t i = 0; i < file.factors.size(); ++i) {
    const auto& c = a.coding[i];
    // low, high and a stated centre are the file's own numbers; centre and half-range are
    // the coding computed from them.
    Json f = {{"name", file.factors[i].name}, {"unit", file.factors[i].unit}, {"low", file.factors[i].low},
              {"high", file.factors[i].high}, {"centre", c.centre},           {"half_range", c.half_range}};
    if (c.stated_centre) f["stated_centre"] = *c.stated_centre;
    factors.push_back(f);
  }
  out["factors"] = factors;
  Json responses = Json::array();
  for (const auto& r : a.responses) {
    Json j = model_json(r.final_fit(), r.coded_final, r.actual_final, file.factors);
    Json o;
    o["name"] = r.response;
    o["model"] = r.reduced() ? "reduced" : "full";
    for (auto it = j.begin(); it != j.end(); ++it) o[it.key()] = it.value();
    if (r.elimination) {
      // An empty list: elimination ran and removed nothing (the model is the full one).
      Json steps = Json::array();
      for (const auto& s : r.elimination->steps)
        steps.push_back({{"removed", source_name(s.removed, file.factors)}, {"p", s.p}});
      o["elimination"] = steps;
    }
    if (r.reduced()) o["full_model"] = model_json(r.full, r.coded_full, r.actual_full, file.factors);
    responses.push_back(o);
  }
  if (!responses.empty()) {
    out["response"] = responses[0]["name"];
    out["anova"] = responses[0]["anova"];
    out["fit"] = responses[0]["fit"];
    out["coefficients"] = responses[0]["coefficients"];
  }
  out["responses"] = responses;
  if (a.optimum) {
    Json sols = Json::array();
    for (const auto& s : a.optimum->solutions) {
      Json coded = Json::object(), actual = Json::object(), pred = Json::object();
      for (std::size_t i = 0; i < file.factors.size(); ++i) {
        coded[file.factors[i].name] = s.coded(static_cast<Eigen::Index>(i));
        actual[file.factors[i].name] = s.actual(static_cast<Eigen::Index>(i));
      }
      for (std::size_t g = 0; g < s.responses.size(); ++g) {
        // The prediction interval is undefined where the fit's intervals are (said beside it).
        const std::string& why = a.responses[a.optimum->response_index[g]].final_fit().inference_note;
        Json p = {{"mean", s.responses[g].mean},
                  {"pi_low", number(s.responses[g].pi_low, why)},
                  {"pi_high", number(s.responses[g].pi_high, why)},
                  {"d", s.d[g]}};
        if (p["pi_low"].is_null() || p["pi_high"].is_null()) p["undefined"] = why;
        pred[a.optimum->goals[g].response] = p;
      }
      sols.push_back({{"coded", coded}, {"actual", actual}, {"predicted", pred}, {"desirability", s.desirability}});
    }
    Json goals = Json::array();
    for (const auto& g : a.optimum->goals)
      goals.push_back({{"response", g.response}, {"lower", g.lower}, {"upper", g.upper}, {"target", g.target}});
    out["optimum"] = sols.empty() ? Json(nullptr) : sols[0];
    out["optimum_solutions"] = sols;
    out["goals"] = goals;
  } else {
    out["optimum"] = nullptr;
  }
  out["notes"] = a.notes;
  return out;
}

}  // namespace ricecal::calibration
