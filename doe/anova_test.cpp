// ANOVA and fit statistics against the seed article's Tables 9, 11 and 15, compared
// at the printed precision (decimals as printed). Cells the data do not reproduce
// are tested against what the data imply (independently recomputed with numpy/scipy
// lstsq on the same tables) and listed in the comments.
#include "doe/anova.hpp"

#include <catch2/catch.hpp>
#include <string>

#include "doe/fit.hpp"
#include "doe/testdata/seed_article.hpp"
#include "doe/testdata/test_support.hpp"

using namespace ricecal::doe;
using namespace ricecal::doe::testing;

namespace {
struct Printed {
  const char* source;  // our row label
  double ss;
  int ss_dec;
  double df;
  double f;  // < 0: not printed
  int f_dec;
  double p;  // < 0: printed "< 0.0001"; NaN: not printed
};

void check_rows(const Fit& fit, const std::vector<Printed>& rows) {
  for (const auto& r : rows) {
    INFO("row " << r.source);
    const AnovaRow* a = fit.anova.row(r.source);
    REQUIRE(a != nullptr);
    CHECK(matches_printed(a->ss, r.ss, r.ss_dec));
    CHECK(a->df == r.df);
    if (r.f >= 0.0) {
      REQUIRE(a->f.has_value());
      CHECK(matches_printed(*a->f, r.f, r.f_dec));
    }
    if (std::isnan(r.p)) continue;
    REQUIRE(a->p.has_value());
    if (r.p < 0.0)
      CHECK(*a->p < 1e-4);
    else
      CHECK(matches_printed(*a->p, r.p, 4));
  }
}
const double none = std::numeric_limits<double>::quiet_NaN();
}  // namespace

TEST_CASE("Table 9 primary bending force ANOVA reproduces from the Table 8 data", "[doe]") {
  const Fit f = fit_model(Model::quadratic(3), table8_coded(), table8_y1());
  check_rows(f, {{"Model", 0.3302, 4, 9, 26.64, 2, 0.0001},
                 {"A", 0.1215, 4, 1, 88.25, 2, -1},
                 {"B", 0.0792, 4, 1, 57.51, 2, 0.0001},
                 {"C", 0.0202, 4, 1, 14.67, 2, 0.0065},
                 {"AB", 0.0005, 4, 1, 0.3515, 4, 0.5719},
                 {"AC", 0.0002, 4, 1, 0.1227, 4, 0.7364},
                 {"BC", 0.0085, 4, 1, 6.15, 2, 0.0423},
                 {"A^2", 0.0094, 4, 1, 6.80, 2, 0.0351},
                 {"B^2", 0.0002, 4, 1, 0.1652, 4, 0.6966},
                 {"C^2", 0.0875, 4, 1, 63.53, 2, -1},
                 {"Residual", 0.0096, 4, 7, -1, 0, none},
                 {"Lack of Fit", 0.0041, 4, 3, 0.9764, 4, 0.4872},
                 {"Pure Error", 0.0056, 4, 4, -1, 0, none},
                 {"Cor Total", 0.3399, 4, 16, -1, 0, none}});
  CHECK(matches_printed(f.anova.row("Residual")->ms, 0.0014, 4));
  // Printed text: "R > 0.98, R² > 0.97, Adj R² > 0.935 for all three".
  CHECK(std::sqrt(f.statistics.r2) > 0.98);
  CHECK(f.statistics.r2 > 0.97);
  CHECK(f.statistics.adj_r2 > 0.935);
}

TEST_CASE("Table 9 secondary bending force ANOVA reproduces from the Table 8 data", "[doe]") {
  const Fit f = fit_model(Model::quadratic(3), table8_coded(), table8_y2());
  check_rows(f, {{"Model", 0.3486, 4, 9, 25.65, 2, 0.0002},
                 {"A", 0.1405, 4, 1, 93.00, 2, -1},
                 {"B", 0.0711, 4, 1, 47.05, 2, 0.0002},
                 {"C", 0.0406, 4, 1, 26.89, 2, 0.0013},
                 {"AB", 0.0003, 4, 1, 0.1695, 4, 0.6929},
                 {"AC", 0.0001, 4, 1, 0.0424, 4, 0.8428},
                 {"BC", 0.0137, 4, 1, 9.06, 2, 0.0196},
                 {"A^2", 0.0389, 4, 1, 25.77, 2, 0.0014},
                 {"B^2", 0.0018, 4, 1, 1.19, 2, 0.3117},
                 {"C^2", 0.0354, 4, 1, 23.42, 2, 0.0019},
                 {"Residual", 0.0106, 4, 7, -1, 0, none},
                 {"Lack of Fit", 0.0048, 4, 3, 1.11, 2, 0.4426},
                 {"Pure Error", 0.0058, 4, 4, -1, 0, none},
                 {"Cor Total", 0.3592, 4, 16, -1, 0, none}});
  CHECK(std::sqrt(f.statistics.r2) > 0.98);
  CHECK(f.statistics.r2 > 0.97);
  // NOT reproduced: the text claims Adj R² > 0.935 for all three responses; the data give
  // Adj R² = 0.93273 for the secondary force (numpy: 1 − (0.0105718/7)/(0.359216/16)).
  CHECK(matches_printed(f.statistics.adj_r2, 0.93273, 5));
}

TEST_CASE("Table 9 tertiary bending force ANOVA reproduces from the Table 8 data", "[doe]") {
  const Fit f = fit_model(Model::quadratic(3), table8_coded(), table8_y3());
  check_rows(f, {{"Model", 0.6912, 4, 9, 34.42, 2, -1},
                 {"A", 0.2790, 4, 1, 125.05, 2, -1},
                 {"B", 0.1496, 4, 1, 67.05, 2, -1},
                 {"C", 0.0925, 4, 1, 41.44, 2, 0.0004},
                 {"AB", 0.0204, 4, 1, 9.17, 2, 0.0192},
                 {"AC", 0.0001, 4, 1, 0.0645, 4, 0.8068},
                 {"BC", 0.0100, 4, 1, 4.48, 2, 0.0720},
                 {"A^2", 0.0237, 4, 1, 10.60, 2, 0.0139},
                 {"B^2", 0.0064, 4, 1, 2.86, 2, 0.1345},
                 {"C^2", 0.0991, 4, 1, 44.44, 2, 0.0003},
                 {"Residual", 0.0156, 4, 7, -1, 0, none},
                 {"Lack of Fit", 0.0063, 4, 3, 0.8945, 4, 0.5172},
                 {"Pure Error", 0.0093, 4, 4, -1, 0, none},
                 {"Cor Total", 0.7068, 4, 16, -1, 0, none}});
  CHECK(f.statistics.adj_r2 > 0.935);
}

TEST_CASE("Table 11 Plackett-Burman threshing ANOVA reproduces from the Table 10 data", "[doe]") {
  const Fit f = fit_model(Model::linear(5), table10_coded(), table10_y4());
  check_rows(f, {{"Model", 112.2, 1, 5, 12.61, 2, 0.0039},
                 {"A", 15.32, 2, 1, 8.61, 2, 0.0261},
                 {"B", 32.34, 2, 1, 18.17, 2, 0.0053},
                 {"C", 40.19, 2, 1, 22.58, 2, 0.0032},
                 {"D", 2.96, 2, 1, 1.66, 2, 0.2446},
                 {"E", 21.39, 2, 1, 12.02, 2, 0.0134},
                 {"Residual", 10.68, 2, 6, -1, 0, none},
                 {"Cor Total", 122.87, 2, 11, -1, 0, none}});
  CHECK(matches_printed(f.anova.row("Model")->ms, 22.44, 2));
  CHECK(matches_printed(f.anova.row("Residual")->ms, 1.78, 2));
  // Unreplicated screening design: no pure error, reported rather than omitted silently.
  CHECK(f.anova.lack_of_fit_note == "not computable: no replicated points");
  // Eq 18 (coded): intercept 38.78 and x1, x3, x4, x5 reproduce at printed precision ...
  CHECK(matches_printed(f.beta(0), 38.78, 2));
  CHECK(matches_printed(f.beta(1), -1.13, 2));
  CHECK(matches_printed(f.beta(3), -1.83, 2));
  CHECK(matches_printed(f.beta(4), -0.4967, 4));
  CHECK(f.beta(5) == Approx(-1.335).epsilon(1e-9));  // printed −1.33: −1.335 is a rounding tie, consistent
  // ... NOT reproduced: x2 printed −1.647; the data give −1.641667 (= −19.7/12).
  CHECK(f.beta(2) == Approx(-1.641666667).epsilon(1e-9));
}

TEST_CASE("Table 15 threshing BBD ANOVA reproduces from the Table 14 data", "[doe]") {
  const Fit f = fit_model(Model::quadratic(4), table14_coded(), table14_y4());
  // The fourth factor is x5; the article labels its interactions x1x4, x2x4, x3x4 (label slip,
  // the numbers belong to AD = x1x5, BD = x2x5, CD = x3x5).
  check_rows(f, {{"Model", 73.19, 2, 14, 24.16, 2, -1},
                 {"A", 5.51, 2, 1, 25.46, 2, 0.0001},
                 {"B", 15.92, 2, 1, 73.56, 2, -1},
                 {"C", 19.71, 2, 1, 91.11, 2, -1},
                 {"D", 11.70, 2, 1, 54.09, 2, -1},
                 {"AB", 2.59, 2, 1, 11.98, 2, 0.0032},
                 {"AC", 1.88, 2, 1, 8.68, 2, 0.0095},
                 {"AD", 0.308, 3, 1, 1.42, 2, 0.2502},
                 {"BC", 2.19, 2, 1, 10.12, 2, 0.0058},
                 {"BD", 1.69, 2, 1, 7.81, 2, 0.0130},
                 {"CD", 0.0441, 4, 1, 0.2038, 4, 0.6577},
                 {"A^2", 5.84, 2, 1, 27.01, 2, -1},
                 {"B^2", 0.5005, 4, 1, 2.31, 2, 0.1478},
                 {"C^2", 0.9116, 4, 1, 4.21, 2, 0.0568},
                 {"D^2", 3.24, 2, 1, 14.98, 2, 0.0014},
                 {"Residual", 3.46, 2, 16, -1, 0, none},
                 {"Lack of Fit", 1.94, 2, 10, 0.7618, 4, 0.6650},
                 {"Pure Error", 1.53, 2, 6, -1, 0, none},
                 {"Cor Total", 76.65, 2, 30, -1, 0, none}});
  CHECK(matches_printed(f.anova.row("Residual")->ms, 0.2164, 4));
  CHECK(matches_printed(f.anova.row("Pure Error")->ms, 0.2542, 4));
  // printed: R = 0.977, R² = 0.9548, Adj R² = 0.9153
  CHECK(matches_printed(std::sqrt(f.statistics.r2), 0.977, 3));
  CHECK(matches_printed(f.statistics.r2, 0.9548, 4));
  CHECK(matches_printed(f.statistics.adj_r2, 0.9153, 4));
}

TEST_CASE("Fit statistics follow Design-Expert's definitions", "[doe]") {
  // Definitions of doe_anchors §1.2-1.4 checked on the Table 8 primary response, against
  // numbers recomputed independently with numpy (same formulas, not this code).
  const Fit f = fit_model(Model::quadratic(3), table8_coded(), table8_y1());
  const auto& s = f.statistics;
  CHECK(s.std_dev == Approx(0.0371095).epsilon(1e-5));
  CHECK(s.mean == Approx(0.962235).epsilon(1e-6));
  CHECK(s.cv_pct == Approx(3.85659).epsilon(1e-5));
  CHECK(s.pred_r2 == Approx(0.782579).epsilon(1e-5));
  CHECK(s.press == Approx(0.073895).epsilon(1e-5));
  CHECK(s.adeq_precision == Approx(18.6303).epsilon(1e-5));
  // identities
  CHECK(s.std_dev * s.std_dev == Approx(f.anova.row("Residual")->ms).epsilon(1e-12));
  CHECK(s.pred_r2 == Approx(1.0 - s.press / f.anova.row("Cor Total")->ss).epsilon(1e-12));
}
