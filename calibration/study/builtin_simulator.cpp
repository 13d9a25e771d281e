// The built-in virtual tests of sims/ behind the calibration's simulator
// interface. This is the only file of calibration/ that includes sims/.
#include "calibration/error.hpp"
#include "calibration/runner/command_simulator.hpp"
#include "calibration/runner/simulator.hpp"
#include "calibration/study/analytic_simulator.hpp"

#include "sims/effects/effect.hpp"
#include "sims/error.hpp"
#include "sims/lab/virtual_test.hpp"

#include <chrono>
#include <stdexcept>

namespace ricecal::calibration {
namespace {

class BuiltinSimulator final : public Simulator {
 public:
  explicit BuiltinSimulator(std::string test) : test_(std::move(test)) {}
  std::string identity() const override { return "ricecal-sims/" RICECAL_VERSION ":" + test_; }
  nlohmann::json default_settings() const override { return sims::find_virtual_test(test_)->defaults(); }
  nlohmann::json effect_catalog() const override { return sims::effect_catalog(test_); }
  // As the test's code declares it (sims/lab/virtual_test_registry.cpp). Settings the test
  // would refuse are not seed-dependent here: their run fails and says why.
  bool seed_dependent(const nlohmann::json& settings) const override {
    try {
      return sims::virtual_test_seed_dependent(test_, settings);
    } catch (const std::exception&) {
      return false;
    }
  }
  RunOutput run(const nlohmann::json& settings, std::uint64_t seed) const override {
    RunOutput out;
    nlohmann::json s = settings;
    s["run"]["seed"] = seed;
    const auto t0 = std::chrono::steady_clock::now();
    try {
      nlohmann::json r = sims::run_virtual_test(test_, s);
      // The run store takes numbers; the rest of a test's responses (its mode, what limited
      // the step, nested indicators, a response the run could not measure: null) stays in
      // the run's detail, where the report and `ricecal compare` can read it.
      nlohmann::json numbers = nlohmann::json::object(), other = nlohmann::json::object();
      for (const auto& [key, v] : r.at("responses").items()) (v.is_number() ? numbers : other)[key] = v;
      r.erase("responses");
      out.responses = std::move(numbers);
      out.detail = std::move(r);
      if (!other.empty()) out.detail["other_responses"] = std::move(other);
      out.ok = true;
    } catch (const std::exception& e) {
      out.error = e.what();
    }
    out.seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    return out;
  }

 private:
  std::string test_;
};

}  // namespace

std::unique_ptr<Simulator> make_simulator(const nlohmann::json& spec, const std::string& path) {
  if (is_command_spec(spec)) return make_command_simulator(spec, path);
  if (spec.is_object() && spec.contains("analytic")) return make_analytic_simulator(spec, path);
  if (!spec.is_object() || !spec.contains("test") || !spec["test"].is_string())
    throw Error("study.schema.103", path, "a simulator is {\"test\": NAME} (`ricecal sim --list` names them)");
  const std::string test = spec["test"].get<std::string>();
  const sims::VirtualTest* t = sims::find_virtual_test(test);
  if (!t || !t->runs)
    throw Error("study.schema.107", path + "/test",
                "\"" + test + "\" is not a built-in virtual test that runs; `ricecal sim --list` names them");
  return std::make_unique<BuiltinSimulator>(test);
}

}  // namespace ricecal::calibration
