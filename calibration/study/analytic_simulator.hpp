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
//   planted_beam  peak_force_N = strength·(1 + c_r·log10(v/1.667e-4))·(1 + c_m·(w − 30))·(1 + s):
//              three effects of known form (loading_rate, moisture, uniform_scale; absent at 0)
//              with an effect catalog, for checking the diagnosis against a planted answer.
//              Settings: {"x": {"strength"}, "bending": {"loading_speed_m_s"}, "covariates":
//              {"moisture_content_pct"}, "effects": {...}, "noise_rel": 0}
#include <memory>
#include <nlohmann/json.hpp>
#include <string>

#include "calibration/runner/simulator.hpp"

namespace ricecal::calibration {

// Throws study.schema.107 (naming `path`/analytic) when the kind is unknown.
std::unique_ptr<Simulator> make_analytic_simulator(const nlohmann::json& spec, const std::string& path);

}  // namespace ricecal::calibration
