#pragma once
// Small validation predicates shared by the options structs' validate().
#include "sims/error.hpp"

#include <cmath>
#include <sstream>
#include <string>
#include <vector>

namespace ricecal::sims::detail {

inline std::string num(double x) {
  std::ostringstream s;
  s.precision(6);
  s << x;
  return s.str();
}

// value must be finite and > 0
inline void require_positive(std::vector<Problem>& out, const std::string& path, double v,
                             const char* fix = "give a positive value") {
  if (!std::isfinite(v))
    out.push_back({"sims.settings.110", path, num(v) + " is not a finite number; " + fix});
  else if (v <= 0)
    out.push_back({"sims.settings.111", path, num(v) + " must be greater than 0; " + fix});
}
inline void require_non_negative(std::vector<Problem>& out, const std::string& path, double v,
                                 const char* fix = "give a value >= 0") {
  if (!std::isfinite(v))
    out.push_back({"sims.settings.110", path, num(v) + " is not a finite number; " + fix});
  else if (v < 0)
    out.push_back({"sims.settings.112", path, num(v) + " must not be negative; " + fix});
}
inline void require_range(std::vector<Problem>& out, const std::string& path, double v, double lo, double hi,
                          const char* unit = "") {
  if (!std::isfinite(v))
    out.push_back({"sims.settings.110", path,
                   num(v) + " is not a finite number; give a value in [" + num(lo) + ", " + num(hi) + "]" + unit});
  else if (v < lo || v > hi)
    out.push_back(
        {"sims.settings.113", path,
         num(v) + unit + " is outside [" + num(lo) + ", " + num(hi) + "]" + unit + "; give a value in that range"});
}
inline void require_count(std::vector<Problem>& out, const std::string& path, int v, int lo,
                          const char* what = "count") {
  if (v < lo)
    out.push_back({"sims.settings.114", path,
                   std::string(what) + " " + std::to_string(v) + " must be at least " + std::to_string(lo)});
}

}  // namespace ricecal::sims::detail
