#pragma once
// A Design is data: the coded matrix in standard order plus the coding of every
// factor, the standard-order index of each row and an optional run order.
// Generators: factorial.hpp, plackett_burman.hpp, box_behnken.hpp,
// central_composite.hpp, steepest_path.hpp, or one of them by name (design_by_name.hpp);
// randomisation: run_order.hpp; CSV and JSON tables: design_writer.hpp.
#include <Eigen/Dense>
#include <string>
#include <vector>

#include "doe/coding.hpp"

namespace ricecal::doe {

// Most centre points a design takes (a replicate count, not a cost bound:
// designs are refused above this before anything is allocated).
inline constexpr std::size_t kMaxCentrePoints = 10'000;

struct Design {
  std::string kind;                    // "full_factorial", "fractional_factorial", "plackett_burman",
                                       // "box_behnken", "central_composite", "steepest_path", "corner_path"
  std::vector<Coding> coding;          // one per factor (column of `coded`)
  Eigen::MatrixXd coded;               // runs × factors, rows in standard order
  std::vector<std::size_t> std_order;  // 1-based standard-order number of each row (1..runs)
  std::vector<std::size_t> run_order;  // run_order[i] = 0-based row executed i-th; empty = standard order
  std::size_t centre_points = 0;       // number of trailing all-zero rows
  std::vector<std::string> notes;      // generators, alpha, asymmetric levels ... (human-readable)

  std::size_t runs() const { return static_cast<std::size_t>(coded.rows()); }
  std::size_t factors() const { return static_cast<std::size_t>(coded.cols()); }
  Eigen::MatrixXd actual() const;              // standard order, actual units
  Eigen::MatrixXd coded_in_run_order() const;  // rows permuted by run_order (identity if empty)
  std::vector<std::string> factor_names() const;
};

}  // namespace ricecal::doe
