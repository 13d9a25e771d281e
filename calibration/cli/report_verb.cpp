// `ricecal report DIR [--no-plots]` renders a study's report folder again
// (report.md, csv/, plots/) from the stored result DIR/study-result.json,
// without running anything.
#include "verb.hpp"

#include <cstdio>
#include <memory>

#include "base/json_text.hpp"
#include "calibration/error.hpp"
#include "calibration/regression/study_check.hpp"
#include "calibration/study/study_report.hpp"
#include "calibration/study/study_run.hpp"

namespace ricecal::cli {

void add_report_verb(CLI::App& app, int& exit_code) {
  auto* sub =
      app.add_subcommand("report", "Render a study's report again from its stored result (DIR/study-result.json)");
  struct Args {
    std::string dir;
    bool no_plots = false;
  };
  auto a = std::make_shared<Args>();
  sub->add_option("DIR", a->dir, "a study's output folder (written by `ricecal run`)")->required();
  sub->add_flag("--no-plots", a->no_plots, "write the plot scripts but do not run gnuplot");
  sub->callback([a, &exit_code] {
    const std::filesystem::path dir(a->dir);
    const std::string file = (dir / calibration::kStudyResultFile).string();
    const std::string text = read_text_file(file, "study.io.100");
    (void)parse_json(text, file, "study.json.100");           // syntax errors with line and column
    const auto result = nlohmann::ordered_json::parse(text);  // key order kept (equations, tables)
    if (!calibration::is_study_result(result))
      throw calibration::Error(
          "study.io.100", file,
          "not a study result (\"format\": \"ricecal-study-result/1\"); `ricecal run STUDY` writes one");
    calibration::write_study_report(result, dir, !a->no_plots);
    std::printf("report: %s\n", (dir / "report.md").string().c_str());
    exit_code = kOk;
  });
}

}  // namespace ricecal::cli
