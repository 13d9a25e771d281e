// Fuzz target: the analyze-file reader (`ricecal analyze FILE`): parse and
// validate, as the verb does before any fit.
#include "calibration/analysis/analyze_file.hpp"
#include "fuzz/fuzz_target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return ricecal::fuzz::refuse_cleanly("analyze_file_fuzz", [&] {
    (void)ricecal::calibration::parse_analyze_file(ricecal::fuzz::text_of(data, size), "fuzz.json");
  });
}
