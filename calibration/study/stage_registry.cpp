// The stages of a study: one line per kind, alphabetical. A new stage is one
// file with its run function, its options in stage_options.hpp and their
// reader in stage_reader.cpp.
#include "calibration/study/stages.hpp"

namespace ricecal::calibration {

namespace {
const StageKind kStages[] = {
    {"least_squares", "the factors fitted directly to the measured values, with standard errors", run_least_squares},
    {"optimum", "desirability optimum of the surface model toward the goals", run_optimum},
    {"path", "steepest ascent/descent (or the corner path) toward the target", run_path},
    {"screening", "Plackett-Burman screening: effects, p-values, significant factors", run_screening},
    {"surface", "Box-Behnken / central composite response surface around the path's best step", run_surface},
    {"verification", "fresh seeds at the optimum; relative error against the measurement", run_verification},
};
}  // namespace

std::span<const StageKind> stage_registry() { return kStages; }

const StageKind* find_stage(const std::string& name) {
  for (const auto& s : kStages)
    if (name == s.name) return &s;
  return nullptr;
}

}  // namespace ricecal::calibration
