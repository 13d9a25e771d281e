// `ricecal check RESULT.json --against GOLDEN.json [--rtol R]`: exit 1 listing every
// ANOVA value, coefficient and fit statistic that moved; 0 when none did; 2 when an
// input is malformed.
#include <cmath>
#include <iostream>

#include "calibration/analysis/printed_value.hpp"
#include "calibration/cli/verb.hpp"
#include "calibration/regression/check.hpp"

namespace ricecal::cli {

void add_check_verb(CLI::App& app, int& exit_code) {
  auto* sub = app.add_subcommand(
      "check", "Compare a result (analyze --json) with a golden; exit 1 listing every value that moved");
  struct Args {
    std::string result, golden;
    double rtol = 1e-6;
  };
  auto args = std::make_shared<Args>();
  sub->add_option("RESULT", args->result,
                  "result JSON from `ricecal analyze FILE --json`, or a study's study-result.json from `ricecal run`")
      ->required();
  sub->add_option("--against", args->golden, "golden result JSON")->required();
  sub->add_option("--rtol", args->rtol, "relative tolerance (default 1e-6)");
  sub->callback([args, &exit_code] {
    calibration::CheckOptions o;
    o.rtol = args->rtol;
    const auto moved = calibration::check_result_files(args->result, args->golden, o);
    for (const auto& m : moved) {
      std::cout << "moved: " << m.path << ": golden " << m.golden << ", result " << m.result;
      if (std::isfinite(m.relative)) std::cout << " (relative change " << calibration::shortest_text(m.relative) << ")";
      std::cout << "\n";
    }
    if (moved.empty())
      std::cout << "check: no value moved";
    else
      std::cout << "check: " << moved.size() << " values moved";
    std::cout << " (rtol " << calibration::shortest_text(o.rtol) << ")\n";
    exit_code = moved.empty() ? kOk : kDifference;
  });
}

}  // namespace ricecal::cli
