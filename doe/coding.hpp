#pragma once
// Coding of one factor: actual = centre + half_range · coded (Design-Expert's
// coding, coded = 2·(actual − mean(low,high))/(high − low); doe_anchors §1.7).
#include <Eigen/Dense>
#include <optional>
#include <string>
#include <vector>

namespace ricecal::doe {

struct Coding {
  std::string name = "A";               // factor name used in labels with names ("x1*x2")
  std::string unit;                     // free text, e.g. "N/m3"; never interpreted
  double centre = 0.0;                  // actual value at coded 0 (midpoint of low and high)
  double half_range = 1.0;              // actual value change per coded unit, (high − low)/2
  std::optional<double> stated_centre;  // centre level as given, when it is not the midpoint

  double low() const { return centre - half_range; }
  double high() const { return centre + half_range; }
  double to_actual(double coded) const { return centre + half_range * coded; }
  double to_coded(double actual) const { return (actual - centre) / half_range; }
  bool asymmetric() const { return stated_centre.has_value(); }
  // "" when symmetric; otherwise a sentence naming the stated and used centre.
  std::string asymmetry_note() const;
};

// Coding from a low/high range. Throws doe.coding.101 (low >= high), .102 (NaN/Inf).
Coding coding_from_range(std::string name, std::string unit, double low, double high);

// Coding from three levels. Coded 0 is the midpoint of low/high (as in Design-Expert);
// when `centre` differs from it by more than 1e-9 of the range, stated_centre records
// the given value so that callers can report the asymmetry.
Coding coding_from_levels(std::string name, std::string unit, double low, double centre, double high);

// k factors named by Design-Expert letters (A, B, ..., H, J, ... — DX skips I), centre 0, half 1.
std::vector<Coding> default_coding(std::size_t k);

// Design-Expert factor letter for column i (0-based): A..H, J..Z, then A', B', ...
std::string factor_letter(std::size_t i);

// Row-wise conversion of a runs × factors matrix. Throws doe.design.117 on a column mismatch.
Eigen::MatrixXd to_actual(const Eigen::MatrixXd& coded, const std::vector<Coding>& coding);
Eigen::MatrixXd to_coded(const Eigen::MatrixXd& actual, const std::vector<Coding>& coding);

}  // namespace ricecal::doe
