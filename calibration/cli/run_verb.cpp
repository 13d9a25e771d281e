// `ricecal run STUDY [--jobs K] [--output DIR] [--json] [--no-plots] [--quiet]`
// runs a study (README "Studies") end to end and writes its report folder.
// Rerunning resumes: finished runs come from the run store in the folder.
// Exit 0 when the study completed, 2 on a bad study or a stage that cannot go
// on (the message names the JSON path; what finished is reported), 130 after
// an interrupt (finished runs are stored; run the same command to resume).
#include "verb.hpp"

#include <cstdio>
#include <iostream>
#include <memory>

#include "calibration/analysis/atomic_write.hpp"
#include "calibration/runner/runner.hpp"
#include "calibration/study/study.hpp"
#include "calibration/study/study_context.hpp"
#include "calibration/study/study_run.hpp"

namespace ricecal::cli {

namespace {

std::string g6(double v) {
  char b[32];
  std::snprintf(b, sizeof b, "%.6g", v);
  return b;
}

void print_summary(const nlohmann::ordered_json& r, const std::filesystem::path& dir) {
  std::printf("study %s: %s\n", r["study_file"].get<std::string>().c_str(), r["status"].get<std::string>().c_str());
  const auto& c = r["calibration"];
  if (c.contains("factors")) {
    std::printf("calibrated point (%s)%s:\n", c["from"].get<std::string>().c_str(),
                c.value("flagged", false) ? " [FLAGGED: target out of reach]" : "");
    for (const auto& f : c["factors"])
      std::printf("  %-12s %-12s %-6s%s%s\n", f["name"].get<std::string>().c_str(),
                  g6(f["value"].get<double>()).c_str(), f["unit"].get<std::string>().c_str(),
                  f.contains("ratio_to_article")
                      ? (" " + g6(f["ratio_to_article"].get<double>()) + "x the article's").c_str()
                      : "",
                  f["varied"].get<bool>()      ? ""
                  : f["no_effect"].get<bool>() ? " (held; no effect)"
                                               : " (held)");
  }
  for (const auto& s : r["stages"])
    if (s["kind"] == "verification")
      for (const auto& q : s["responses"])
        if (q.contains("rel_error_pct") && q["rel_error_pct"].is_number())
          std::printf("verification: %s = %s (measured %s): relative error %.3g %%\n",
                      q["name"].get<std::string>().c_str(), g6(q["mean"].get<double>()).c_str(),
                      g6(q["measured"].get<double>()).c_str(), q["rel_error_pct"].get<double>());
  std::printf("runs: %d executed, %d from the store; wall %.1f s\nreport: %s\n", r["runs"]["executed"].get<int>(),
              r["runs"]["from_store"].get<int>(), r["timing"]["wall_s"].get<double>(),
              (dir / "report.md").string().c_str());
}

}  // namespace

void add_run_verb(CLI::App& app, int& exit_code) {
  auto* sub =
      app.add_subcommand("run", "Run a study (screening, path, surface, optimum, verification) and write its report");
  struct Args {
    std::string study, output;
    int jobs = 0;
    bool json = false, no_plots = false, quiet = false, check = false;
  };
  auto a = std::make_shared<Args>();
  sub->add_option("STUDY", a->study, "study file (\"format\": \"ricecal-study/1\")")->required();
  sub->add_option("-j,--jobs", a->jobs, "concurrent runs (default: the number of cores)")
      ->check(CLI::NonNegativeNumber);
  sub->add_option("-o,--output", a->output, "output folder (default: the study's \"output\", else results/<study>)");
  sub->add_flag("--json", a->json, "print the result JSON (ricecal-study-result/1) instead of the summary");
  sub->add_flag("--no-plots", a->no_plots, "write the plot scripts but do not run gnuplot");
  sub->add_flag("-q,--quiet", a->quiet, "no progress lines");
  sub->add_flag("--check", a->check, "only validate the study (schema, setting pointers) and list its stages");
  sub->callback([a, &exit_code] {
    const calibration::Study study = calibration::read_study(a->study);
    if (a->check) {
      const calibration::StudyContext context(study, 1);  // builds the simulators, checks every pointer
      std::printf("%s: valid; %zu factors, %zu responses, stages:", a->study.c_str(), study.factors.size(),
                  study.responses.size());
      for (const auto& s : study.stages) std::printf(" %s", s.kind.c_str());
      std::printf("\n");
      exit_code = kOk;
      return;
    }
    calibration::RunStudyOptions o;
    o.jobs = a->jobs;
    o.output = a->output;
    o.plots = !a->no_plots;
    o.progress = !a->quiet;
    const std::filesystem::path dir = calibration::output_folder(study, o);
    try {
      const auto r = calibration::run_study(study, o);
      if (a->json)
        std::cout << calibration::json_text(r, "the study result");
      else
        print_summary(r, dir);
      exit_code = kOk;
    } catch (const calibration::Interrupted&) {
      std::fprintf(stderr,
                   "interrupted: the finished runs are stored in %s; run `ricecal run %s` again to resume "
                   "(nothing finished runs twice). What finished is in %s.\n",
                   (dir / calibration::kRunStoreFile).string().c_str(), a->study.c_str(),
                   (dir / "report.md").string().c_str());
      exit_code = kInterrupted;
    } catch (const std::exception& e) {
      if (std::filesystem::exists(dir / calibration::kStudyResultFile))
        std::fprintf(stderr, "note: what finished is reported in %s; finished runs are kept in %s\n",
                     (dir / "report.md").string().c_str(), (dir / calibration::kRunStoreFile).string().c_str());
      throw;
    }
  });
}

}  // namespace ricecal::cli
