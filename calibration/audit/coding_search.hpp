#pragma once
// Which factor coding reproduces a printed actual-unit equation? The actual-unit
// coefficients follow from the coded fit by exact expansion (doe::to_actual_units) once
// a centre c and half-range h are fixed per factor; a printed equation made with another
// coding (other levels, a different centre) matches a different (c, h). Candidates per
// factor are built from level values — the file's own low/centre/high and values from
// neighbouring files (same factor name and unit: their levels and path steps): every
// pair (a, b) gives c = (a+b)/2, h = (b−a)/2, and every (v, w) gives c = v, h = |w−v|.
// The search is exhaustive when the candidate product is small, otherwise coordinate
// ascent from the file's own coding; the score is the number of printed terms
// reproduced to printed precision (ties: smaller total |log ratio|).
#include <optional>
#include <string>
#include <vector>

#include "calibration/analysis/printed_value.hpp"
#include "doe/coding.hpp"
#include "doe/equation.hpp"

namespace ricecal::calibration {

struct LevelValue {
  double value = 0.0;
  std::string origin;  // "own low", "07_pb_threshing.json path step 2"
};

struct CodingCandidate {
  double centre = 0.0;
  double half_range = 1.0;
  std::string centre_origin;  // where the centre comes from
  std::string half_origin;    // where the half-range comes from
};

struct CodingSearch {
  std::vector<CodingCandidate> best;  // per factor
  std::vector<bool> changed;          // per factor: best differs from the file's coding
  std::size_t own_matches = 0;        // printed terms reproduced by the file's coding
  std::size_t best_matches = 0;       // by the best coding
  std::vector<bool> matched;          // per printed term, under the best coding
  std::vector<double> best_values;    // per printed term, computed under the best coding (NaN if absent)
  std::size_t evaluated = 0;          // codings tried
  std::vector<std::string> implied;   // half-ranges implied by single printed terms
  // Centres implied by the printed linear terms given the best half-ranges (second-order
  // models): a_i = b_i/h_i − 2 b_ii c_i/h_i² − Σ_j b_ij c_j/(h_i h_j) is linear in c.
  std::vector<double> implied_centres;  // empty when not determined
  std::size_t implied_matches = 0;      // printed terms reproduced with those centres
  double implied_intercept = 0.0;       // the intercept they give
};

// Candidate (c, h) per factor from level values; the file's own coding comes first.
std::vector<CodingCandidate> coding_candidates(const doe::Coding& own, const std::vector<LevelValue>& values);

CodingSearch search_coding(const doe::Polynomial& coded, const std::vector<doe::Coding>& own,
                           const std::vector<std::pair<std::optional<doe::Term>, PrintedValue>>& printed,
                           const std::vector<std::vector<LevelValue>>& values,
                           const std::vector<std::string>& factor_names);

}  // namespace ricecal::calibration
