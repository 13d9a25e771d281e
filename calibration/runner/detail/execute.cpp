#include "calibration/runner/detail/execute.hpp"

#include "calibration/runner/detail/interrupt.hpp"

#include <chrono>
#include <cmath>
#include <exception>

namespace ricecal::calibration::detail {
namespace {

RunOutput attempt(const Simulator& sim, const nlohmann::json& settings, std::uint64_t seed) {
  const auto t0 = std::chrono::steady_clock::now();
  RunOutput out;
  try {
    out = sim.run(settings, seed);
  } catch (const std::exception& e) {
    out = RunOutput{};
    out.error = std::string("the simulator threw: ") + e.what();
  } catch (...) {
    out = RunOutput{};
    out.error = "the simulator threw an unknown exception";
  }
  if (out.seconds <= 0) out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  if (out.ok) {
    if (std::string why = response_problem(out.responses); !why.empty()) {
      out.ok = false;
      out.error = why;
    }
  }
  if (!out.ok) {
    out.responses = nlohmann::json::object();
    if (out.error.empty()) out.error = "the simulator reported a failure without a reason";
  }
  return out;
}

}  // namespace

std::string response_problem(const nlohmann::json& responses) {
  if (!responses.is_object()) return "the responses are " + std::string(responses.type_name()) + ", not an object";
  if (responses.empty()) return "the simulator returned no responses";
  for (const auto& [name, v] : responses.items()) {
    if (!v.is_number())
      return "response \"" + name + "\" is " + (v.is_null() ? std::string("null") : "a " + std::string(v.type_name())) +
             ", not a number";
    const double x = v.get<double>();
    if (std::isnan(x)) return "response \"" + name + "\" is NaN, not a number";
    if (!std::isfinite(x)) return "response \"" + name + "\" is infinite";
  }
  return "";
}

Execution execute_run(const Simulator& sim, const nlohmann::json& settings, std::uint64_t seed, bool retry) {
  Execution ex;
  ex.output = attempt(sim, settings, seed);
  ex.attempts = 1;
  if (ex.output.ok || !retry || stop_requested()) return ex;
  const std::string first = ex.output.error;
  ex.output = attempt(sim, settings, seed);
  ex.attempts = 2;
  ex.retried_after = first;
  if (!ex.output.ok)
    ex.output.error = ex.output.error == first ? ex.output.error + " (twice)"
                                               : "attempt 1: " + first + "; attempt 2: " + ex.output.error;
  return ex;
}

}  // namespace ricecal::calibration::detail
