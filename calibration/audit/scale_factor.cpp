#include "calibration/audit/scale_factor.hpp"

#include <algorithm>
#include <cmath>
#include <sstream>

namespace ricecal::calibration {

namespace {
struct Candidate {
  double value;
  std::string text;
};

std::vector<Candidate> nice_candidates(const std::vector<int>& hints) {
  std::vector<Candidate> c;
  auto add = [&](double v, const std::string& t) {
    c.push_back({v, t});
    c.push_back({1.0 / v, "1/" + (t.find(' ') == std::string::npos ? t : "(" + t + ")")});
  };
  for (int h : hints)
    if (h >= 2) {
      add(h, std::to_string(h));
      add(static_cast<double>(h) * h, std::to_string(h * h) + " = " + std::to_string(h) + "^2");
    }
  for (int m = 1; m <= 12; ++m) add(std::pow(10.0, m), "1e" + std::to_string(m));
  // Squares of common unit conversions (mm↔m, inch↔mm, min↔s, h↔s, g).
  const std::pair<double, const char*> units[] = {{25.4, "25.4"}, {60.0, "60"}, {3600.0, "3600"}, {9.81, "9.81"}};
  for (const auto& [u, t] : units) {
    add(u, t);
    add(u * u, std::string(t) + "^2");
  }
  for (int n = 2; n <= 100; ++n) {
    const int r = static_cast<int>(std::lround(std::sqrt(n)));
    add(n, r * r == n ? std::to_string(n) + " = " + std::to_string(r) + "^2" : std::to_string(n));
  }
  return c;
}
}  // namespace

std::string nice_number(double low, double high, const std::vector<int>& hints) {
  for (const auto& c : nice_candidates(hints))
    if (c.value >= low * (1 - 1e-12) && c.value <= high * (1 + 1e-12)) return c.text;
  return "";
}

std::optional<ScaleFactor> find_scale_factor(const std::vector<std::pair<PrintedValue, double>>& cells,
                                             const std::vector<int>& hints) {
  struct End {
    double k;
    int delta;  // +1 opens, −1 closes
    std::size_t cell;
  };
  std::vector<End> ends;
  std::size_t usable = 0;
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const auto& [p, c] = cells[i];
    if (p.kind != PrintedValue::Kind::exact || c == 0.0 || p.value == 0.0) continue;
    double a = (p.value - p.half_unit) / c, b = (p.value + p.half_unit) / c;
    if (a > b) std::swap(a, b);
    if (b <= 0) continue;  // sign flips are not a scale factor
    a = std::max(a, 0.0);
    ends.push_back({a, +1, i});
    ends.push_back({b, -1, i});
    ++usable;
  }
  if (usable < 3) return std::nullopt;
  std::sort(ends.begin(), ends.end(),
            [](const End& x, const End& y) { return x.k < y.k || (x.k == y.k && x.delta > y.delta); });
  int depth = 0, best = 0;
  double best_low = 0, best_high = 0;
  for (std::size_t i = 0; i < ends.size(); ++i) {
    depth += ends[i].delta;
    if (ends[i].delta > 0 && depth > best) {
      best = depth;
      best_low = ends[i].k;
      best_high = i + 1 < ends.size() ? ends[i + 1].k : ends[i].k;
    }
  }
  ScaleFactor s;
  s.low = best_low;
  s.high = best_high;
  s.k = 0.5 * (best_low + best_high);
  for (std::size_t i = 0; i < cells.size(); ++i) {
    const auto& [p, c] = cells[i];
    if (p.kind == PrintedValue::Kind::exact && c != 0.0 && p.agrees(s.k * c)) s.cells.push_back(i);
  }
  std::size_t at_one = 0;
  for (const auto& [p, c] : cells) at_one += p.kind == PrintedValue::Kind::exact && p.agrees(c);
  if (s.low <= 1.0 && s.high >= 1.0) return std::nullopt;
  if (s.cells.size() < 3 || s.cells.size() <= at_one || 5 * s.cells.size() < 3 * usable) return std::nullopt;
  s.nice = nice_number(s.low, s.high, hints);
  return s;
}

}  // namespace ricecal::calibration
