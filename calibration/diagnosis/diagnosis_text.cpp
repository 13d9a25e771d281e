// The diagnosis as a markdown page (diagnosis.hpp): the verdict, the base fit and one row
// per candidate effect, then why a candidate was not testable or is confounded.
#include "calibration/diagnosis/detail/diagnosis_words.hpp"
#include "calibration/diagnosis/diagnosis.hpp"

namespace ricecal::calibration {

using Json = nlohmann::ordered_json;
using detail::g3;
using detail::interval;

std::string diagnosis_text(const Json& d) {
  std::string t = "# Diagnosis\n\n**Verdict:** " + d["verdict"]["words"].get<std::string>() + ".\n\n";
  t += "Base fit to every condition (specimen-adjusted χ², the statistic of every test): χ² = " + g3(d["fit_before"]["chi2"].get<double>()) + " on " +
       std::to_string(d["fit_before"]["dof"].get<int>()) + " dof";
  if (d["fit_before"]["p"].is_number()) t += ", p = " + g3(d["fit_before"]["p"].get<double>());
  t += ". The model ran " + d["seeds"]["words"].get<std::string>() + "; its scatter: " +
       d["comparison"]["scatter"]["words"].get<std::string>() + ".";
  t += "\n\n| effect | LM | Holm p | predicted Δχ² | ρ² | χ² after | ΔAICc | ΔBIC | scatter χ² before → after | joint ΔBIC "
       "| evidence | CV ratio | parameters |\n"
       "|---|---|---|---|---|---|---|---|---|---|---|---|---|\n";
  auto num = [](const Json& j, const char* k) {
    return j.contains(k) && j[k].is_number() ? g3(j[k].get<double>()) : "–";
  };
  for (const auto& c : d["candidates"]) {
    std::string params;
    if (c.contains("parameters"))
      for (auto it = c["parameters"].begin(); it != c["parameters"].end(); ++it)
        params += it.key() + " = " + g3((*it)["value"].get<double>()) + " " + interval((*it)["ci95"]) + " ";
    t += "| " + c["effect"].get<std::string>() + " | " + num(c, "lm") + " | " + num(c, "score_p_holm") + " | " +
         num(c, "predicted_chi2_drop") + " | " + num(c, "rho2") + " | " + num(c, "chi2_after") + " | " +
         num(c, "delta_aicc") + " | " + num(c, "delta_bic") + " | " +
         (c.value("scatter_applies", false)
              ? g3(c["scatter_chi2_before"].get<double>()) + " → " + g3(c["scatter_chi2_after"].get<double>()) +
                    " (" + std::to_string(c["scatter_dof"].get<int>()) + " dof)"
              : std::string("–")) +
         " | " + num(c, "joint_delta_bic") + " | " + c.value("evidence", "–") + " | " +
         num(c, "cv_error_ratio") + " | " + params + " |\n";
  }
  const Json& v = d["verdict"];
  if (v.contains("missing_effects") && !v["missing_effects"].empty()) {
    t += "\nEffects kept by the forward selection, in the order added (parameters at the final joint fit, 95 % "
         "intervals with the t quantile):\n\n| effect | χ² before | χ² after | LR p (null) | ΔBIC | CV ratio | backward p | "
         "parameters |\n|---|---|---|---|---|---|---|---|\n";
    for (const auto& k : v["missing_effects"]) {
      std::string params;
      for (auto it = k["parameters"].begin(); it != k["parameters"].end(); ++it)
        params += it.key() + " = " + g3((*it)["value"].get<double>()) + " " + interval((*it)["ci95"]) + " ";
      const Json& by = k["kept_by"];
      t += "| " + k["effect"].get<std::string>() + " | " + g3(k["chi2_before"].get<double>()) + " | " +
           g3(k["chi2_after"].get<double>()) + " | " + num(by, "lr_p") + " (" + by["lr_null"].get<std::string>() +
           ") | " + num(by, "delta_bic") + " | " + num(by, "cv_error_ratio") + " | " +
           (k.contains("backward_check") ? g3(k["backward_check"]["lr_p"].get<double>()) : std::string("–")) + " | " +
           params + "|\n";
    }
  }
  if (d.contains("ambiguity"))
    for (const auto& r : d["ambiguity"]["tests"])
      t += "\n- " + r["effect"].get<std::string>() + " against " + r["against"].get<std::string>() +
           ": Vuong statistic " + g3(r["vuong_statistic"].get<double>()) + ", p = " + g3(r["vuong_p"].get<double>()) +
           ", ΔBIC = " + g3(r["delta_bic"].get<double>()) +
           (r["indistinguishable"].get<bool>() ? ": not distinguishable" : ": distinguishable");
  if (v.contains("discriminating_conditions") && v["discriminating_conditions"].is_array()) {
    t += "\n\nConditions that would tell the rivals apart (predicted responses, separation in standard errors):\n";
    for (const auto& c : v["discriminating_conditions"]) {
      std::string cov, pred;
      for (auto it = c["covariates"].begin(); it != c["covariates"].end(); ++it)
        cov += (cov.empty() ? "" : ", ") + it.key() + " = " + g3(it->get<double>());
      for (auto it = c["predicted"].begin(); it != c["predicted"].end(); ++it)
        pred += (pred.empty() ? "" : ", ") + it.key() + " " + g3(it->get<double>());
      t += "\n- " + cov + ": " + pred + " (" + g3(c["separation_se"].get<double>()) + " SE apart)";
    }
  }
  for (const auto& c : d["candidates"]) {
    if (!c["testable"].get<bool>())
      t += "\n- " + c["effect"].get<std::string>() + ": not testable (" + c["reason"].get<std::string>() + ")";
    if (c["confounded"].get<bool>())
      t += "\n- " + c["effect"].get<std::string>() +
           " is confounded with the calibrated factors (ρ² = " + g3(c["rho2"].get<double>()) +
           "): " + c["suggested_condition"].get<std::string>();
  }
  return t + "\n";
}

}  // namespace ricecal::calibration
