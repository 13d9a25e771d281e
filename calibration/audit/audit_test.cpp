// The audit on synthetic analyze-files: printed values are made from the computed ones
// (rounded as Design-Expert prints them), then one kind of slip is planted; the audit
// must find exactly that explanation, and a clean file must raise none.
#include <catch2/catch.hpp>

#include <cmath>
#include <set>

#include "calibration/analysis/analysis.hpp"
#include "calibration/analysis/term_label.hpp"
#include "calibration/audit/audit.hpp"
#include "calibration/audit/audit_json.hpp"
#include "doe/box_behnken.hpp"
#include "doe/report.hpp"

using namespace ricecal;
using namespace ricecal::calibration;

namespace {

enum class Plant { none, scale, swap, coding, power_of_ten, sign, target, digit, centre, midpoint_centre };

std::string base_json() {
  // 3-factor Box–Behnken with 5 centre points; y from a known quadratic plus a fixed
  // deterministic disturbance (so that the residual and pure error are not zero).
  std::vector<doe::Coding> c = doe::default_coding(3);
  const doe::Design d = doe::box_behnken(c, 5);
  std::string runs, ys;
  for (Eigen::Index i = 0; i < d.coded.rows(); ++i) {
    const double a = d.coded(i, 0), b = d.coded(i, 1), e = d.coded(i, 2);
    const double y = 5 + 1.2 * a - 0.8 * b + 0.5 * e + 0.3 * a * b + 0.15 * a * e - 0.6 * a * a + 0.2 * e * e +
                     0.05 * std::sin(7.0 * static_cast<double>(i));
    runs +=
        std::string(i ? "," : "") + "[" + std::to_string(a) + "," + std::to_string(b) + "," + std::to_string(e) + "]";
    ys += std::string(i ? "," : "") + shortest_text(y);
  }
  return R"({"format": "ricecal-analyze/1", "title": "synthetic",
    "factors": [{"name": "x1", "unit": "mm", "low": 10, "high": 20},
                {"name": "x2", "unit": "MPa", "low": 0.5, "high": 1.5},
                {"name": "x3", "unit": "N/m3", "low": 100, "high": 300}],
    "runs": {"units": "coded", "levels": [)" +
         runs + R"(]},
    "responses": [{"name": "y", "unit": "N", "values": [)" +
         ys + R"(]}],
    "model": "quadratic",
    "goals": [{"response": "y", "goal": "target", "target": 5.5, "measured": {"mean": 5.5, "n": 5, "source": "lab"}}]})";
}

PrintedValue printed(double v, int significant) {
  if (std::abs(v) < 1e-4 && significant == 4 && v >= 0 && v < 1e-4) return *parse_printed("<0.0001");
  return *parse_printed(doe::format_number(v, significant));
}

// A file carrying printed ANOVA and actual-unit equation, with one planted slip.
AnalyzeFile planted(Plant plant, std::vector<LevelSource>& levels) {
  AnalyzeFile f = parse_analyze_file(base_json(), "synthetic.json");
  if (plant == Plant::target) f.goals[0].target = 6.5;
  if (plant == Plant::centre) f.factors[0].centre = 14.0;           // the midpoint of 10 and 20 is 15
  if (plant == Plant::midpoint_centre) f.factors[0].centre = 15.0;  // stated and equal to the midpoint
  const Analysis a = analyze(f);
  const doe::Fit& fit = a.responses[0].full;
  PrintedBlock anova;
  anova.kind = PrintedBlock::Kind::anova;
  anova.source = "Table S1";
  anova.response = "y";
  std::vector<std::string> letters{"A", "B", "C"};
  for (const auto& r : fit.anova.rows) {
    PrintedBlock::Row row;
    row.label = r.source == "Model" || r.source == "Residual" || r.source == "Lack of Fit" ||
                        r.source == "Pure Error" || r.source == "Cor Total"
                    ? r.source
                    : term_name(doe::parse_term(r.source, letters), f.factors);
    const double k = plant == Plant::scale ? 25.0 : 1.0;
    row.cells[0] = printed(k * r.ss, 4);
    row.cells[1] = printed(r.df, 4);
    if (r.source != "Cor Total") row.cells[2] = printed(k * r.ms, 4);
    if (r.f) row.cells[3] = printed(*r.f, 4);
    if (r.p) row.cells[4] = printed(*r.p, 4);
    anova.rows.push_back(row);
  }
  if (plant == Plant::swap)
    for (auto& row : anova.rows) {
      if (row.label == "x1*x2")
        row.label = "x1*x3";
      else if (row.label == "x1*x3")
        row.label = "x1*x2";
    }
  f.printed.push_back(anova);

  PrintedBlock eq;
  eq.kind = PrintedBlock::Kind::coefficients;
  eq.source = "Eq S1";
  eq.response = "y";
  eq.actual_units = true;
  std::vector<doe::Coding> coding = a.coding;
  if (plant == Plant::coding) {
    coding[0].centre = 16.0;  // levels 12..20: a neighbour's levels, not this file's
    coding[0].half_range = 4.0;
  }
  const doe::Polynomial actual = doe::to_actual_units(a.responses[0].coded_full, coding);
  for (std::size_t i = 0; i < actual.terms.size(); ++i) {
    double v = actual.coefficients[i];
    const std::string name = term_name(actual.terms[i], f.factors);
    if (plant == Plant::power_of_ten && name == "x2") v *= 1000.0;
    if (plant == Plant::sign && name == "x1*x2") v = -v;
    PrintedValue pv = printed(v, 6);
    if (plant == Plant::digit && name == "x3") {
      // Change the third significant digit of the printed text (a transcription slip).
      std::string t = pv.text;
      int seen = 0;
      for (char& ch : t)
        if (ch >= '0' && ch <= '9' && (seen > 0 || ch != '0') && ++seen == 3) {
          ch = static_cast<char>('0' + (ch - '0' + 3) % 10);
          break;
        }
      pv = *parse_printed(t);
    }
    eq.entries.push_back({name, pv, ""});
  }
  f.printed.push_back(eq);

  levels = collect_levels(f);
  // A neighbouring file in the same directory whose x1 levels are 12 and 20.
  levels.push_back({"neighbour.json", "x1", {}, "mm", "", 12.0, "low", 0, 0, {}});
  levels.push_back({"neighbour.json", "x1", {}, "mm", "", 20.0, "high", 0, 0, {}});
  return f;
}

std::multiset<std::string> kinds(Plant plant) {
  std::vector<LevelSource> levels;
  const AnalyzeFile f = planted(plant, levels);
  const FileAudit audit = audit_file(f, analyze(f), levels);
  std::multiset<std::string> k;
  for (const auto& e : audit.explanations) k.insert(e.kind);
  return k;
}

}  // namespace

TEST_CASE("A clean synthetic file agrees everywhere and raises no explanation", "[calibration][audit]") {
  std::vector<LevelSource> levels;
  const AnalyzeFile f = planted(Plant::none, levels);
  const FileAudit audit = audit_file(f, analyze(f), levels);
  CHECK(audit.disagreeing() == 0);
  CHECK(audit.agreeing() > 60);
  CHECK(audit.explanations.empty());
}

TEST_CASE("The audit finds a planted scale factor of 25 across an ANOVA table", "[calibration][audit]") {
  std::vector<LevelSource> levels;
  const AnalyzeFile f = planted(Plant::scale, levels);
  const FileAudit audit = audit_file(f, analyze(f), levels);
  REQUIRE(audit.explanations.size() == 1);
  CHECK(audit.explanations[0].kind == "scale_factor");
  CHECK(audit.explanations[0].text.find("k = 25 = 5^2") != std::string::npos);
  CHECK(audit.explanations[0].cells == audit.disagreeing());
}

TEST_CASE("The audit finds two swapped term labels in an ANOVA table", "[calibration][audit]") {
  CHECK(kinds(Plant::swap) == std::multiset<std::string>{"label", "label"});
}

TEST_CASE("The audit finds the coding that reproduces an actual-unit equation", "[calibration][audit]") {
  std::vector<LevelSource> levels;
  const AnalyzeFile f = planted(Plant::coding, levels);
  const FileAudit audit = audit_file(f, analyze(f), levels);
  REQUIRE(!audit.explanations.empty());
  CHECK(audit.explanations[0].kind == "coding");
  CHECK(audit.explanations[0].text.find("x1 centre 16") != std::string::npos);
  CHECK(audit.explanations[0].cells == audit.disagreeing());
  for (const auto& e : audit.explanations) CHECK(e.kind == "coding");
}

TEST_CASE("The audit finds a power-of-ten slip in one coefficient", "[calibration][audit]") {
  CHECK(kinds(Plant::power_of_ten) == std::multiset<std::string>{"power_of_ten"});
}

TEST_CASE("The audit finds a sign slip in one coefficient", "[calibration][audit]") {
  CHECK(kinds(Plant::sign) == std::multiset<std::string>{"sign"});
}

TEST_CASE("The audit finds a target that differs from its measurement", "[calibration][audit]") {
  CHECK(kinds(Plant::target) == std::multiset<std::string>{"target"});
}

TEST_CASE("The audit finds a single changed digit in one coefficient", "[calibration][audit]") {
  CHECK(kinds(Plant::digit) == std::multiset<std::string>{"digit"});
}

TEST_CASE("The audit reports a stated centre level that is not the midpoint of the -1/+1 levels",
          "[calibration][audit]") {
  // The printed equation is made with the file's coding (coded 0 = midpoint 15), as
  // Design-Expert codes: refitted with the middle-level runs at the stated 14 it no longer holds.
  std::vector<LevelSource> levels;
  const AnalyzeFile f = planted(Plant::centre, levels);
  const FileAudit audit = audit_file(f, analyze(f), levels);
  REQUIRE(audit.explanations.size() == 1);
  const Explanation& e = audit.explanations[0];
  CHECK(e.kind == "centre_level");
  CHECK(e.cells == 1);
  CHECK_THAT(e.text, Catch::Contains("the printed centre level 14 of x1 is not the midpoint 15 of its -1/+1 levels 10 "
                                     "and 20 (on that scale it is coded -0.2000)"));
  CHECK_THAT(e.text, Catch::Contains("Eq S1 is reproduced in 10 of 10 printed terms with those runs coded 0"));
  CHECK_THAT(e.text, Catch::Contains("computed as if the middle-level runs had been made at the midpoint 15"));
  CHECK(kinds(Plant::midpoint_centre).empty());
  // `reproduce --json` carries the finding and the cell it explains.
  const auto j = audit_json(audit);
  CHECK(j["explanations"][0]["kind"] == "centre_level");
  bool cell = false;
  for (const auto& b : j["blocks"])
    for (const auto& c : b["cells"])
      if (c["row"] == "x1" && c["column"] == "centre") cell = c["explanation"] == 1 && c["agrees"] == false;
  CHECK(cell);
}
