#pragma once
// The table of virtual lab tests that `ricecal sim TEST [SETTINGS.json]`
// runs: one line per test, alphabetical. A test reads its settings from JSON
// (every key optional; defaults are the article's) and returns named
// responses as JSON.
//
// Settings file: {"test": NAME?, BLOCK: {...}, "plant": {...}, "bonds": {...},
//                 "materials": {...}, "contacts": {...}, "run": {...}}
// where BLOCK is the test's own block ("bending", "threshing", "stack",
// "tensile", "shear"). Unknown keys are errors naming their JSON path.
#include <nlohmann/json.hpp>

#include <span>
#include <string>
#include <vector>

namespace ricecal::sims {

struct VirtualTest {
  const char* name;              // e.g. "bending"
  const char* summary;           // one line for --list
  const char* block;             // its settings block, "" if none
  bool runs;                     // false: settings and validation only, the run is not implemented yet
  nlohmann::json (*defaults)();  // the article's settings (what runs without a file)
  nlohmann::json (*run)(const nlohmann::json& settings);  // -> {"test", "responses", "warnings", ...}
  std::vector<std::string> (*fields)();                   // "key: help" of the block
};

std::span<const VirtualTest> virtual_tests();
const VirtualTest* find_virtual_test(const std::string& name);  // nullptr if unknown

// Runs a test on settings (null = the defaults). Throws Error on bad settings.
nlohmann::json run_virtual_test(const std::string& name, const nlohmann::json& settings);

}  // namespace ricecal::sims
