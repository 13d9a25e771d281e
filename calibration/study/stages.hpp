#pragma once
// The stages a study runs, one file each, listed in stage_registry.cpp:
//   screening     Plackett-Burman (or a two-level factorial) over every factor: effects, p-values,
//                 the significant factors, the seed scatter beside the effects
//   path          steepest ascent/descent (or the equal-step corner path) from the screening
//                 centre until the response passes the target
//   surface       Box-Behnken or central composite around the path step nearest the target,
//                 quadratic fit with elimination, reachability, region moves
//   optimum       Derringer-Suich desirability on the surface model (NLopt multistart)
//   verification  fresh seeds at the optimum; relative error against the measurement
//   least_squares the factors fitted directly to the measured values (Levenberg-Marquardt)
#include <span>
#include <string>

#include "calibration/study/stage_options.hpp"
#include "calibration/study/study_context.hpp"
#include "calibration/study/study_state.hpp"

namespace ricecal::calibration {

using StageRun = void (*)(const StageSpec& spec, StudyContext& context, StudyState& state);

struct StageKind {
  const char* name;
  const char* summary;
  StageRun run;
};

std::span<const StageKind> stage_registry();  // alphabetical
const StageKind* find_stage(const std::string& name);

void run_least_squares(const StageSpec&, StudyContext&, StudyState&);
void run_optimum(const StageSpec&, StudyContext&, StudyState&);
void run_path(const StageSpec&, StudyContext&, StudyState&);
void run_screening(const StageSpec&, StudyContext&, StudyState&);
void run_surface(const StageSpec&, StudyContext&, StudyState&);
void run_verification(const StageSpec&, StudyContext&, StudyState&);

}  // namespace ricecal::calibration
