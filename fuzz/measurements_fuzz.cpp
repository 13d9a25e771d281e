// Fuzz target: the measurements reader, JSON and CSV (the first byte picks the form).
#include "calibration/diagnosis/measurements.hpp"
#include "fuzz/fuzz_target.hpp"

extern "C" int LLVMFuzzerTestOneInput(const std::uint8_t* data, std::size_t size) {
  if (size == 0) return 0;
  const bool csv = data[0] == ',';  // seeds: JSON files start with '{', CSV seeds with ','
  return ricecal::fuzz::refuse_cleanly("measurements_fuzz", [&] {
    if (csv)
      (void)ricecal::calibration::parse_measurements_csv(ricecal::fuzz::text_of(data + 1, size - 1), "fuzz.csv");
    else
      (void)ricecal::calibration::parse_measurements(ricecal::fuzz::text_of(data, size), "fuzz.json");
  });
}
