#pragma once
// What the verbs that run a study's simulations and print one result share
// (compare, diagnose): the result as JSON (--json) or as text, and an
// interrupted run that says how to resume (its finished runs are in the store).
#include <cstdio>
#include <iostream>
#include <string>

#include "calibration/analysis/atomic_write.hpp"
#include "calibration/runner/runner.hpp"
#include "verb.hpp"

namespace ricecal::cli {

// `produce()` returns {json, text}; the exit code is kOk or kInterrupted.
template <class Produce>
int print_study_result(const char* verb, const std::string& study, bool as_json, Produce produce) {
  try {
    const auto [json, text] = produce();
    if (as_json)
      std::cout << calibration::json_text(json, std::string("the result of ") + verb);
    else
      std::cout << text;
    return kOk;
  } catch (const calibration::Interrupted&) {
    std::fprintf(stderr, "interrupted: finished runs are stored; run `ricecal %s %s` again to resume\n", verb,
                 study.c_str());
    return kInterrupted;
  }
}

}  // namespace ricecal::cli
