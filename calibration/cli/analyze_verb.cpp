// `ricecal analyze FILE`: fit, ANOVA, elimination and optimisation of an analyze-file;
// Design-Expert-style text, or the JSON result (--json). Output files are written
// atomically (temporary file + rename), so a failed run never leaves half a result.
#include <iostream>

#include "calibration/analysis/analysis.hpp"
#include "calibration/analysis/atomic_write.hpp"
#include "calibration/analysis/result_json.hpp"
#include "calibration/analysis/text_report.hpp"
#include "calibration/cli/verb.hpp"

namespace ricecal::cli {

void add_analyze_verb(CLI::App& app, int& exit_code) {
  auto* sub = app.add_subcommand("analyze",
                                 "Fit, ANOVA, elimination and optimisation of an analyze-file (README: Analyze-files)");
  struct Args {
    std::string file;
    bool json = false;
    std::string output;
  };
  auto args = std::make_shared<Args>();
  sub->add_option("FILE", args->file, "analyze-file (JSON, format ricecal-analyze/1)")->required();
  sub->add_flag("--json", args->json, "print the JSON result (ricecal-result/1) instead of text");
  sub->add_option("-o,--output", args->output, "write the output to this file (atomically) instead of stdout");
  sub->callback([args, &exit_code] {
    const auto file = calibration::read_analyze_file(args->file);
    const auto analysis = calibration::analyze(file);
    const std::string text = args->json ? calibration::json_text(calibration::result_json(file, analysis), "the result")
                                        : calibration::text_report(file, analysis);
    if (args->output.empty())
      std::cout << text;
    else
      calibration::write_file_atomically(args->output, text);
    exit_code = kOk;
  });
}

}  // namespace ricecal::cli
