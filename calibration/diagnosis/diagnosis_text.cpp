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
  t += "Base fit to every condition: χ² = " + g3(d["fit_before"]["chi2"].get<double>()) + " on " +
       std::to_string(d["fit_before"]["dof"].get<int>()) + " dof";
  if (d["fit_before"]["p"].is_number()) t += ", p = " + g3(d["fit_before"]["p"].get<double>());
  t += ".\n\n| effect | LM | Holm p | predicted Δχ² | ρ² | χ² after | ΔAICc | ΔBIC | evidence | CV ratio | parameters "
       "|\n"
       "|---|---|---|---|---|---|---|---|---|---|---|\n";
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
         num(c, "delta_aicc") + " | " + num(c, "delta_bic") + " | " + c.value("evidence", "–") + " | " +
         num(c, "cv_error_ratio") + " | " + params + " |\n";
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
