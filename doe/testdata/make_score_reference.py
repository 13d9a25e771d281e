#!/usr/bin/python3
"""Reference numbers for doe/score_test_test.cpp, from statsmodels (Debian python3-statsmodels).

Weighted linear model, n = 12: base columns J = [1, x, x^2], candidate effect columns
g = [z, x*z/3], sigma_i = 0.2 + 0.05*(i % 3); everything whitened by sigma.
Prints the statsmodels values the C++ test compares with:
  compare_lm_test (non-robust)  = n * R^2 of r on [J, g]
  the chi2 drop of the WLS refit with g, and the refit's coefficients of g (= the one-step estimate)
  rho^2 of z on J (uncentred R^2 of a no-constant OLS of z/sigma on J/sigma)
  chi2 upper-tail p-values (scipy.stats.chi2.sf).
Run: /usr/bin/python3 doe/testdata/make_score_reference.py
"""
import numpy as np
import statsmodels.api as sm
from scipy import stats

n = 12
e = [0.12, -0.35, 0.08, 0.41, -0.22, 0.05, -0.18, 0.27, -0.09, 0.33, -0.41, 0.14]
x = np.array([i - 5.5 for i in range(n)])
z = np.array([((i * 7) % 12) / 2.0 for i in range(n)])
sigma = np.array([0.2 + 0.05 * (i % 3) for i in range(n)])
y = 3 + 0.8 * x - 0.05 * x**2 + 0.3 * z + np.array(e)
J = np.column_stack([np.ones(n), x, x**2])
G = np.column_stack([z, x * z / 3])
w = 1 / sigma**2

base = sm.WLS(y, J, weights=w).fit()
chi2 = base.ssr  # sum of w * e^2 = r'r of the whitened residuals
print(f"chi2_base = {chi2:.17g}")
for q in (1, 2):
    full = sm.WLS(y, np.column_stack([J, G[:, :q]]), weights=w).fit()
    lm, p_sm, df = full.compare_lm_test(base)
    drop = chi2 - full.ssr
    print(f"q={q}: compare_lm_test lm = {lm:.17g} (p {p_sm:.17g}, df {df})")
    print(f"q={q}: chi2 drop of the refit = {drop:.17g}")
    print(f"q={q}: refit coefficients of g = {[f'{v:.17g}' for v in full.params[3:]]}")
    print(f"q={q}: refit SEs of g unscaled = {[f'{v:.17g}' for v in np.sqrt(np.diag(full.normalized_cov_params))[3:]]}")
    print(f"q={q}: p(chi2_q > drop) = {stats.chi2.sf(drop, q):.17g}")
    s2 = chi2 / (n - 3)
    print(f"q={q}: LM/s2 = {drop / s2:.17g}, p = {stats.chi2.sf(drop / s2, q):.17g}")
ols = sm.OLS(z / sigma, J / sigma[:, None]).fit()
print(f"rho2(z on J) = {ols.rsquared:.17g}")
ols2 = sm.OLS(x * z / 3 / sigma, J / sigma[:, None]).fit()
print(f"rho2(x*z/3 on J) = {ols2.rsquared:.17g}")
# The hand-computed case of the test: intercept only, r = (-2,-1,1,2), g = (0,1,2,3).
print(f"hand case: p(chi2_1 > 9.8) = {stats.chi2.sf(9.8, 1):.17g}, p(chi2_1 > 2.94) = {stats.chi2.sf(2.94, 1):.17g}")
