// `ricecal compare STUDY [--json] [--jobs K] [--output DIR] [--before FILE] [--no-plots] [--quiet]`
// runs the study's stages (finished runs come from its run store), simulates every condition
// of its measurements at the calibrated point with common seeds and prints the comparison:
// per condition measured ± SE, model ± seed scatter, residual, z and a verdict in words;
// χ²/dof and its p; lack of fit; the residuals' trends (Holm). Writes comparison.json,
// comparison.md and plots to the output folder; a rerun after the model changed (an effect
// switched on) shows before/after. Exit 0, 2 on bad input (the JSON path), 130 interrupted.
#include "study_result_output.hpp"
#include "verb.hpp"

#include <memory>
#include <utility>

#include "calibration/diagnosis/compare_study.hpp"

namespace ricecal::cli {

void add_compare_verb(CLI::App& app, int& exit_code) {
  auto* sub = app.add_subcommand("compare", "Compare a calibrated study with its measurements, condition by condition");
  struct Args {
    std::string study, output, before;
    int jobs = 0;
    bool json = false, no_plots = false, quiet = false;
  };
  auto a = std::make_shared<Args>();
  sub->add_option("STUDY", a->study, "study file with \"measurements\"")->required();
  sub->add_option("-j,--jobs", a->jobs, "concurrent runs (default: the number of cores)")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("-o,--output", a->output, "output folder (default: the study's)");
  sub->add_option("--before", a->before, "a comparison.json to show as before (default: the folder's previous one)");
  sub->add_flag("--json", a->json, "print the comparison JSON (ricecal-comparison/1)");
  sub->add_flag("--no-plots", a->no_plots, "write the plot scripts but do not run gnuplot");
  sub->add_flag("-q,--quiet", a->quiet, "no progress lines");
  sub->callback([a, &exit_code] {
    const calibration::Study study = calibration::read_study(a->study);
    calibration::CompareOptions o;
    o.jobs = a->jobs;
    o.output = a->output;
    o.before = a->before;
    o.plots = !a->no_plots;
    o.progress = !a->quiet;
    exit_code = print_study_result("compare", a->study, a->json, [&] {
      std::string text;
      auto j = calibration::compare_study(study, o, text);
      return std::pair{std::move(j), std::move(text)};
    });
  });
}

}  // namespace ricecal::cli
