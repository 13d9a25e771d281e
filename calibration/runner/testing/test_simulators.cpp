#include "calibration/runner/testing/test_simulators.hpp"

#include <unistd.h>

#include <atomic>
#include <chrono>
#include <cmath>
#include <limits>
#include <mutex>
#include <set>
#include <stdexcept>
#include <thread>

namespace ricecal::calibration::testing {
namespace {

std::atomic<std::uint64_t> g_runs{0};

// splitmix64: a seed's reproducible pseudo-random number in [0, 1).
double uniform(std::uint64_t seed) {
  std::uint64_t z = seed + 0x9e3779b97f4a7c15ULL;
  z = (z ^ (z >> 30)) * 0xbf58476d1ce4e5b9ULL;
  z = (z ^ (z >> 27)) * 0x94d049bb133111ebULL;
  z ^= z >> 31;
  return static_cast<double>(z >> 11) * 0x1.0p-53;
}

class Noop final : public Simulator {
 public:
  std::string identity() const override { return "test/noop"; }
  nlohmann::json default_settings() const override { return nlohmann::json::object(); }
  RunOutput run(const nlohmann::json&, std::uint64_t) const override {
    ++g_runs;
    RunOutput out;
    out.ok = true;
    out.responses = {{"y", 0.0}};
    return out;
  }
};

class Analytic final : public Simulator {
 public:
  std::string identity() const override { return "test/analytic/1"; }
  nlohmann::json default_settings() const override { return {{"x", 0.5}}; }
  RunOutput run(const nlohmann::json& s, std::uint64_t seed) const override {
    ++g_runs;
    RunOutput out;
    if (const double ms = s.value("sleep_ms", 0.0); ms > 0)
      std::this_thread::sleep_for(std::chrono::duration<double, std::milli>(ms));
    if (s.value("throw", false)) throw std::runtime_error("analytic simulator asked to throw");
    if (s.value("fail", false)) {
      out.error = "analytic simulator asked to fail";
      return out;
    }
    if (s.value("flaky", false)) {
      std::lock_guard lock(mutex_);
      if (failed_once_.insert(s.dump() + "#" + std::to_string(seed)).second) {
        out.error = "flaky first attempt";
        return out;
      }
    }
    const double x = s.at("x").get<double>();
    double z = 0;  // enough arithmetic that a different rounding anywhere would show
    for (int k = 1; k <= 200; ++k) z += std::sin(k * x + static_cast<double>(seed % 1000)) / k;
    out.ok = true;
    out.responses = {{"y", (x - 0.3) * (x - 0.3) + 0.01 * uniform(seed)}, {"z", z}};
    if (s.value("nan", false)) out.responses["y"] = std::numeric_limits<double>::quiet_NaN();
    out.detail = {{"curve", {x, x * x, x * x * x}}};
    return out;
  }

 private:
  mutable std::mutex mutex_;
  mutable std::set<std::string> failed_once_;
};

}  // namespace

std::unique_ptr<Simulator> make_test_simulator(const nlohmann::json& spec, const std::string& path) {
  if (spec.is_object() && spec.contains("test_simulator")) {
    const std::string kind = spec["test_simulator"].get<std::string>();
    if (kind == "noop") return std::make_unique<Noop>();
    if (kind == "analytic") return std::make_unique<Analytic>();
    throw std::invalid_argument(path + ": unknown test simulator " + kind);
  }
  return make_simulator(spec, path);
}

std::uint64_t test_simulator_runs() { return g_runs.load(); }

std::filesystem::path fresh_test_dir(const std::string& name) {
  const auto dir =
      std::filesystem::temp_directory_path() / ("ricecal-runner-test-" + std::to_string(::getpid()) + "-" + name);
  std::filesystem::remove_all(dir);
  std::filesystem::create_directories(dir);
  return dir;
}

}  // namespace ricecal::calibration::testing
