#include "doe/desirability.hpp"

#include <cmath>
#include <sstream>

#include "doe/error.hpp"

namespace ricecal::doe {

std::vector<std::string> ResponseGoal::validate() const {
  std::vector<std::string> m;
  if (goal == Goal::none) return m;
  const std::string who = response.empty() ? "goal" : response;
  std::ostringstream os;
  os.precision(10);
  if (!std::isfinite(lower) || !std::isfinite(upper) || !(lower < upper)) {
    os << who << ": upper limit " << upper << " must be greater than lower limit " << lower;
    m.push_back(os.str());
  }
  if (goal == Goal::target && !(target >= lower && target <= upper)) {
    std::ostringstream t;
    t.precision(10);
    t << who << ": target " << target << " must lie within [" << lower << ", " << upper << "]";
    m.push_back(t.str());
  }
  for (double w : {weight_lower, weight_upper})
    if (!(w >= 0.1 && w <= 10.0)) m.push_back(who + ": weight " + std::to_string(w) + " must be in [0.1, 10]");
  if (importance < 1 || importance > 5)
    m.push_back(who + ": importance " + std::to_string(importance) + " must be 1..5");
  return m;
}

double desirability(const ResponseGoal& g, double y) {
  if (auto m = g.validate(); !m.empty()) throw Error("doe.optimize.301", "goal " + g.response, m.front());
  const double L = g.lower, U = g.upper;
  switch (g.goal) {
    case Goal::none: return 1.0;
    case Goal::in_range: return (y >= L && y <= U) ? 1.0 : 0.0;
    case Goal::maximize:
      if (y <= L) return 0.0;
      if (y >= U) return 1.0;
      return std::pow((y - L) / (U - L), g.weight_lower);
    case Goal::minimize:
      if (y <= L) return 1.0;
      if (y >= U) return 0.0;
      return std::pow((U - y) / (U - L), g.weight_lower);
    case Goal::target:
      if (y < L || y > U) return 0.0;
      if (y <= g.target) return g.target == L ? 1.0 : std::pow((y - L) / (g.target - L), g.weight_lower);
      return g.target == U ? 1.0 : std::pow((U - y) / (U - g.target), g.weight_upper);
  }
  return 0.0;
}

double overall_desirability(const std::vector<ResponseGoal>& goals, const std::vector<double>& y) {
  if (goals.size() != y.size())
    throw Error("doe.optimize.302", "responses",
                std::to_string(y.size()) + " response values for " + std::to_string(goals.size()) + " goals");
  long double log_sum = 0.0L;
  double weight = 0.0;
  bool in_range_ok = true;
  for (std::size_t i = 0; i < goals.size(); ++i) {
    const double d = desirability(goals[i], y[i]);
    if (goals[i].goal == Goal::none) continue;
    if (goals[i].goal == Goal::in_range) {
      in_range_ok = in_range_ok && d > 0.0;
      continue;
    }
    if (d <= 0.0) return 0.0;
    log_sum += static_cast<long double>(goals[i].importance) * std::log(static_cast<long double>(d));
    weight += goals[i].importance;
  }
  if (!in_range_ok) return 0.0;
  if (weight == 0.0) return 1.0;
  return static_cast<double>(std::exp(log_sum / weight));
}

}  // namespace ricecal::doe
