#pragma once
// Derringer–Suich desirability as in Design-Expert (doe_anchors §1.5):
//   maximise: d = 0 below L, ((y−L)/(U−L))^w on [L,U], 1 above U
//   minimise: d = 1 below L, ((U−y)/(U−L))^w on [L,U], 0 above U
//   target:   d = ((y−L)/(T−L))^w_lower on [L,T], ((U−y)/(U−T))^w_upper on [T,U], 0 outside
//   in range: d = 1 on [L,U], 0 outside
//   none:     d = 1 (not counted)
// Overall D = (Π d_i^{r_i})^{1/Σ r_i} over goals other than none/in-range; in-range d_i
// multiply D but do not count in Σ r_i (so D = 0 when any is out of range).
#include <string>
#include <vector>

namespace ricecal::doe {

enum class Goal { none, maximize, minimize, target, in_range };

struct ResponseGoal {
  std::string response;  // name, for messages and reports
  Goal goal = Goal::none;
  double lower = 0.0;                         // L
  double upper = 1.0;                         // U, > L
  double target = 0.0;                        // T, L <= T <= U (target goal only)
  double weight_lower = 1.0;                  // w (maximise/minimise) or w_lower (target), in [0.1, 10]
  double weight_upper = 1.0;                  // w_upper (target goal), in [0.1, 10]
  int importance = 3;                         // r, 1..5 (Design-Expert's + to +++++)
  std::vector<std::string> validate() const;  // messages; empty when valid
};

// d_i for one response value. Throws doe.optimize.301 when the goal is invalid.
double desirability(const ResponseGoal& goal, double y);

// Overall D for the values y (one per goal). Throws doe.optimize.301 / .302 (size mismatch).
// Returns 1 when no goal counts and none is violated.
double overall_desirability(const std::vector<ResponseGoal>& goals, const std::vector<double>& y);

}  // namespace ricecal::doe
