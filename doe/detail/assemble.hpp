#pragma once
// Shared last step of every design generator: append centre points, number the
// standard order, note asymmetric levels.
#include <string>
#include <vector>

#include "doe/design.hpp"

namespace ricecal::doe::detail {

Design assemble(std::string kind, std::vector<Coding> coding, const Eigen::MatrixXd& points, std::size_t centre_points,
                std::vector<std::string> notes = {});

// Product of ±1 columns of a two-level full factorial in Yates order (first factor fastest).
Eigen::MatrixXd yates_full_factorial(std::size_t k);

}  // namespace ricecal::doe::detail
