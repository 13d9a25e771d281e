#pragma once
// In-process simulators for the runner's tests and benchmark (never part of
// the library): specs {"test_simulator": KIND, ...} with KIND
//   "noop"      responds {"y": 0} at once (the runner's own cost per run)
//   "analytic"  y = (x - 0.3)^2 + 0.01 * noise(seed), z = a series in x and the
//               seed; settings {"x": number, "sleep_ms": number?, "fail": bool?,
//               "nan": bool?, "throw": bool?, "flaky": bool?} — "flaky" fails the
//               first attempt of each (settings, seed) in this process
// Every other spec goes on to make_simulator.
#include "calibration/runner/simulator.hpp"

#include <cstdint>
#include <filesystem>
#include <string>

namespace ricecal::calibration::testing {

std::unique_ptr<Simulator> make_test_simulator(const nlohmann::json& spec, const std::string& path = "/simulator");

// Runs the test simulators executed in this process (attempts included).
std::uint64_t test_simulator_runs();

// An empty folder of the system temp folder, unique to this process and name.
std::filesystem::path fresh_test_dir(const std::string& name);

}  // namespace ricecal::calibration::testing
