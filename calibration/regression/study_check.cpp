#include "calibration/regression/study_check.hpp"

#include <cmath>

#include "calibration/analysis/printed_value.hpp"
#include "calibration/error.hpp"

namespace ricecal::calibration {

using Json = nlohmann::ordered_json;

bool is_study_result(const Json& j) {
  return j.is_object() && j.contains("format") && j["format"] == "ricecal-study-result/1";
}

namespace {

struct Compare {
  double rtol;
  std::vector<MovedValue> moved;

  void number(const std::string& path, const Json& g, const Json& r) {
    const bool gn = g.is_number(), rn = r.is_number();
    if (!gn && !rn) return;
    if (gn != rn) {
      moved.push_back({path, gn ? shortest_text(g.get<double>()) : "(absent)",
                       rn ? shortest_text(r.get<double>()) : "(absent)", INFINITY});
      return;
    }
    const double a = g.get<double>(), b = r.get<double>(), scale = std::max(std::abs(a), std::abs(b));
    if (std::abs(a - b) > rtol * scale + 1e-300)
      moved.push_back({path, shortest_text(a), shortest_text(b), scale > 0 ? std::abs(a - b) / scale : INFINITY});
  }

  void analysis(const std::string& path, const Json& g, const Json& r) {
    if (!g.is_object()) return;
    if (!r.is_object()) {
      moved.push_back({path + "/analysis", "present", "(absent)", INFINITY});
      return;
    }
    CheckOptions o;
    o.rtol = rtol;
    for (auto m : check_result(r, g, o)) {
      m.path = path + "/" + m.path;
      moved.push_back(m);
    }
  }

  void table(const std::string& path, const Json& g, const Json& r) {
    const Json& gr = g["runs"];
    const Json empty = Json::array();
    const Json& rr = r.is_object() && r.contains("runs") ? r["runs"] : empty;
    if (gr.size() != rr.size()) {
      moved.push_back(
          {path + "/runs", std::to_string(gr.size()) + " runs", std::to_string(rr.size()) + " runs", INFINITY});
      return;
    }
    for (std::size_t i = 0; i < gr.size(); ++i)
      for (auto it = gr[i]["responses"].begin(); it != gr[i]["responses"].end(); ++it)
        number(path + "/run " + std::to_string(i + 1) + "/" + it.key(), it.value(),
               rr[i]["responses"].value(it.key(), Json()));
  }
};

}  // namespace

std::vector<MovedValue> check_study_result(const Json& result, const Json& golden, const CheckOptions& options) {
  if (auto m = options.validate(); !m.empty()) throw Error("check.input.401", "--rtol", m.front());
  for (const auto* j : {&golden, &result})
    if (!is_study_result(*j) || !(*j).contains("stages") || !(*j)["stages"].is_array())
      throw Error(
          "check.input.401", j == &golden ? "golden" : "result",
          "not a study result (expected \"format\": \"ricecal-study-result/1\"; make one with `ricecal run STUDY`)");
  Compare c{options.rtol, {}};
  if (golden["status"] != result["status"])
    c.moved.push_back({"status", golden["status"].dump(), result["status"].dump(), INFINITY});
  const Json& gs = golden["stages"];
  const Json& rs = result["stages"];
  for (std::size_t i = 0; i < gs.size(); ++i) {
    const std::string kind = gs[i]["kind"].get<std::string>();
    if (i >= rs.size() || rs[i]["kind"] != kind) {
      c.moved.push_back({kind, "stage present", "(absent)", INFINITY});
      continue;
    }
    const Json& g = gs[i];
    const Json& r = rs[i];
    if (kind == "screening") {
      c.table(kind + "/table", g["table"], r["table"]);
      c.analysis(kind, g["analysis"], r["analysis"]);
    } else if (kind == "path") {
      if (g["steps"].size() != r["steps"].size())
        c.moved.push_back(
            {kind + "/steps", std::to_string(g["steps"].size()), std::to_string(r["steps"].size()), INFINITY});
      for (std::size_t k = 0; k < std::min(g["steps"].size(), r["steps"].size()); ++k)
        c.number(kind + "/step " + g["steps"][k]["step"].dump() + "/response", g["steps"][k]["response"],
                 r["steps"][k]["response"]);
      c.number(kind + "/chosen_step", g["chosen_step"], r["chosen_step"]);
    } else if (kind == "surface") {
      const Json& ga = g["attempts"];
      const Json& ra = r["attempts"];
      if (ga.size() != ra.size())
        c.moved.push_back({kind + "/attempts", std::to_string(ga.size()), std::to_string(ra.size()), INFINITY});
      for (std::size_t k = 0; k < std::min(ga.size(), ra.size()); ++k) {
        const std::string p = kind + "[" + std::to_string(k) + "]";
        c.table(p + "/table", ga[k]["table"], ra[k]["table"]);
        c.analysis(p, ga[k]["analysis"], ra[k]["analysis"]);
      }
    } else if (kind == "least_squares") {
      for (std::size_t k = 0; k < g["parameters"].size() && k < r["parameters"].size(); ++k) {
        const std::string p = kind + "/" + g["parameters"][k]["factor"].get<std::string>();
        c.number(p + "/value", g["parameters"][k]["value"], r["parameters"][k]["value"]);
        c.number(p + "/std_error", g["parameters"][k]["std_error"], r["parameters"][k]["std_error"]);
      }
      c.number(kind + "/chi2", g["chi2"], r["chi2"]);
    } else if (kind == "verification") {
      for (std::size_t k = 0; k < g["responses"].size() && k < r["responses"].size(); ++k) {
        const std::string p = kind + "/" + g["responses"][k]["name"].get<std::string>();
        c.number(p + "/mean", g["responses"][k]["mean"], r["responses"][k]["mean"]);
        c.number(p + "/rel_error_pct", g["responses"][k].value("rel_error_pct", Json()),
                 r["responses"][k].value("rel_error_pct", Json()));
      }
    }
  }
  return c.moved;
}

}  // namespace ricecal::calibration
