#pragma once
// A uniform scale factor across a printed table: printed ≈ k · computed for (almost)
// every cell. Each cell with printed value p (± half unit u) and computed value c
// admits k in [(p − u)/c, (p + u)/c]; the k lying in the most intervals is found by a
// sweep over the interval ends (interval stabbing), so one wrong cell cannot move it.
#include <optional>
#include <string>
#include <vector>

#include "calibration/analysis/printed_value.hpp"

namespace ricecal::calibration {

struct ScaleFactor {
  double k = 1.0;                  // midpoint of the best-supported interval
  double low = 1.0, high = 1.0;    // every k in [low, high] explains the same cells
  std::vector<std::size_t> cells;  // indices (into the input) explained by k
  std::string nice;                // "25 = 5^2" when a simple number lies in [low, high], else ""
};

// `hints` are integers that may explain k (run count, replicate counts).
// Returns nothing when fewer than 3 cells are usable or k = 1 is as good.
std::optional<ScaleFactor> find_scale_factor(const std::vector<std::pair<PrintedValue, double>>& cells,
                                             const std::vector<int>& hints = {});

// The simplest "nice" number in [low, high] ("25 = 5^2", "1000", "1/12"), or "".
std::string nice_number(double low, double high, const std::vector<int>& hints = {});

}  // namespace ricecal::calibration
