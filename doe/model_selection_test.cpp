#include "doe/model_selection.hpp"

#include <catch2/catch.hpp>
#include <cmath>

#include "doe/testdata/test_support.hpp"

using namespace ricecal::doe;
using Eigen::MatrixXd;
using Eigen::VectorXd;
using ricecal::doe::testing::error_id;

// Reference numbers marked "statsmodels" or "scipy" come from
// doe/testdata/make_selection_reference.py (statsmodels 0.13.5, scipy 1.10.1).

TEST_CASE("AIC, AICc and BIC from chi2 with absolute sigma, by hand", "[doe]") {
  // χ² = 10, n = 8, k = 3: AIC = 16, AICc = 16 + 2·3·4/4 = 22, BIC = 10 + 3·ln 8.
  const InformationCriteria c = information_criteria(10, 8, 3);
  CHECK(c.aic == Approx(16));
  REQUIRE(c.aicc.has_value());
  CHECK(*c.aicc == Approx(22));
  CHECK(c.bic == Approx(10 + 3 * std::log(8.0)));
  CHECK(c.note.empty());
  // n − k − 1 = 0: AICc undefined, said in words.
  const InformationCriteria u = information_criteria(10, 4, 3);
  CHECK_FALSE(u.aicc.has_value());
  CHECK_THAT(u.note, Catch::StartsWith("AICc is undefined: it needs n > k + 1, here n = 4 and k = 3"));
}

TEST_CASE("Information criteria with estimated sigma match statsmodels OLS", "[doe]") {
  // OLS y ~ 1 + x + x² on 8 points: ssr 0.87190476190476229, k = 3 (statsmodels).
  const double m2ll = gaussian_minus_two_log_likelihood(0.87190476190476229, 8);
  CHECK(m2ll == Approx(-2 * -2.4854417827700264).epsilon(1e-13));
  const InformationCriteria c = information_criteria(m2ll, 8, 3);
  CHECK(c.aic == Approx(10.970883565540053).epsilon(1e-13));
  CHECK(c.bic == Approx(11.20920819057956).epsilon(1e-13));
  CHECK(*c.aicc == Approx(16.970883565540053).epsilon(1e-13));
}

TEST_CASE("Delta BIC is put into Kass-Raftery words", "[doe]") {
  CHECK(kass_raftery(0) == EvidenceStrength::weak);
  CHECK(kass_raftery(1.99) == EvidenceStrength::weak);
  CHECK(kass_raftery(2) == EvidenceStrength::positive);
  CHECK(kass_raftery(-5.9) == EvidenceStrength::positive);
  CHECK(kass_raftery(6) == EvidenceStrength::strong);
  CHECK(kass_raftery(10) == EvidenceStrength::strong);
  CHECK(kass_raftery(10.01) == EvidenceStrength::very_strong);
  CHECK(std::string(to_string(EvidenceStrength::very_strong)) == "very strong");

  const Evidence e = bic_evidence(45.1, 15.3);  // ΔBIC = −29.8
  CHECK(e.two_log_bayes_factor == Approx(29.8));
  CHECK(e.favours_extended);
  CHECK(e.words == "very strong evidence for the extended model (2 ln B ≈ 29.8 from ΔBIC)");
  const Evidence against = bic_evidence(20.0, 23.5);
  CHECK_FALSE(against.favours_extended);
  CHECK(against.words == "positive evidence for the base model (2 ln B ≈ -3.5 from ΔBIC)");
  CHECK(bic_evidence(20.0, 19.0).words ==
        "weak evidence either way (it leans to the extended model; 2 ln B ≈ 1 from ΔBIC)");
}

TEST_CASE("Likelihood-ratio test of nested fits", "[doe]") {
  // Δχ² = 41.3 − 4.1 = 37.2 on 2 df: P(χ²₂ > x) = exp(−x/2) = 8.3584e-9 (scipy 8.3583901013746168e-09).
  const LikelihoodRatioTest t = likelihood_ratio_test(41.3, 4.1, 2);
  CHECK(t.statistic == Approx(37.2));
  CHECK(t.df == 2);
  REQUIRE(t.p_value.has_value());
  CHECK(*t.p_value == Approx(std::exp(-37.2 / 2)).epsilon(1e-12));
  CHECK(*t.p_value == Approx(8.3583901013746168e-09).epsilon(1e-10));
  const LikelihoodRatioTest bad = likelihood_ratio_test(4.1, 41.3, 2);
  CHECK_FALSE(bad.p_value.has_value());
  CHECK_THAT(bad.note, Catch::Contains("not nested or the extended fit did not converge"));
  CHECK(*likelihood_ratio_test(4.1, 4.1 + 1e-12, 1).p_value == Approx(1));  // within rounding
  CHECK(error_id([] { likelihood_ratio_test(4, 3, 0); }) == "doe.select.421");
}

TEST_CASE("Holm and Bonferroni adjusted p-values match statsmodels multipletests", "[doe]") {
  const std::vector<double> p = {0.01, 0.04, 0.03, 0.005, 0.2, 0.03};
  const std::vector<double> holm = {0.05, 0.12, 0.12, 0.03, 0.2, 0.12};
  const std::vector<double> bonf = {0.06, 0.24, 0.18, 0.03, 1.0, 0.18};
  const std::vector<double> h = holm_adjust(p), b = bonferroni_adjust(p);
  for (std::size_t i = 0; i < p.size(); ++i) {
    CHECK(h[i] == Approx(holm[i]).epsilon(1e-14));
    CHECK(b[i] == Approx(bonf[i]).epsilon(1e-14));
  }
  CHECK(holm_adjust({}).empty());
  std::string what;
  CHECK(error_id([] { holm_adjust({0.1, 1.5}); }, &what) == "doe.select.422");
  CHECK_THAT(what, Catch::StartsWith("[doe.select.422] p[1]: 1.5 is not a p-value"));
}

TEST_CASE("chi2 per degree of freedom and its upper-tail p", "[doe]") {
  const GoodnessOfFit g = chi2_goodness_of_fit(41.3, 5);
  CHECK(*g.ratio == Approx(8.26));
  CHECK(*g.p_value == Approx(8.1604094040790358e-08).epsilon(1e-10));  // scipy chi2.sf(41.3, 5)
  const GoodnessOfFit none = chi2_goodness_of_fit(3, 0);
  CHECK_FALSE(none.ratio.has_value());
  CHECK_FALSE(none.p_value.has_value());
  CHECK_THAT(none.note, Catch::Contains("undefined"));
  CHECK(error_id([] { chi2_goodness_of_fit(std::nan(""), 3); }) == "doe.select.422");
}

TEST_CASE("Weighted residual trend against a covariate matches statsmodels WLS", "[doe]") {
  VectorXd e(7), c(7), s(7);
  e << 0.8, 0.5, 0.6, -0.1, -0.3, -0.9, -0.4;
  c << 1e-4, 3e-4, 1e-3, 3e-3, 1e-2, 3e-2, 1e-1;
  s << 0.3, 0.25, 0.4, 0.3, 0.35, 0.3, 0.5;
  const VectorXd lc = c.array().log10();
  const TrendTest z = residual_trend(e, s, lc);  // σ absolute: z test
  REQUIRE(z.testable);
  CHECK(z.known_sigma);
  CHECK(z.intercept == Approx(-1.4964642518258504).epsilon(1e-12));
  CHECK(z.slope == Approx(-0.57811740621170937).epsilon(1e-12));
  CHECK(z.standard_error == Approx(0.12759421003095819).epsilon(1e-12));
  CHECK(z.statistic == Approx(-4.5309062697393614).epsilon(1e-12));
  CHECK(z.p_value == Approx(5.8731193370562225e-06).epsilon(1e-9));
  const TrendTest t = residual_trend(e, s, lc, false);  // σ relative: t test, WLS bse/pvalues
  CHECK(t.df == 5);
  CHECK(t.standard_error == Approx(0.096748447379032557).epsilon(1e-12));
  CHECK(t.statistic == Approx(-5.9754696005281804).epsilon(1e-12));
  CHECK(t.p_value == Approx(0.0018802825156229253).epsilon(1e-9));

  const TrendTest flat = residual_trend(e, s, VectorXd::Constant(7, 30));
  CHECK_FALSE(flat.testable);
  CHECK_THAT(flat.reason, Catch::Contains("single value"));
  std::string what;
  s(2) = 0;
  CHECK(error_id([&] { residual_trend(e, s, lc); }, &what) == "doe.select.424");
  CHECK_THAT(what, Catch::StartsWith("[doe.select.424] condition 2: sigma 0 must be > 0"));
  CHECK(error_id([&] { residual_trend(e, s.head(3), lc); }) == "doe.select.423");
}

TEST_CASE("Lack-of-fit F test with replicates matches statsmodels' nested ANOVA", "[doe]") {
  // Five conditions x = 1..5 with 3, 2, 3, 1, 2 replicates; straight line fitted to all 11 values
  // (statsmodels: 1.6303278688524612 + 1.0422131147540985·x); pure error from the cell means model.
  const std::vector<std::vector<double>> reps = {{2.1, 2.5, 1.9}, {4.4, 4.0}, {5.2, 5.6, 5.0}, {5.9}, {6.1, 6.5}};
  VectorXd pred(5);
  for (int i = 0; i < 5; ++i) pred(i) = 1.6303278688524612 + 1.0422131147540985 * (i + 1);
  const LackOfFitTest t = lack_of_fit(reps, pred, 2);
  REQUIRE(t.testable);
  CHECK(t.df_pure_error == 6);
  CHECK(t.df_lack_of_fit == 3);
  CHECK(t.ss_pure_error == Approx(0.53333333333333344).epsilon(1e-12));
  CHECK(t.ss_lack_of_fit == Approx(2.61441256830601).epsilon(1e-12));
  CHECK(t.f == Approx(9.8040471311475361).epsilon(1e-11));
  CHECK(t.p_value == Approx(0.0099393534249505311).epsilon(1e-9));
  // SS_PE + SS_LOF is the residual SS of the line over the individual values.
  double sse = 0;
  for (int i = 0; i < 5; ++i)
    for (double y : reps[static_cast<std::size_t>(i)]) sse += (y - pred(i)) * (y - pred(i));
  CHECK(t.ss_pure_error + t.ss_lack_of_fit == Approx(sse).epsilon(1e-12));
  // The same from summaries (mean, sd, n).
  std::vector<ConditionSample> sum;
  for (const auto& v : reps) {
    double m = 0, ss = 0;
    for (double y : v) m += y / static_cast<double>(v.size());
    for (double y : v) ss += (y - m) * (y - m);
    sum.push_back(
        {m, v.size() > 1 ? std::sqrt(ss / static_cast<double>(v.size() - 1)) : 0.0, static_cast<int>(v.size())});
  }
  CHECK(lack_of_fit(sum, pred, 2).f == Approx(t.f).epsilon(1e-12));

  const LackOfFitTest none = lack_of_fit(std::vector<std::vector<double>>{{1}, {2}, {3}}, VectorXd::Zero(3), 1);
  CHECK_FALSE(none.testable);
  CHECK_THAT(none.reason, Catch::Contains("no condition has replicates"));
  CHECK_THAT(lack_of_fit(reps, pred, 5).reason, Catch::Contains("no degrees of freedom are left"));
  CHECK(error_id([&] { lack_of_fit(reps, pred.head(4), 2); }) == "doe.select.423");
}

TEST_CASE("Leave-one-group-out CV of a linear fit equals the grouped-deletion formula", "[doe]") {
  // y = a + b·x on 4 groups of 2; the held-out errors of a linear least-squares fit are
  // e_(g) = (I − H_gg)⁻¹ e_g (Belsley, Kuh & Welsch 1980, deletion of a subset), computed here
  // independently of the refits the callback does.
  VectorXd x(8), y(8);
  x << 1, 1.5, 2, 2.5, 3, 3.5, 4, 4.5;
  y << 1.1, 1.9, 2.2, 2.4, 3.3, 3.2, 4.4, 4.1;
  MatrixXd a(8, 2);
  a.col(0).setOnes();
  a.col(1) = x;
  auto predict = [&](int g) {
    MatrixXd at(6, 2);
    VectorXd yt(6);
    int k = 0;
    for (int i = 0; i < 8; ++i)
      if (i / 2 != g) {
        at.row(k) = a.row(i);
        yt(k++) = y(i);
      }
    const VectorXd beta = at.colPivHouseholderQr().solve(yt);
    return VectorXd(y.segment(2 * g, 2) - a.middleRows(2 * g, 2) * beta);
  };
  const CrossValidation cv = leave_one_group_out(4, predict);
  REQUIRE(cv.cv_chi2.has_value());
  CHECK(cv.observations == 8);
  const MatrixXd h = a * (a.transpose() * a).inverse() * a.transpose();
  const VectorXd e = y - h * y;
  double total = 0;
  for (int g = 0; g < 4; ++g) {
    const VectorXd eg = (MatrixXd::Identity(2, 2) - h.block(2 * g, 2 * g, 2, 2)).inverse() * e.segment(2 * g, 2);
    CHECK(cv.folds[static_cast<std::size_t>(g)].ok);
    CHECK(cv.folds[static_cast<std::size_t>(g)].errors(0) == Approx(eg(0)).epsilon(1e-10));
    CHECK(cv.folds[static_cast<std::size_t>(g)].sum_of_squares == Approx(eg.squaredNorm()).epsilon(1e-10));
    total += eg.squaredNorm();
  }
  CHECK(*cv.cv_chi2 == Approx(total).epsilon(1e-10));
  CHECK(*cv.cv_rms == Approx(std::sqrt(total / 8)).epsilon(1e-10));

  // A failing refit is kept with its message; the CV error is then undefined.
  const CrossValidation broken = leave_one_group_out(3, [&](int g) {
    if (g == 1) throw Error("doe.lsq.404", "theta[0]", "no effect");
    return predict(g);
  });
  CHECK_FALSE(broken.cv_chi2.has_value());
  CHECK_FALSE(broken.folds[1].ok);
  CHECK_THAT(broken.folds[1].message, Catch::Contains("doe.lsq.404"));
  CHECK(broken.folds[2].ok);
  CHECK_THAT(broken.note, Catch::StartsWith("the refit without group(s) 1 failed"));
}
