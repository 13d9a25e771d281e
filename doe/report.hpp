#pragma once
// Text layouts after Design-Expert's ANOVA page (pure functions returning strings;
// the CLI prints them). Numbers use 4 significant digits like DX (p-values: "< 0.0001");
// columns stay apart for any magnitude, and an undefined value prints "N/A", never nan/inf.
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
// Std. Dev., Mean, C.V. %, R², Adjusted R², Predicted R², PRESS, Adeq Precision; an
// undefined one prints N/A, with the reason below the table.
std::string format_fit_statistics(const Fit& fit);
// Coefficient Estimate | df | Standard Error | 95% CI Low | 95% CI High | VIF (coded factors).
std::string format_coefficients(const Fit& fit);
// "Warning: ..." lines: a constant response, a saturated model, leverage-1 runs, near-aliased terms.
std::string format_warnings(const Fit& fit);
// "y = b0 + b1*A + ..." with DX letters (coded) or factor names (actual); 6 significant digits.
std::string format_equation(const Polynomial& equation, const std::vector<std::string>& factor_names,
                            const std::string& response = "y");
std::string format_elimination(const Elimination& elimination);
std::string format_solutions(const std::vector<Solution>& solutions, const std::vector<Fit>& fits,
                             const std::vector<ResponseGoal>& goals);
// Fit Summary: sequential model sum of squares and per-order statistics, with the suggestion.
std::string format_fit_summary(const FitSummary& summary);
// DX-style number: 4 significant digits, scientific outside [1e-4, 1e6); "N/A" when not finite.
std::string format_number(double v, int significant = 4);
// Shortest decimal text that reads back to the same double ("36.1", "8.91703e-12"): how a
// user's own numbers (factor levels) are echoed.
std::string shortest_text(double v);
// Shortest decimal text of v rounded to `significant` digits: a level computed from the
// user's numbers (centre − half-range) without its round-off (36.099999999999994 → "36.1").
std::string rounded_text(double v, int significant = 15);

}  // namespace ricecal::doe
