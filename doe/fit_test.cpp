#include "doe/fit.hpp"

#include <catch2/catch.hpp>
#include <limits>

#include "doe/factorial.hpp"
#include "doe/testdata/test_support.hpp"

using namespace ricecal::doe;
using ricecal::doe::testing::error_id;

namespace {
// Relative agreement to `digits` significant digits.
void check_rel(double value, double certified, double rel) {
  INFO("value " << value << " certified " << certified);
  CHECK(std::abs(value - certified) <= rel * std::abs(certified));
}

// Non-orthogonal two-factor data set (11 distinct points of a 3² grid with holes, replicates at
// the centre and at (1,1), one off-grid point). Reference numbers below were produced once with
// statsmodels 0.13.5 (Debian python3-statsmodels):
//   smf.ols('y ~ A + B + A:B + I(A**2) + I(B**2)', df).fit(); anova_lm(m, typ=1) / anova_lm(m, typ=3);
//   m.params, m.bse, m.pvalues, m.conf_int(0.05), get_influence() (hat, studentized, Cook),
//   variance_inflation_factor(exog, i), get_prediction({A: 0.3, B: -0.2}).summary_frame(0.05).
const double pts[12][2] = {{-1, -1}, {0, -1}, {1, -1}, {-1, 0}, {0, 0}, {1, 0},
                           {0, 1},   {1, 1},  {0, 0},  {0, 0},  {1, 1}, {0.5, -0.5}};
const double resp[12] = {12.1, 13.9, 16.2, 13.0, 15.8, 17.9, 15.1, 19.6, 15.3, 16.1, 20.2, 16.4};

Fit nonorthogonal_fit(SumOfSquaresType t) {
  Eigen::MatrixXd c(12, 2);
  Eigen::VectorXd y(12);
  for (int i = 0; i < 12; ++i) {
    c(i, 0) = pts[i][0];
    c(i, 1) = pts[i][1];
    y(i) = resp[i];
  }
  FitOptions o;
  o.ss_type = t;
  return fit_model(Model::quadratic(2), c, y, {}, o);
}
}  // namespace

TEST_CASE("NIST StRD Longley: certified coefficients, standard errors and ANOVA to 8 digits", "[doe]") {
  // Data and certified values: NIST StRD, https://www.itl.nist.gov/div898/strd/lls/data/Longley.shtml
  const double data[16][7] = {
      {60323, 83.0, 234289, 2356, 1590, 107608, 1947},  {61122, 88.5, 259426, 2325, 1456, 108632, 1948},
      {60171, 88.2, 258054, 3682, 1616, 109773, 1949},  {61187, 89.5, 284599, 3351, 1650, 110929, 1950},
      {63221, 96.2, 328975, 2099, 3099, 112075, 1951},  {63639, 98.1, 346999, 1932, 3594, 113270, 1952},
      {64989, 99.0, 365385, 1870, 3547, 115094, 1953},  {63761, 100.0, 363112, 3578, 3350, 116219, 1954},
      {66019, 101.2, 397469, 2904, 3048, 117388, 1955}, {67857, 104.6, 419180, 2822, 2857, 118734, 1956},
      {68169, 108.4, 442769, 2936, 2798, 120445, 1957}, {66513, 110.8, 444546, 4681, 2637, 121950, 1958},
      {68655, 112.6, 482704, 3813, 2552, 123366, 1959}, {69564, 114.2, 502601, 3931, 2514, 125368, 1960},
      {69331, 115.7, 518173, 4806, 2572, 127852, 1961}, {70551, 116.9, 554894, 4007, 2827, 130081, 1962}};
  Eigen::MatrixXd x(16, 6);
  Eigen::VectorXd y(16);
  for (int i = 0; i < 16; ++i) {
    y(i) = data[i][0];
    for (int j = 0; j < 6; ++j) x(i, j) = data[i][j + 1];
  }
  // The raw values are used as the "coded" settings (default coding: centre 0, half-range 1).
  const Fit f = fit_model(Model::linear(6), x, y);
  const double b[7] = {-3482258.63459582, 15.0618722713733,       -0.358191792925910E-01, -2.02022980381683,
                       -1.03322686717359, -0.511041056535807E-01, 1829.15146461355};
  const double se[7] = {890420.383607373,  84.9149257747669,  0.334910077722432E-01, 0.488399681651699,
                        0.214274163161675, 0.226073200069370, 455.478499142212};
  for (int j = 0; j < 7; ++j) {
    check_rel(f.beta(j), b[j], 1e-8);
    check_rel(f.coefficients[j].std_error, se[j], 1e-8);
  }
  check_rel(f.statistics.std_dev, 304.854073561965, 1e-9);
  check_rel(f.statistics.r2, 0.995479004577296, 1e-12);
  check_rel(f.anova.row("Model")->ss, 184172401.944494, 1e-9);
  check_rel(f.anova.row("Residual")->ss, 836424.055505915, 1e-8);
  check_rel(*f.anova.row("Model")->f, 330.285339234588, 1e-8);
  CHECK(f.anova.row("Model")->df == 6);
  CHECK(f.anova.row("Residual")->df == 9);
  CHECK(f.anova.lack_of_fit_note == "not computable: no replicated points");
}

TEST_CASE("NIST StRD Norris: certified simple regression to 9 digits", "[doe]") {
  // https://www.itl.nist.gov/div898/strd/lls/data/Norris.shtml
  const double xs[36] = {0.2, 337.4, 118.2, 884.6, 10.1,  226.5, 666.3, 996.3, 448.6, 777.0, 558.2, 0.4,
                         0.6, 775.5, 666.9, 338.0, 447.5, 11.6,  556.0, 228.1, 995.8, 887.6, 120.2, 0.3,
                         0.3, 556.8, 339.1, 887.2, 999.0, 779.0, 11.1,  118.3, 229.2, 669.1, 448.9, 0.5};
  const double ys[36] = {0.1, 338.8, 118.1, 888.0, 9.2,   228.1, 668.5, 998.5, 449.1, 778.9, 559.2, 0.3,
                         0.1, 778.1, 668.8, 339.3, 448.9, 10.8,  557.7, 228.3, 998.0, 888.8, 119.6, 0.3,
                         0.6, 557.6, 339.3, 888.0, 998.5, 778.9, 10.2,  117.6, 228.9, 668.4, 449.2, 0.2};
  const Fit f =
      fit_model(Model::linear(1), Eigen::Map<const Eigen::VectorXd>(xs, 36), Eigen::Map<const Eigen::VectorXd>(ys, 36));
  check_rel(f.beta(0), -0.262323073774029, 1e-9);
  check_rel(f.beta(1), 1.00211681802045, 1e-12);
  check_rel(f.coefficients[0].std_error, 0.232818234301152, 1e-9);
  check_rel(f.coefficients[1].std_error, 0.429796848199937E-03, 1e-9);
  check_rel(f.statistics.std_dev, 0.884796396144373, 1e-9);
  check_rel(f.statistics.r2, 0.999993745883712, 1e-13);
  check_rel(f.anova.row("Model")->ss, 4255954.13232369, 1e-11);
  check_rel(f.anova.row("Residual")->ss, 26.6173985294224, 1e-9);
  check_rel(*f.anova.row("Model")->f, 5436385.54079785, 1e-9);
  // Norris has replicated x values (0.3 twice), so pure error is computable
  CHECK(f.anova.row("Pure Error") != nullptr);
}

TEST_CASE("Type III and Type I sums of squares agree with statsmodels on a non-orthogonal design", "[doe]") {
  const Fit f3 = nonorthogonal_fit(SumOfSquaresType::partial_type_iii);
  const Fit f1 = nonorthogonal_fit(SumOfSquaresType::sequential_type_i);
  const char* terms[5] = {"A", "B", "AB", "A^2", "B^2"};
  const double ss3[5] = {33.038437409857103, 2.146945470323550, 2.344610488008585, 0.033878643703472,
                         1.492344552794362};
  const double p3[5] = {0.000030534377672, 0.029165594438265, 0.024676612974392, 0.732555161325004, 0.055032393547177};
  const double ss1[5] = {50.939393939393845, 8.592098308668080, 1.752653498102561, 0.004717890199062,
                         1.492344552794383};
  const double f1v[5] = {192.774751260992900, 32.515887727956674, 6.632731880269614, 0.017854356702455,
                         5.647620195538945};
  for (int j = 0; j < 5; ++j) {
    INFO(terms[j]);
    check_rel(f3.anova.row(terms[j])->ss, ss3[j], 1e-11);
    check_rel(*f3.anova.row(terms[j])->p, p3[j], 1e-9);
    check_rel(f1.anova.row(terms[j])->ss, ss1[j], 1e-11);
    check_rel(*f1.anova.row(terms[j])->f, f1v[j], 1e-11);
  }
  check_rel(f3.anova.row("Residual")->ss, 1.585458477508653, 1e-12);
  // Type I term SS add up to the model SS; Type III do not on this design
  double sum1 = 0.0, sum3 = 0.0;
  for (auto t : terms) {
    sum1 += f1.anova.row(t)->ss;
    sum3 += f3.anova.row(t)->ss;
  }
  check_rel(sum1, f1.anova.row("Model")->ss, 1e-12);
  CHECK(std::abs(sum3 - f3.anova.row("Model")->ss) > 1.0);
  CHECK(anova(f3, SumOfSquaresType::sequential_type_i).row("A")->ss == Approx(ss1[0]).epsilon(1e-11));
}

TEST_CASE("Coefficients, intervals, VIF and residual diagnostics agree with statsmodels", "[doe]") {
  const Fit f = nonorthogonal_fit(SumOfSquaresType::partial_type_iii);
  const double b[6] = {15.595674740484432, 2.9275951557093456, 0.7651384083044954,
                       1.0846020761245674, 0.1243944636678231, -0.8256055363321755};
  const double se[6] = {0.2529891580409679, 0.2618201585898106, 0.2684301581171787,
                        0.364113591822864,  0.3474080322163114, 0.3474080322163114};
  const double lo[6] = {14.976632572058156, 2.286944307403421,   0.1083134738345465,
                        0.193648213987104,  -0.7256823667276712, -1.6756823667276697};
  const double vif[5] = {1.4862572888632575, 1.698591487248494, 1.9102328431372548, 1.2822231833910034,
                         1.2822231833910034};
  for (int j = 0; j < 6; ++j) {
    check_rel(f.coefficients[j].estimate, b[j], 1e-12);
    check_rel(f.coefficients[j].std_error, se[j], 1e-12);
    // statsmodels takes t from scipy stats.t.ppf, ~1e-9 relative off GSL (whose quantile is
    // consistent with both GSL's and scipy's own upper-tail function): hence 1e-8 on intervals.
    check_rel(f.coefficients[j].ci_low, lo[j], 1e-8);
    if (j > 0) check_rel(f.coefficients[j].vif, vif[j - 1], 1e-12);
  }
  check_rel(f.coefficients[1].p, 3.0534377672085564e-05, 1e-9);
  const double h[4] = {0.7906574394463672, 0.5056708958093042, 0.8433294886582087, 0.7842176086120725};
  const double ext[4] = {-0.7642931513921988, -0.2669160574329827, 1.1483394507676845, 0.8485700320253214};
  const double cook[4] = {0.3950882874967535, 0.0143709890250967, 1.1233730322697897, 0.4575036267900121};
  for (int i = 0; i < 4; ++i) {
    check_rel(f.diagnostics.leverage(i), h[i], 1e-12);
    check_rel(f.diagnostics.studentized_external(i), ext[i], 1e-11);
    check_rel(f.diagnostics.cooks_distance(i), cook[i], 1e-11);
  }
  check_rel(f.diagnostics.studentized_external(5), -3.1362018949621198, 1e-11);
  check_rel(f.statistics.r2, 0.9753683302303161, 1e-13);
  check_rel(f.statistics.adj_r2, 0.9548419387555795, 1e-13);
  check_rel(f.statistics.press, 11.171076051177659, 1e-11);
  Eigen::VectorXd x0(2);
  x0 << 0.3, -0.2;
  const Prediction p = f.predict_interval(x0, 0.95);
  check_rel(p.mean, 16.234020761245677, 1e-13);
  check_rel(p.se_mean, 0.254681516622111, 1e-11);
  check_rel(p.pi_low, 14.830282743989464, 1e-8);
  check_rel(p.pi_high, 17.63775877850189, 1e-8);
  // pure error: (0,0) ×3 and (1,1) ×2 → 3 df
  CHECK(f.anova.row("Pure Error")->df == 3);
  CHECK(f.anova.row("Lack of Fit")->df == 3);
}

TEST_CASE("A singular design names the aliased term", "[doe]") {
  // 2^(3-1) with C = AB: the AB column equals the C column.
  const Design d = fractional_factorial(default_coding(3), {"C=AB"}, 2);
  const Model m = Model::parse({"A", "B", "C", "AB"}, d.factor_names());
  std::string what;
  CHECK(error_id([&] { fit_model(m, d, Eigen::VectorXd::LinSpaced(6, 1, 6)); }, &what) == "doe.fit.201");
  CHECK_THAT(what, Catch::Contains("term AB is aliased with C"));
}

TEST_CASE("Bad fit inputs give errors naming the run, the dimension or the missing replicates", "[doe]") {
  const Design d = full_factorial(default_coding(2));
  std::string what;
  CHECK(error_id([&] { fit_model(Model::quadratic(2), d, Eigen::VectorXd::Ones(4)); }, &what) == "doe.fit.202");
  CHECK_THAT(what, Catch::Contains("4 runs cannot estimate 6 model terms"));
  Eigen::VectorXd y(4);
  y << 1, 2, std::numeric_limits<double>::quiet_NaN(), 4;
  CHECK(error_id([&] { fit_model(Model::linear(2), d, y); }, &what) == "doe.fit.203");
  CHECK_THAT(what, Catch::Contains("run 3") && Catch::Contains("NaN"));
  y(2) = std::numeric_limits<double>::infinity();
  CHECK(error_id([&] { fit_model(Model::linear(2), d, y); }, &what) == "doe.fit.203");
  CHECK_THAT(what, Catch::Contains("run 3") && Catch::Contains("infinite"));
  CHECK(error_id([&] { fit_model(Model::linear(2), d, Eigen::VectorXd::Ones(5)); }) == "doe.fit.204");
  CHECK(error_id([&] { fit_model(Model::linear(3), d, Eigen::VectorXd::Ones(4)); }) == "doe.fit.204");
  y << 1, 2, 3, 5;
  FitOptions o;
  o.require_lack_of_fit = true;
  CHECK(error_id([&] { fit_model(Model::linear(2), d, y, o); }, &what) == "doe.fit.205");
  CHECK_THAT(what, Catch::Contains("no replicated points"));
  const Fit f = fit_model(Model::linear(2), d, y);
  CHECK(f.anova.lack_of_fit_note == "not computable: no replicated points");
  CHECK(f.anova.row("Lack of Fit") == nullptr);
  o = FitOptions{};
  o.confidence = 1.5;
  CHECK(error_id([&] { fit_model(Model::linear(2), d, y, o); }) == "doe.fit.206");
}

TEST_CASE("A saturated fit (runs = terms) has no residual degrees of freedom and no F tests", "[doe]") {
  const Design d = full_factorial(default_coding(2));
  Eigen::VectorXd y(4);
  y << 1.0, 2.5, 3.0, 6.5;
  const Fit f = fit_model(Model::two_factor_interaction(2), d, y);
  CHECK(f.df_residual == 0);
  CHECK(f.beta(3) == Approx(0.5));  // AB = (1 − 2.5 − 3 + 6.5)/4
  CHECK_FALSE(f.anova.row("Model")->f.has_value());
  CHECK_FALSE(f.anova.row("AB")->p.has_value());
  CHECK(std::isnan(f.statistics.std_dev));
  CHECK(f.statistics.r2 == Approx(1.0));
}
