// The seed article's statistics recomputed from its data (studies/paper) and set
// against what it printed: where the article is self-consistent every printed value
// must agree to its printed precision, and every disagreement must carry the
// explanation the audit found. Printed values live in the analyze-files; the
// expectations below are the verdicts.
#include <catch2/catch.hpp>

#include <map>

#include "calibration/analysis/analysis.hpp"
#include "calibration/audit/audit.hpp"

using namespace ricecal::calibration;

namespace {
struct Reproduction {
  std::map<std::string, FileAudit> audits;  // by file name
};

const Reproduction& reproduction() {
  static const Reproduction r = [] {
    Reproduction out;
    std::vector<AnalyzeFile> files;
    std::vector<LevelSource> levels;
    for (const char* n :
         {"01_pb_bending_primary", "02_pb_bending_secondary", "03_pb_bending_tertiary", "04_bbd_bending_primary",
          "05_bbd_bending_secondary", "06_bbd_bending_tertiary", "07_pb_threshing", "08_bbd_threshing"}) {
      files.push_back(read_analyze_file(std::string("studies/paper/") + n + ".json"));
      files.back().name = std::string(n) + ".json";
      auto l = collect_levels(files.back());
      levels.insert(levels.end(), l.begin(), l.end());
    }
    for (const auto& f : files) out.audits.emplace(f.name, audit_file(f, analyze(f), levels));
    return out;
  }();
  return r;
}

const BlockComparison& block(const std::string& file, const std::string& title_start) {
  for (const auto& b : reproduction().audits.at(file).blocks)
    if (b.title.rfind(title_start, 0) == 0) return b;
  FAIL("no block " << title_start << " in " << file);
  throw;
}

std::size_t disagreeing(const BlockComparison& b) { return b.cells.size() - b.agreeing(); }

bool has(const std::string& file, const std::string& kind, const std::string& text) {
  for (const auto& e : reproduction().audits.at(file).explanations)
    if (e.kind == kind && e.text.find(text) != std::string::npos) return true;
  return false;
}
}  // namespace

TEST_CASE("Table 9 (BBD bending ANOVA) agrees cell by cell for all three stalks", "[paper]") {
  for (const char* f :
       {"04_bbd_bending_primary.json", "05_bbd_bending_secondary.json", "06_bbd_bending_tertiary.json"}) {
    const auto& b = block(f, "Table 9");
    CHECK(b.cells.size() == 63);
    CHECK(disagreeing(b) == 0);
  }
}

TEST_CASE("Eqs 15 and 16 agree term by term, and Eq 17 but for one digit slip in z5", "[paper]") {
  CHECK(disagreeing(block("04_bbd_bending_primary.json", "Eq (15)")) == 0);
  CHECK(disagreeing(block("05_bbd_bending_secondary.json", "Eq (16)")) == 0);
  CHECK(disagreeing(block("06_bbd_bending_tertiary.json", "Eq (17)")) == 1);
  CHECK(has("06_bbd_bending_tertiary.json", "digit", "4.542998"));
}

TEST_CASE("Table 11 and Eq 18 (PB threshing) agree except one digit of x2", "[paper]") {
  CHECK(disagreeing(block("07_pb_threshing.json", "Table 11")) == 0);
  CHECK(disagreeing(block("07_pb_threshing.json", "Eq (18)")) == 1);
  CHECK(has("07_pb_threshing.json", "digit", "-1.647"));
}

TEST_CASE("Table 5 is 25 times the sums of squares of Table 4's data", "[paper]") {
  for (const char* f : {"01_pb_bending_primary.json", "02_pb_bending_secondary.json", "03_pb_bending_tertiary.json"}) {
    const auto& b = block(f, "Table 5");
    CHECK(disagreeing(b) == 15);  // every SS and MS cell; df, F, p agree
    CHECK(has(f, "scale_factor", "k = 25 = 5^2"));
    CHECK(has(f, "scale_factor", "explains 15 of 15"));
  }
  CHECK(disagreeing(block("01_pb_bending_primary.json", "Eq (12)")) == 0);
  CHECK(disagreeing(block("02_pb_bending_secondary.json", "Eq (13)")) == 0);
}

TEST_CASE("Table 15 agrees except three rows labelled x4 that belong to x5", "[paper]") {
  const auto& b = block("08_bbd_threshing.json", "Table 15");
  CHECK(disagreeing(b) == 15);
  for (const char* label : {"\"x1x4\"", "\"x2x4\"", "\"x3x4\""}) CHECK(has("08_bbd_threshing.json", "label", label));
  CHECK(has("08_bbd_threshing.json", "label", "x1*x5"));
  CHECK(disagreeing(block("08_bbd_threshing.json", "Section 3.2.2 text: fit")) == 0);
}

TEST_CASE("The threshing target 38.71 is not the 45-degree measurement 39.71", "[paper]") {
  CHECK(has("08_bbd_threshing.json", "target", "against the target"));
  CHECK(has("07_pb_threshing.json", "target", "single digit slip"));
}

TEST_CASE("The primary-stalk relative error 4.46 % is divided by the simulated mean", "[paper]") {
  CHECK(has("04_bbd_bending_primary.json", "relative_error", "|mean - target|/mean"));
}

TEST_CASE("Eq 19 is reproduced with the coding its own terms imply, plus a sign and a power-of-ten slip", "[paper]") {
  const auto& b = block("08_bbd_threshing.json", "Eq (19)");
  CHECK(disagreeing(b) == 9);  // with the file's (Table 13) coding only 2 of 11 terms agree
  CHECK(has("08_bbd_threshing.json", "coding", "reproduces 9 of 11 printed terms"));
  CHECK(has("08_bbd_threshing.json", "coding", "levels 2.47500e+09 .. 3.32500e+09"));
  CHECK(has("08_bbd_threshing.json", "coding", "levels 2.65625 .. 4.21875"));
  CHECK(has("08_bbd_threshing.json", "sign", "Intercept"));
  CHECK(has("08_bbd_threshing.json", "power_of_ten", "z2*z5"));
  for (const auto& e : reproduction().audits.at("08_bbd_threshing.json").explanations)
    if (e.block.rfind("Eq (19)", 0) == 0) CHECK(e.kind != "unexplained");
}

TEST_CASE("The threshing optimum meets 38.71 only with the coding that reproduces Eq 19", "[paper]") {
  CHECK(disagreeing(block("08_bbd_threshing.json", "Section 3.2.2 text: optimum")) == 1);
  CHECK(has("08_bbd_threshing.json", "optimum", "the optimum was searched with that coding"));
  CHECK(has("08_bbd_threshing.json", "levels", "the analysis used the path steps"));
}

TEST_CASE("Table 6: one transposed digit (tertiary 1.1025) and two secondary steps off their progression", "[paper]") {
  CHECK(has("03_pb_bending_tertiary.json", "digit", "1.1025"));
  CHECK(disagreeing(block("02_pb_bending_secondary.json", "Table 6, secondary stalk: path")) == 2);
  CHECK(has("02_pb_bending_secondary.json", "unexplained", "step 2 x1"));
  CHECK(disagreeing(block("01_pb_bending_primary.json", "Table 6, primary stalk: path")) == 0);
}

TEST_CASE("The bending optima meet their targets on the data's reduced models", "[paper]") {
  for (const char* f :
       {"04_bbd_bending_primary.json", "05_bbd_bending_secondary.json", "06_bbd_bending_tertiary.json"}) {
    const auto& b = block(f, "Section 3.1.2 text: optimum");
    for (const auto& c : b.cells)
      if (c.row == "y at printed optimum") CHECK(c.agrees);
  }
}

TEST_CASE("The secondary and tertiary centre levels (1.0e12, 0.825) are not the midpoints that reproduce Eqs 16-17",
          "[paper]") {
  // Table 7 prints centre levels that are not the midpoints of the ±1 levels; coded 0 at the
  // midpoint (1.045e12, 0.87) is what reproduces Eqs 16 and 17 term by term.
  CHECK(disagreeing(block("05_bbd_bending_secondary.json", "factor x1: printed centre level")) == 1);
  CHECK(has("05_bbd_bending_secondary.json", "centre_level",
            "printed centre level 1e+12 of x1 is not the midpoint 1.045e+12"));
  CHECK(has("05_bbd_bending_secondary.json", "centre_level", "Eq (16) is reproduced in 7 of 7 printed terms"));
  CHECK(disagreeing(block("06_bbd_bending_tertiary.json", "factor x5: printed centre level")) == 1);
  CHECK(
      has("06_bbd_bending_tertiary.json", "centre_level", "printed centre level 0.825 of x5 is not the midpoint 0.87"));
  CHECK(has("06_bbd_bending_tertiary.json", "centre_level", "Eq (17) is reproduced in 6 of 7 printed terms"));
  // The other BBD files print centres that are their midpoints.
  for (const char* f : {"04_bbd_bending_primary.json", "08_bbd_threshing.json"})
    for (const auto& e : reproduction().audits.at(f).explanations) CHECK(e.kind != "centre_level");
}
