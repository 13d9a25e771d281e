#include "doe/coding.hpp"

#include <cmath>

#include "doe/error.hpp"
#include "doe/report.hpp"

namespace ricecal::doe {

namespace {
void check_finite(const std::string& name, const char* what, double v) {
  if (!std::isfinite(v)) {
    throw Error("doe.coding.102", "factor " + name + "/" + what,
                "level is not a finite number; give every level as a finite value");
  }
}
void check_order(const std::string& name, double low, double high) {
  if (!(low < high))
    throw Error("doe.coding.101", "factor " + name + "/high",
                "high " + shortest_text(high) + " must be greater than low " + shortest_text(low));
  // The half-range (high - low) / 2 must be finite too: -1e308..1e308 overflows it.
  if (!std::isfinite(high - low))
    throw Error("doe.coding.103", "factor " + name + "/high",
                "the range " + shortest_text(low) + " .. " + shortest_text(high) +
                    " is wider than a double holds (high - low overflows); rescale the factor (other units)");
}
}  // namespace

std::string Coding::asymmetry_note() const {
  if (!stated_centre) return "";
  // Levels without the round-off of centre ± half-range; the coded value to 6 digits.
  return "factor " + name + ": stated centre level " + shortest_text(*stated_centre) + " is not the midpoint " +
         rounded_text(centre) + " of low " + rounded_text(low()) + " and high " + rounded_text(high()) +
         "; coded 0 is the midpoint (coded value of the stated centre: " + format_number(to_coded(*stated_centre), 6) +
         ")";
}

Coding coding_from_range(std::string name, std::string unit, double low, double high) {
  check_finite(name, "low", low);
  check_finite(name, "high", high);
  check_order(name, low, high);
  Coding c;
  c.name = std::move(name);
  c.unit = std::move(unit);
  // 0.5 low + 0.5 high is 0.5 (low + high) bit for bit (halving a normal double is exact),
  // without its overflow for a range near the largest double (1e308 .. 1.7e308).
  c.centre = 0.5 * low + 0.5 * high;
  c.half_range = 0.5 * (high - low);
  return c;
}

Coding coding_from_levels(std::string name, std::string unit, double low, double centre, double high) {
  check_finite(name, "centre", centre);
  Coding c = coding_from_range(std::move(name), std::move(unit), low, high);
  if (std::abs(centre - c.centre) > 1e-9 * (high - low)) c.stated_centre = centre;
  return c;
}

std::string factor_letter(std::size_t i) {
  static const std::string letters = "ABCDEFGHJKLMNOPQRSTUVWXYZ";  // DX skips I
  std::string s(1, letters[i % letters.size()]);
  for (std::size_t round = i / letters.size(); round > 0; --round) s += '\'';
  return s;
}

std::vector<Coding> default_coding(std::size_t k) {
  std::vector<Coding> out(k);
  for (std::size_t i = 0; i < k; ++i) out[i].name = factor_letter(i);
  return out;
}

namespace {
void check_columns(const Eigen::MatrixXd& m, const std::vector<Coding>& coding) {
  if (static_cast<std::size_t>(m.cols()) != coding.size()) {
    throw Error("doe.design.117", "coding",
                "matrix has " + std::to_string(m.cols()) + " factor columns but " + std::to_string(coding.size()) +
                    " codings were given");
  }
}
}  // namespace

Eigen::MatrixXd to_actual(const Eigen::MatrixXd& coded, const std::vector<Coding>& coding) {
  check_columns(coded, coding);
  Eigen::MatrixXd a(coded.rows(), coded.cols());
  for (Eigen::Index j = 0; j < coded.cols(); ++j)
    for (Eigen::Index i = 0; i < coded.rows(); ++i) a(i, j) = coding[j].to_actual(coded(i, j));
  return a;
}

Eigen::MatrixXd to_coded(const Eigen::MatrixXd& actual, const std::vector<Coding>& coding) {
  check_columns(actual, coding);
  Eigen::MatrixXd c(actual.rows(), actual.cols());
  for (Eigen::Index j = 0; j < actual.cols(); ++j)
    for (Eigen::Index i = 0; i < actual.rows(); ++i) c(i, j) = coding[j].to_coded(actual(i, j));
  return c;
}

}  // namespace ricecal::doe
