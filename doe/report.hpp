#pragma once
// Text layouts after Design-Expert's ANOVA page (pure functions returning strings;
// the CLI prints them). Numbers use 4 significant digits like DX (p-values: "< 0.0001").
#include <string>
#include <vector>

#include "doe/elimination.hpp"
#include "doe/equation.hpp"
#include "doe/fit.hpp"
#include "doe/fit_summary.hpp"
#include "doe/optimize.hpp"

namespace ricecal::doe {

// "ANOVA for <title>" table: Source | Sum of Squares | df | Mean Square | F-value | p-value,
// plus significance words and the "Sum of squares is Type III - Partial" footer.
std::string format_anova(const Fit& fit, const std::string& title = "Response");
// Std. Dev., Mean, C.V. %, R², Adjusted R², Predicted R², PRESS, Adeq Precision.
std::string format_fit_statistics(const Fit& fit);
// Coefficient Estimate | df | Standard Error | 95% CI Low | 95% CI High | VIF (coded factors).
std::string format_coefficients(const Fit& fit);
// "y = b0 + b1*A + ..." with DX letters (coded) or factor names (actual); 6 significant digits.
std::string format_equation(const Polynomial& equation, const std::vector<std::string>& factor_names,
                            const std::string& response = "y");
std::string format_elimination(const Elimination& elimination);
std::string format_solutions(const std::vector<Solution>& solutions, const std::vector<Fit>& fits,
                             const std::vector<ResponseGoal>& goals);
// Fit Summary: sequential model sum of squares and per-order statistics, with the suggestion.
std::string format_fit_summary(const FitSummary& summary);
// DX-style number: 4 significant digits, scientific outside [1e-4, 1e6).
std::string format_number(double v, int significant = 4);

}  // namespace ricecal::doe
