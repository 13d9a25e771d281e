#pragma once
// Simulators given by formulas, in process: {"analytic": NAME}. They answer in
// microseconds and their optimum is known, so a study can be tested through all
// stages against the right answer (and worked examples run instantly).
//   bowl       y = y0 + Σ_i w_i (x_i − c_i)² (+ seeded Gaussian noise of sd noise_sd);
//              also "distance" = √Σ (x_i − c_i)². Settings: {"x": {...}, "centre": {...},
//              "weight": {...}, "y0": 0.5, "noise_sd": 0}
//   power_law  y = y0 · Π_i (x_i / ref_i)^p_i · (1 + noise_rel·N(0,1)); a factor with p_i = 0 has
//              no effect. Settings: {"x": {...}, "ref": {...}, "power": {...}, "y0": 1,
//              "noise_rel": 0}. Returns "y" and a curve {"displacement": [...], "y": [...]}
//              (y rising linearly to its value) like a bending test's force-displacement curve.
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "calibration/runner/simulator.hpp"

namespace ricecal::calibration {

// Throws study.schema.107 (naming `path`/analytic) when the kind is unknown.
std::unique_ptr<Simulator> make_analytic_simulator(const nlohmann::json& spec, const std::string& path);

}  // namespace ricecal::calibration
