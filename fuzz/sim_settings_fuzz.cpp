// Fuzz target: the settings reader of `ricecal sim TEST FILE`: the common
// blocks (plant, bonds, materials, contacts, run) and the test's own block,
// read and validated as a run does before it builds anything. The first byte
// picks the test (the seeds carry it), the rest is the settings file.
#include "base/json_text.hpp"
#include "fuzz/fuzz_target.hpp"
#include "sims/lab/bending.hpp"
#include "sims/lab/lab_settings.hpp"
#include "sims/lab/stack.hpp"
#include "sims/lab/tensile_shear.hpp"
#include "sims/lab/threshing.hpp"

#include <array>

namespace {
namespace s = ricecal::sims;

void read_settings(const std::string& test, const nlohmann::json& j) {
  const std::string block = test.rfind("stack-", 0) == 0 ? "stack" : test;
  const s::LabSettings c = s::read_lab_settings(j, test, block == "plant" ? "" : block);
  std::vector<s::Problem> problems = c.run.validate();
  if (test == "bending") {
    const auto o =
        j.contains("bending") ? s::bending_options_from_json(j["bending"], "/bending") : s::BendingOptions::article();
    problems = o.validate(c.plant);
  } else if (test == "tensile" || test == "shear") {
    auto o = s::SampleTestOptions::article(test);
    if (j.contains(test)) o = s::sample_options_from_json(j[test], "/" + test, o);
    problems = o.validate(c.plant, "/" + test);
  } else if (test == "threshing") {
    const auto o = j.contains("threshing") ? s::threshing_options_from_json(j["threshing"], "/threshing")
                                           : s::ThreshingOptions::article();
    problems = o.validate();
  } else if (block == "stack") {
    auto o = s::StackOptions::article(test.substr(6));
    if (j.contains("stack")) o = s::stack_options_from_json(j["stack"], "/stack", o);
    problems = o.validate(c.plant);
  }
  (void)problems;  // a problem list is a refusal; only a crash or a stray exception is a finding
}
}  // namespace

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  static const std::array<const char*, 8> kTests{
      "bending",           "plant",   "shear",    "stack-grain-grain", "stack-grain-stalk",
      "stack-stalk-stalk", "tensile", "threshing"};
  if (size == 0) return 0;
  const std::string test = kTests[data[0] % kTests.size()];
  return ricecal::fuzz::refuse_cleanly("sim_settings_fuzz", [&] {
    const auto j = ricecal::parse_json(ricecal::fuzz::text_of(data + 1, size - 1), "fuzz.json", "sims.settings.100");
    read_settings(test, j);
  });
}
