#pragma once
// Two-level full and fractional factorial designs in standard (Yates) order:
// the first factor varies fastest, starting at −1, as in Design-Expert.
#include <string>
#include <vector>

#include "doe/design.hpp"

namespace ricecal::doe {

// 2^k runs (+ centre points). k = factors.size() in 1..20; doe.design.114 otherwise.
Design full_factorial(std::vector<Coding> factors, std::size_t centre_points = 0);

// 2^(k−p) runs: the first k−p factors form a full factorial; each generator defines one
// of the remaining factors as a signed product of earlier ones, written with factor
// letters ("D=ABC", "E=-ABD") or names joined by '*' ("x4=x1*x2*x3"). Generators must
// define the last p factors, in order. Throws doe.design.113 for malformed generators.
Design fractional_factorial(std::vector<Coding> factors, const std::vector<std::string>& generators,
                            std::size_t centre_points = 0);

}  // namespace ricecal::doe
