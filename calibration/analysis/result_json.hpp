#pragma once
// The `--json` result of `ricecal analyze` (format "ricecal-result/1"), documented in
// README.md. Per response: `anova` rows {source, ss, df, ms, f, p}, `fit` {std_dev,
// mean, cv_pct, r2, adj_r2, pred_r2, press, adeq_precision}, `coefficients`
// {coded: {term: value}, actual: {term: value}} of the final model ("reduced" when
// elimination removed a term; the full model then sits under `full_model`), `warnings`,
// and — where the data leave statistics undefined — nulls with the reasons under
// `undefined`; then the `optimum`. The first response's anova/fit/coefficients are
// repeated at the top level. Factor low/high are the file's own numbers.
#include <nlohmann/json.hpp>

#include "calibration/analysis/analysis.hpp"

namespace ricecal::calibration {

nlohmann::ordered_json result_json(const AnalyzeFile& file, const Analysis& analysis);

// Name label of an ANOVA source or coefficient ("AB" → "x1*x2"); special rows unchanged.
std::string source_name(const std::string& dx_label, const std::vector<FactorSpec>& factors);

}  // namespace ricecal::calibration
