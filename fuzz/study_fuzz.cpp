// Fuzz target: the study reader (`ricecal run STUDY --check`): parse and
// validate everything that needs no simulator. Settings files a study names
// are looked up beside the studies/ folder of the source tree.
#include "base/json_text.hpp"
#include "calibration/study/study.hpp"
#include "fuzz/fuzz_target.hpp"

#ifndef RICECAL_SOURCE_DIR
#define RICECAL_SOURCE_DIR "."
#endif

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return ricecal::fuzz::refuse_cleanly("study_fuzz", [&] {
    const auto doc = ricecal::parse_json(ricecal::fuzz::text_of(data, size), "fuzz.json", "study.json.100");
    (void)ricecal::calibration::parse_study(doc, "fuzz.json", RICECAL_SOURCE_DIR "/studies");
  });
}
