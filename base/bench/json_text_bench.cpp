// Speed of the strict JSON reader against nlohmann::json's own parse, on the
// same text: `base_json_bench [FILE] [REPEATS]`. Without FILE it reads a
// generated 1 MB document shaped like ricecal input (objects of settings,
// arrays of runs with numbers and names). Prints the median time of each and
// the ratio strict / plain. A measurement, never an assertion.
#include <algorithm>
#include <chrono>
#include <cstdio>
#include <string>
#include <vector>

#include "base/json_text.hpp"

namespace {

std::string generated_document() {
  std::string s = "{\"format\": \"ricecal-bench/1\", \"settings\": {";
  for (int i = 0; i < 200; ++i) s += "\"setting_" + std::to_string(i) + "_m\": " + std::to_string(0.001 * i) + ", ";
  s += "\"last\": true}, \"runs\": [";
  for (int r = 0; s.size() < 1'000'000; ++r) {
    if (r) s += ", ";
    s += "{\"run\": " + std::to_string(r) + ", \"name\": \"run number " + std::to_string(r) + "\", \"levels\": [";
    for (int k = 0; k < 6; ++k) s += (k ? ", " : "") + std::to_string(-1.0 + 0.37 * k + 1e-4 * r);
    s += "], \"response\": {\"peak_force_N\": " + std::to_string(12.5 + 0.01 * r) + ", \"ok\": null}}";
  }
  return s + "]}";
}

template <class F>
double median_ms(F&& f, int repeats) {
  std::vector<double> t;
  for (int i = 0; i < repeats; ++i) {
    const auto start = std::chrono::steady_clock::now();
    f();
    t.push_back(std::chrono::duration<double, std::milli>(std::chrono::steady_clock::now() - start).count());
  }
  std::sort(t.begin(), t.end());
  return t[t.size() / 2];
}

}  // namespace

int main(int argc, char** argv) {
  const std::string text = argc > 1 ? ricecal::read_text_file(argv[1], "bench.io.100") : generated_document();
  const int repeats = argc > 2 ? std::max(1, std::atoi(argv[2])) : 31;
  std::size_t sink = 0;
  const double plain = median_ms([&] { sink += nlohmann::json::parse(text).size(); }, repeats);
  const double strict = median_ms([&] { sink += ricecal::parse_json(text, "bench", "bench.json.100").size(); }, repeats);
  const double plain_ordered = median_ms([&] { sink += nlohmann::ordered_json::parse(text).size(); }, repeats);
  const double strict_ordered =
      median_ms([&] { sink += ricecal::parse_ordered_json(text, "bench", "bench.json.100").size(); }, repeats);
  std::printf("document: %zu bytes (%s), %d repeats, median times\n", text.size(), argc > 1 ? argv[1] : "generated",
              repeats);
  std::printf("json          nlohmann::json::parse %8.2f ms   ricecal::parse_json         %8.2f ms   ratio %.2f\n",
              plain, strict, strict / plain);
  std::printf("ordered_json  ordered_json::parse   %8.2f ms   ricecal::parse_ordered_json %8.2f ms   ratio %.2f\n",
              plain_ordered, strict_ordered, strict_ordered / plain_ordered);
  return sink == 0 ? 1 : 0;
}
