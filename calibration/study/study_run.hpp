#pragma once
// Runs a study end to end: builds the simulators (checking every setting
// pointer), runs the stages in order through one Runner (its store in the
// output folder, so rerunning the study resumes: finished runs come from the
// store and the statistics are recomputed), and writes the result JSON and the
// report — also when a stage fails or the run is interrupted, with what
// finished; the error (or Interrupted) is then rethrown.
#include <filesystem>
#include <nlohmann/json.hpp>
#include <string>

#include "calibration/study/study.hpp"

namespace ricecal::calibration {

struct RunStudyOptions {
  int jobs = 0;                  // concurrent runs (0 = the number of cores)
  std::filesystem::path output;  // output folder ("" = the study's "output", else results/<study stem>)
  bool progress = true;          // the runner's progress lines on stderr
  bool plots = true;             // draw the plots with gnuplot when it is installed
};

// The output folder a study writes to.
std::filesystem::path output_folder(const Study& study, const RunStudyOptions& options);

// The result (`"format": "ricecal-study-result/1"`), written to FOLDER/study-result.json with the report.
nlohmann::ordered_json run_study(const Study& study, const RunStudyOptions& options);

// File names inside the output folder.
inline constexpr const char* kStudyResultFile = "study-result.json";
inline constexpr const char* kRunStoreFile = "runs.sqlite";

}  // namespace ricecal::calibration
