#pragma once
// Levenberg–Marquardt trial points that the simulator refuses (doe/levenberg_marquardt.hpp:
// an empty residual vector is a refused θ). Shared by the fits that run simulations: the
// least_squares stage and the fits to measured conditions (compare, diagnose).
#include <Eigen/Dense>

#include <exception>
#include <string>
#include <utility>
#include <vector>

#include "calibration/error.hpp"
#include "doe/error.hpp"

namespace ricecal::calibration::detail {

// A trial point of a step (a batch of one) whose simulation fails with the error `refusal_id`
// (an effect parameter that pushes a friction beyond its physical range, say) is answered with
// no residuals: the fit counts it as a failed step and tries a shorter one. The start and the
// difference points must run; a refused start rethrows the simulator's own error.
class RefusedTrials {
 public:
  explicit RefusedTrials(std::string refusal_id) : id_(std::move(refusal_id)) {}

  // The residuals `batch()` computes for `points` parameter vectors, or one empty vector when
  // the batch is a single point the simulator refuses.
  template <class Batch>
  std::vector<Eigen::VectorXd> evaluate(std::size_t points, Batch&& batch) {
    try {
      return batch();
    } catch (const Error& e) {
      if (points != 1 || e.id() != id_) throw;
      words_ = e.what();
      last_ = std::current_exception();
      return std::vector<Eigen::VectorXd>(1);
    }
  }

  // For the fit's error: a refused start (doe.lsq.407) is the simulator's error, rethrown.
  void rethrow_refused_start(const doe::Error& e) const {
    if (e.id() == "doe.lsq.407" && last_) std::rethrow_exception(last_);
  }

  // " (LABEL: the last refusal)", or "" when nothing was refused.
  std::string note(const std::string& label) const { return words_.empty() ? "" : " (" + label + ": " + words_ + ")"; }

 private:
  std::string id_, words_;
  std::exception_ptr last_;
};

}  // namespace ricecal::calibration::detail
