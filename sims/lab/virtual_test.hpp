#pragma once
// The virtual lab tests that `ricecal sim TEST [SETTINGS.json]` and a
// calibration run, listed once in virtual_test_registry.cpp (one row per
// test, alphabetical). A test reads its settings from JSON (every key
// optional; defaults are the article's; lab_settings.hpp names the blocks)
// and returns {"test", "responses", "warnings"} plus, for the tests with a
// loading curve (bending, tensile, shear, junction-tensile, junction-shear), "curve": {"displacement_m": [...],
// "force_N": [...]}.
//
// Adding a test is one file pair in lab/ (its options with their field table,
// validation and run, and the three functions below) and one row in the
// registry.
#include "sims/lab/progress.hpp"

#include <nlohmann/json.hpp>

#include <span>
#include <string>
#include <vector>

namespace ricecal::sims {

struct VirtualTest {
  const char* name;     // e.g. "bending"
  const char* summary;  // one line for --list
  const char* block;    // its settings block, "" if none
  bool runs;            // false: settings and validation only (every test listed runs)
  // The complete resolved settings without a file: every block the test
  // reads ("test", "plant", "bonds", "materials", "contacts", "run" and its
  // block), so a JSON pointer such as /bonds/primary_stalks/kn_N_m3 can be
  // checked against it.
  nlohmann::json (*defaults)();
  nlohmann::json (*run)(const nlohmann::json& settings, const ProgressObserver& progress);
  std::vector<std::string> (*fields)();  // "key unit range help" lines of the block
  // Whether a run at these settings follows /run/seed (another seed, other responses);
  // nullptr: never. Read from the test's code, not guessed (virtual_test_registry.cpp).
  bool (*seed_dependent)(const nlohmann::json& settings) = nullptr;
};

std::span<const VirtualTest> virtual_tests();
const VirtualTest* find_virtual_test(const std::string& name);  // nullptr if unknown

// VirtualTest::seed_dependent of test `name` at `settings` (false for a test without one).
// Throws sims::Error on settings whose effects block is malformed.
bool virtual_test_seed_dependent(const std::string& name, const nlohmann::json& settings);

// Runs a test on settings (null = the defaults). Throws sims::Error on bad
// settings. Safe to call from several threads at once: a run shares no
// mutable state with another. `progress` (default: silent) is told how far
// the run has got; it never changes the result.
nlohmann::json run_virtual_test(const std::string& name, const nlohmann::json& settings,
                                const ProgressObserver& progress = {});

// The "key unit range help" lines of the blocks every test reads (run, bonds,
// materials, contacts, plant), for `ricecal sim --list`.
std::vector<std::string> describe_common_settings();

}  // namespace ricecal::sims
