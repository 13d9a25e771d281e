#pragma once
// The blocks every virtual test's settings file may carry besides the test's
// own block:
//   {"test": NAME?, BLOCK: {...}, "plant": {...}, "bonds": {...},
//    "materials": {...}, "contacts": {...}, "run": {...},
//    "effects": {...}, "covariates": {...}}
// Every key is optional (defaults: the article's, and the test's
// acceleration from data/article_defaults.json "acceleration"); unknown keys
// are errors naming their JSON path. The test's own block and "run" are
// validated by the test's run function, the plant, bonds and materials here
// (once: the engine receives them as they are). The effects
// (effects/effect.hpp) are read and checked here too; their parameter
// transforms are applied to the bonds and materials, and what they could not
// read (a covariate not given) is in `warnings`.
#include "sims/effects/effect.hpp"
#include "sims/lab/run_options.hpp"
#include "sims/plant/bond_classes.hpp"
#include "sims/plant/material_set.hpp"
#include "sims/plant/plant_options.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace ricecal::sims {

struct LabSettings {
  PlantOptions plant = PlantOptions::article();
  BondTable bonds = BondTable::article();
  MaterialSet materials = MaterialSet::article();
  RunOptions run;
  ActiveEffects effects;              // empty: the base model
  std::vector<std::string> warnings;  // from the effects
};

// The run block of a test before any settings file: its acceleration ("bending", "tensile", ...).
RunOptions article_run(const std::string& test);

// Reads the common blocks of `settings` (an object) for `test`, whose own block is `block` ("" = none).
LabSettings read_lab_settings(const nlohmann::json& settings, const std::string& test, const std::string& block);

// The complete resolved settings of `test` without a file: "test", "plant",
// "bonds", "materials", "contacts", "run" (the caller adds its block), so any
// JSON pointer a calibration varies can be checked against it.
nlohmann::json lab_defaults(const std::string& test);

// The result every test returns: {"test", "responses", "warnings"}.
nlohmann::json lab_result(const std::string& test, nlohmann::json responses, const std::vector<std::string>& warnings);
// The same, with the settings' warnings (the effects') before the run's.
nlohmann::json lab_result(const std::string& test, nlohmann::json responses, const LabSettings& settings,
                          const std::vector<std::string>& warnings);

// "key unit range help" lines of the common blocks, for `ricecal sim --list`.
std::vector<std::string> describe_common_blocks();

}  // namespace ricecal::sims
