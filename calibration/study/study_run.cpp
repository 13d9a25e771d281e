#include "calibration/study/study_run.hpp"

#include <chrono>
#include <cstdio>
#include <thread>

#include "calibration/analysis/atomic_write.hpp"
#include "calibration/error.hpp"
#include "calibration/runner/runner.hpp"
#include "calibration/study/stages.hpp"
#include "calibration/study/study_context.hpp"
#include "calibration/study/study_report.hpp"
#include "calibration/study/study_result.hpp"

namespace ricecal::calibration {

std::filesystem::path output_folder(const Study& study, const RunStudyOptions& options) {
  if (!options.output.empty()) return options.output;
  if (!study.output.empty()) return study.output;
  return std::filesystem::path("results") / std::filesystem::path(study.file).stem();
}

nlohmann::ordered_json run_study(const Study& study, const RunStudyOptions& options) {
  const auto t0 = std::chrono::steady_clock::now();
  const int jobs =
      options.jobs > 0 ? options.jobs : static_cast<int>(std::max(1u, std::thread::hardware_concurrency()));
  StudyContext ctx(study, jobs);  // checks every setting pointer before anything is written
  const std::filesystem::path dir = output_folder(study, options);
  std::error_code ec;
  std::filesystem::create_directories(dir, ec);
  if (ec) throw Error("study.io.100", dir.string(), "cannot create the output folder: " + ec.message());
  RunnerOptions ro;
  ro.jobs = jobs;
  ro.store = dir / kRunStoreFile;
  ro.progress = options.progress;
  Runner runner(ro);
  ctx.attach(runner);
  StudyState state;

  auto finish = [&](const std::string& status, const std::string& error) {
    nlohmann::ordered_json r = study_result(study, state, ctx, status, error, seconds_since(t0));
    write_json_atomically(dir / kStudyResultFile, r);
    write_study_report(r, dir, options.plots);
    return r;
  };
  std::size_t i = 0;
  try {
    for (; i < study.stages.size(); ++i) {
      const StageSpec& spec = study.stages[i];
      if (options.progress) std::fprintf(stderr, "stage %zu/%zu: %s\n", i + 1, study.stages.size(), spec.kind.c_str());
      const auto ts = std::chrono::steady_clock::now();
      find_stage(spec.kind)->run(spec, ctx, state);
      if (!state.stages.empty()) state.stages.back()["wall_s"] = seconds_since(ts);
    }
  } catch (const Interrupted&) {
    finish("interrupted", "interrupted during stage " + std::to_string(i + 1) + " (" + study.stages[i].kind + ")");
    throw;
  } catch (const std::exception& e) {
    finish("failed", e.what());
    throw;
  }
  return finish("complete", "");
}

}  // namespace ricecal::calibration
