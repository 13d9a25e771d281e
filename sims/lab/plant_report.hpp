#pragma once
// `ricecal sim plant`: the whole-plant geometry without a simulation: bodies
// and spheres per part, bonds per Table A7 class, the plant's height, and a
// VTK file of it with run.vtk_prefix (plant/geometry_vtk.hpp).
#include "sims/lab/progress.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace ricecal::sims {

nlohmann::json plant_report_defaults();
nlohmann::json run_plant_report(const nlohmann::json& settings, const ProgressObserver& progress);

}  // namespace ricecal::sims
