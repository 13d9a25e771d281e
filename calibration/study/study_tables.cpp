// The CSV files of a study report: one per design (screening, each surface
// attempt), the path, the effects and the verification runs.
#include "calibration/analysis/printed_value.hpp"
#include "calibration/study/study_report.hpp"

namespace ricecal::calibration {

using Json = nlohmann::ordered_json;

namespace {

std::string cell(const Json& v) {
  if (v.is_number()) return shortest_text(v.get<double>());
  if (v.is_boolean()) return v.get<bool>() ? "true" : "false";
  if (v.is_string()) return v.get<std::string>();
  if (v.is_null()) return "";
  return v.dump();
}

std::string design_csv(const Json& table, const Json& factors) {
  std::string out = "run,point,seed";
  for (const auto& f : factors) out += "," + f["name"].get<std::string>();
  const Json& runs = table["runs"];
  if (!runs.empty())
    for (auto it = runs[0]["responses"].begin(); it != runs[0]["responses"].end(); ++it)
      out += "," + it.key() + "," + it.key() + "_predicted," + it.key() + "_residual";
  out += "\n";
  for (const auto& r : runs) {
    out += cell(r["run"]) + "," + cell(r["point"]) + "," + cell(r["seed"]);
    for (const auto& f : factors) out += "," + cell(r["actual"][f["name"].get<std::string>()]);
    for (auto it = r["responses"].begin(); it != r["responses"].end(); ++it)
      out += "," + cell(it.value()) + "," + cell(r["predicted"].value(it.key(), Json())) + "," +
             cell(r["residual"].value(it.key(), Json()));
    out += "\n";
  }
  return out;
}

}  // namespace

std::vector<std::pair<std::string, std::string>> study_tables(const Json& r) {
  std::vector<std::pair<std::string, std::string>> out;
  const Json& factors = r["factors"];
  for (const auto& s : r["stages"]) {
    const std::string kind = s["kind"].get<std::string>();
    if (kind == "screening") {
      out.emplace_back("screening_design.csv", design_csv(s["table"], factors));
      std::string e = "factor,coefficient,effect,effect_pct_of_mean,std_error,t,p,significant,no_effect\n";
      for (const auto& x : s["effects"])
        e += cell(x["factor"]) + "," + cell(x["coefficient"]) + "," + cell(x["effect"]) + "," +
             cell(x["effect_pct_of_mean"]) + "," + cell(x["std_error"]) + "," + cell(x["t"]) + "," + cell(x["p"]) +
             "," + cell(x["significant"]) + "," + cell(x["no_effect"]) + "\n";
      out.emplace_back("screening_effects.csv", e);
    } else if (kind == "path") {
      std::string p = "step";
      for (const auto& f : factors) p += "," + f["name"].get<std::string>();
      p += "," + s["response"].get<std::string>() + ",chosen\n";
      for (const auto& st : s["steps"]) {
        p += cell(st["step"]);
        for (const auto& f : factors) p += "," + cell(st["actual"][f["name"].get<std::string>()]);
        p += "," + cell(st["response"]) + "," + cell(st["chosen"]) + "\n";
      }
      out.emplace_back("path.csv", p);
    } else if (kind == "surface") {
      for (const auto& a : s["attempts"])
        out.emplace_back("surface_design_" + std::to_string(a["extension"].get<int>()) + ".csv",
                         design_csv(a["table"], factors));
    } else if (kind == "verification") {
      std::string v = "seed";
      for (const auto& q : s["responses"]) v += "," + q["name"].get<std::string>();
      v += "\n";
      const Json& seeds = s["seeds"];
      for (std::size_t i = 0; i < seeds.size(); ++i) {
        v += cell(seeds[i]);
        for (const auto& q : s["responses"]) v += "," + cell(q["values"][i]);
        v += "\n";
      }
      out.emplace_back("verification.csv", v);
    }
  }
  if (r["calibration"].contains("factors")) {
    std::string c = "factor,unit,value,varied,no_effect,article,ratio_to_article\n";
    for (const auto& f : r["calibration"]["factors"])
      c += cell(f["name"]) + "," + cell(f["unit"]) + "," + cell(f["value"]) + "," + cell(f["varied"]) + "," +
           cell(f["no_effect"]) + "," + cell(f.value("article", Json())) + "," +
           cell(f.value("ratio_to_article", Json())) + "\n";
    out.emplace_back("calibration.csv", c);
  }
  return out;
}

}  // namespace ricecal::calibration
