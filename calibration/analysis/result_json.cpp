#include "calibration/analysis/result_json.hpp"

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
Json optional_number(const std::optional<double>& v) { return v ? Json(*v) : Json(nullptr); }

Json anova_json(const doe::AnovaTable& t, const std::vector<FactorSpec>& factors) {
  Json rows = Json::array();
  for (const auto& r : t.rows)
    rows.push_back({{"source", source_name(r.source, factors)},
                    {"ss", r.ss},
                    {"df", r.df},
                    {"ms", r.ms},
                    {"f", optional_number(r.f)},
                    {"p", optional_number(r.p)}});
  return rows;
}

Json fit_json(const doe::FitStatistics& s) {
  return {{"std_dev", s.std_dev}, {"mean", s.mean},       {"cv_pct", s.cv_pct}, {"r2", s.r2},
          {"adj_r2", s.adj_r2},   {"pred_r2", s.pred_r2}, {"press", s.press},   {"adeq_precision", s.adeq_precision}};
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
  m["coefficients"] = {{"coded", polynomial_json(coded, factors)}, {"actual", polynomial_json(actual, factors)}};
  Json details = Json::array();
  for (std::size_t i = 0; i < fit.coefficients.size(); ++i) {
    const auto& c = fit.coefficients[i];
    details.push_back({{"term", term_name(fit.model.terms[i], factors)},
                       {"estimate", c.estimate},
                       {"std_error", c.std_error},
                       {"t", c.t},
                       {"p", c.p},
                       {"vif", c.vif},
                       {"ci_low", c.ci_low},
                       {"ci_high", c.ci_high}});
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
    Json f = {{"name", file.factors[i].name}, {"unit", file.factors[i].unit}, {"low", c.low()}, {"high", c.high()},
              {"centre", c.centre},           {"half_range", c.half_range}};
    if (c.stated_centre) f["stated_centre"] = *c.stated_centre;
    factors.push_back(f);
  }
  out["factors"] = factors;
  Json responses = Json::array();
  for (const auto& r : a.responses) {
    Json j = model_json(r.final_fit(), r.coded_final, r.actual_final, file.factors);
    Json o;
    o["name"] = r.response;
    o["model"] = r.reduced ? "reduced" : "full";
    for (auto it = j.begin(); it != j.end(); ++it) o[it.key()] = it.value();
    if (r.reduced) {
      Json steps = Json::array();
      for (const auto& s : r.reduced->steps)
        steps.push_back({{"removed", source_name(s.removed, file.factors)}, {"p", s.p}});
      o["elimination"] = steps;
      o["full_model"] = model_json(r.full, r.coded_full, r.actual_full, file.factors);
    }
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
      for (std::size_t g = 0; g < s.responses.size(); ++g)
        pred[a.optimum->goals[g].response] = {{"mean", s.responses[g].mean},
                                              {"pi_low", s.responses[g].pi_low},
                                              {"pi_high", s.responses[g].pi_high},
                                              {"d", s.d[g]}};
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
