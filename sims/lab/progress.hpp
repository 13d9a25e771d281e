#pragma once
// How far a run has got, for whoever watches it (`ricecal sim` shows it with
// an ETA on a terminal). Reporting is not a setting: a run's results never
// depend on it, and the settings a calibration stores and hashes do not name
// it. The default observer is empty (silent).
#include <functional>

namespace ricecal::sims {

struct Progress {
  double done = 0;         // work done, in the test's own unit (steps, increments)
  double total = 0;        // work of the whole run in that unit (> 0)
  const char* stage = "";  // what runs now ("bending", "threshing, seed 2 of 5", ...)
};

// Called from the thread that runs the test, at each recorded point or sample
// (up to some thousands of times per run): an observer throttles its own output.
using ProgressObserver = std::function<void(const Progress&)>;

}  // namespace ricecal::sims
