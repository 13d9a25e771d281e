// Fuzz target: the result and golden reader of `ricecal check`: the document
// read as the verb reads it, then checked against itself (every comparison
// walks the whole result).
#include "base/json_text.hpp"
#include "calibration/regression/check.hpp"
#include "calibration/regression/study_check.hpp"
#include "fuzz/fuzz_target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  return ricecal::fuzz::refuse_cleanly("result_fuzz", [&] {
    const auto doc = ricecal::parse_ordered_json(ricecal::fuzz::text_of(data, size), "fuzz.json", "check.input.401");
    if (doc.contains("schema") && doc["schema"] == "ricecal-study-result/1")
      (void)ricecal::calibration::check_study_result(doc, doc);
    else
      (void)ricecal::calibration::check_result(doc, doc);
  });
}
