#!/usr/bin/python3
"""Reference numbers for doe/model_selection_test.cpp, from statsmodels and scipy (Debian packages).

Run: /usr/bin/python3 doe/testdata/make_selection_reference.py
"""
import numpy as np
import pandas as pd
import statsmodels.api as sm
import statsmodels.formula.api as smf
from statsmodels.stats.anova import anova_lm
from statsmodels.stats.multitest import multipletests
from statsmodels.tools import eval_measures
from scipy import stats

# 1. Information criteria of an OLS fit with sigma estimated (statsmodels counts k = df_model + 1).
x = np.arange(1.0, 9.0)
y = np.array([2.3, 2.9, 4.4, 4.8, 6.5, 6.6, 8.3, 8.4])
ols = sm.OLS(y, sm.add_constant(np.column_stack([x, x**2]))).fit()
k = int(ols.df_model + 1)
print(f"ols: ssr = {ols.ssr:.17g}, llf = {ols.llf:.17g}, k = {k}, n = {int(ols.nobs)}")
print(f"ols: aic = {ols.aic:.17g}, bic = {ols.bic:.17g}, aicc = {eval_measures.aicc(ols.llf, ols.nobs, k):.17g}")

# 2. chi2/dof upper tail, and the likelihood-ratio p for the issue's example numbers.
print(f"chi2.sf(41.3, 5) = {stats.chi2.sf(41.3, 5):.17g}")
print(f"chi2.sf(37.2, 2) = {stats.chi2.sf(37.2, 2):.17g}")

# 3. Holm and Bonferroni adjusted p-values (ties and an unsorted input).
p = [0.01, 0.04, 0.03, 0.005, 0.2, 0.03]
print("holm =", [f"{v:.17g}" for v in multipletests(p, method="holm")[1]])
print("bonferroni =", [f"{v:.17g}" for v in multipletests(p, method="bonferroni")[1]])

# 4. Weighted trend of residuals against a covariate: WLS of e on [1, x] with weights 1/sigma^2.
e = np.array([0.8, 0.5, 0.6, -0.1, -0.3, -0.9, -0.4])
c = np.array([1e-4, 3e-4, 1e-3, 3e-3, 1e-2, 3e-2, 1e-1])
lc = np.log10(c)
s = np.array([0.3, 0.25, 0.4, 0.3, 0.35, 0.3, 0.5])
wls = sm.WLS(e, sm.add_constant(lc), weights=1 / s**2).fit()
se_z = wls.bse[1] / np.sqrt(wls.scale)
z = wls.params[1] / se_z
print(f"trend: intercept = {wls.params[0]:.17g}, slope = {wls.params[1]:.17g}")
print(f"trend t: se = {wls.bse[1]:.17g}, t = {wls.tvalues[1]:.17g}, p = {wls.pvalues[1]:.17g}")
print(f"trend z: se = {se_z:.17g}, z = {z:.17g}, p = {2 * stats.norm.sf(abs(z)):.17g}")

# 5. Lack of fit with replicates: straight line vs cell means (anova_lm of the nested pair).
cond = [1, 1, 1, 2, 2, 3, 3, 3, 4, 5, 5]
yy = [2.1, 2.5, 1.9, 4.4, 4.0, 5.2, 5.6, 5.0, 5.9, 6.1, 6.5]
df = pd.DataFrame({"x": [float(v) for v in cond], "c": cond, "y": yy})
line = smf.ols("y ~ x", df).fit()
cells = smf.ols("y ~ C(c)", df).fit()
a = anova_lm(line, cells)
print(f"lof: ss_pe = {cells.ssr:.17g} (df {int(cells.df_resid)}), ss_lof = {a['ss_diff'][1]:.17g} (df {int(a['df_diff'][1])})")
print(f"lof: F = {a['F'][1]:.17g}, p = {a['Pr(>F)'][1]:.17g}")
print("lof: line fit", [f"{v:.17g}" for v in line.params])
