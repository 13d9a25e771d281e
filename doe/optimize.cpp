#include "doe/optimize.hpp"

#include <algorithm>
#include <cmath>
#include <nlopt.hpp>

#include "doe/error.hpp"
#include "doe/run_order.hpp"

namespace ricecal::doe {

std::vector<std::string> OptimizeOptions::validate() const {
  std::vector<std::string> m;
  if (region == Region::spherical && !(radius > 0.0 && std::isfinite(radius))) m.push_back("radius must be > 0");
  if (max_evaluations < 10) m.push_back("max_evaluations must be >= 10");
  if (!(xtol > 0.0)) m.push_back("xtol must be > 0");
  if (!(duplicate_distance >= 0.0)) m.push_back("duplicate_distance must be >= 0");
  if (max_solutions < 1) m.push_back("max_solutions must be >= 1");
  if (!(confidence > 0.0 && confidence <= 0.999999)) m.push_back("confidence must be in (0, 0.999999]");
  return m;
}

namespace {

using Objective = std::function<double(const Eigen::VectorXd&)>;

struct Closure {
  const Objective* f;
  const OptimizeOptions* options;
};

// Penalised objective: outside a spherical region the value falls below any desirability.
double evaluate(const Objective& f, const OptimizeOptions& o, const Eigen::VectorXd& x) {
  if (o.region == Region::spherical) {
    const double r = x.norm();
    if (r > o.radius) return -1.0 - (r - o.radius);
  }
  const double v = f(x);
  return std::isfinite(v) ? v : -1e10;
}

double nlopt_objective(const std::vector<double>& x, std::vector<double>& /*grad*/, void* data) {
  const auto* c = static_cast<const Closure*>(data);
  const Eigen::VectorXd v = Eigen::Map<const Eigen::VectorXd>(x.data(), static_cast<Eigen::Index>(x.size()));
  return evaluate(*c->f, *c->options, v);
}

LocalOptimum local_search(const Objective& f, std::size_t dims, Eigen::VectorXd start, const OptimizeOptions& o) {
  const double bound = o.radius;
  for (Eigen::Index i = 0; i < start.size(); ++i) start(i) = std::clamp(start(i), -bound, bound);
  if (o.region == Region::spherical && start.norm() > o.radius) start *= o.radius / start.norm();
  nlopt::opt opt(nlopt::LN_NELDERMEAD, static_cast<unsigned>(dims));
  opt.set_lower_bounds(std::vector<double>(dims, -bound));
  opt.set_upper_bounds(std::vector<double>(dims, bound));
  Closure c{&f, &o};
  opt.set_max_objective(nlopt_objective, &c);
  opt.set_xtol_abs(o.xtol);
  opt.set_ftol_abs(1e-14);
  opt.set_maxeval(static_cast<int>(o.max_evaluations));
  opt.set_initial_step(0.25 * bound);
  std::vector<double> x(start.data(), start.data() + start.size());
  double value = evaluate(f, o, start);
  try {
    opt.optimize(x, value);
  } catch (const std::exception&) {
    // roundoff-limited or forced stop: x holds the best point found so far
  }
  LocalOptimum r;
  r.x = Eigen::Map<Eigen::VectorXd>(x.data(), static_cast<Eigen::Index>(dims));
  r.value = evaluate(f, o, r.x);
  return r;
}

std::vector<LocalOptimum> distinct(std::vector<LocalOptimum> all, const OptimizeOptions& o) {
  std::stable_sort(all.begin(), all.end(), [](const auto& a, const auto& b) { return a.value > b.value; });
  std::vector<LocalOptimum> out;
  for (auto& r : all) {
    bool dup = false;
    for (const auto& k : out) dup = dup || (k.x - r.x).norm() <= o.duplicate_distance;
    if (!dup) out.push_back(std::move(r));
  }
  return out;
}

// Soft score of one goal, unbounded below: gives the search a slope on D's zero plateaus.
double soft(const ResponseGoal& g, double y) {
  const double span = g.upper - g.lower;
  switch (g.goal) {
    case Goal::maximize: return std::min(1.0, (y - g.lower) / span);
    case Goal::minimize: return std::min(1.0, (g.upper - y) / span);
    case Goal::target: return 1.0 - std::abs(y - g.target) / span;
    case Goal::in_range: return y < g.lower ? (y - g.lower) / span : (y > g.upper ? (g.upper - y) / span : 0.0);
    case Goal::none: return 0.0;
  }
  return 0.0;
}

}  // namespace

std::vector<LocalOptimum> multistart_maximize(const Objective& f, std::size_t dims,
                                              const std::vector<Eigen::VectorXd>& starts,
                                              const OptimizeOptions& options) {
  if (auto m = options.validate(); !m.empty()) throw Error("doe.optimize.302", "options", m.front());
  if (dims < 1) throw Error("doe.optimize.302", "dimensions", "need at least one factor");
  std::vector<LocalOptimum> all;
  for (const auto& s : starts) {
    if (static_cast<std::size_t>(s.size()) != dims)
      throw Error("doe.optimize.302", "starts",
                  "start point has " + std::to_string(s.size()) + " coordinates, expected " + std::to_string(dims));
    all.push_back(local_search(f, dims, s, options));
  }
  std::mt19937_64 engine(options.seed);
  const double bound = options.radius;
  for (std::size_t r = 0; r < options.random_starts; ++r) {
    Eigen::VectorXd s(static_cast<Eigen::Index>(dims));
    do {
      for (Eigen::Index i = 0; i < s.size(); ++i) s(i) = bound * (2.0 * unit_random(engine) - 1.0);
    } while (options.region == Region::spherical && s.norm() > options.radius);
    all.push_back(local_search(f, dims, s, options));
  }
  return distinct(std::move(all), options);
}

std::vector<Solution> optimize(const std::vector<Fit>& fits, const std::vector<ResponseGoal>& goals,
                               const OptimizeOptions& options) {
  if (fits.empty()) throw Error("doe.optimize.302", "fits", "no fitted responses to optimise");
  if (fits.size() != goals.size())
    throw Error("doe.optimize.302", "goals",
                std::to_string(goals.size()) + " goals for " + std::to_string(fits.size()) + " responses");
  const std::size_t k = fits.front().model.factors;
  for (std::size_t i = 0; i < fits.size(); ++i) {
    if (fits[i].model.factors != k)
      throw Error("doe.optimize.302", "fits/" + std::to_string(i), "response fits use different numbers of factors");
    if (auto m = goals[i].validate(); !m.empty())
      throw Error("doe.optimize.301", "goals/" + std::to_string(i), m.front());
  }
  auto predictions = [&](const Eigen::VectorXd& x) {
    std::vector<double> y;
    for (const auto& f : fits) y.push_back(f.predict(x));
    return y;
  };
  const Objective with_tail = [&](const Eigen::VectorXd& x) {
    const auto y = predictions(x);
    double tail = 0.0;
    for (std::size_t i = 0; i < goals.size(); ++i) tail += soft(goals[i], y[i]);
    return overall_desirability(goals, y) + 1e-3 * tail / static_cast<double>(goals.size());
  };
  const Objective pure = [&](const Eigen::VectorXd& x) { return overall_desirability(goals, predictions(x)); };

  std::vector<Eigen::VectorXd> starts;
  for (Eigen::Index i = 0; i < fits.front().coded.rows(); ++i) starts.push_back(fits.front().coded.row(i).transpose());
  const auto rough = multistart_maximize(with_tail, k, starts, options);
  // Polish each distinct optimum on D alone (the tail vanishes), then rank on D.
  std::vector<LocalOptimum> polished;
  OptimizeOptions single = options;
  single.random_starts = 0;
  for (const auto& r : rough) {
    auto p = multistart_maximize(pure, k, {r.x}, single);
    if (p.front().value < pure(r.x)) p.front() = {r.x, pure(r.x)};
    polished.push_back(p.front());
  }
  std::vector<LocalOptimum> best;
  for (auto& r : polished) best.push_back(r);
  std::stable_sort(best.begin(), best.end(), [](const auto& a, const auto& b) { return a.value > b.value; });
  std::vector<Solution> out;
  for (const auto& r : best) {
    bool dup = false;
    for (const auto& s : out) dup = dup || (s.coded - r.x).norm() <= options.duplicate_distance;
    if (dup) continue;
    Solution s;
    s.coded = r.x;
    s.actual.resize(r.x.size());
    for (Eigen::Index j = 0; j < r.x.size(); ++j)
      s.actual(j) = fits.front().coding[static_cast<std::size_t>(j)].to_actual(r.x(j));
    std::vector<double> y;
    for (const auto& f : fits) {
      s.responses.push_back(f.predict_interval(r.x, options.confidence));
      y.push_back(s.responses.back().mean);
    }
    for (std::size_t i = 0; i < goals.size(); ++i) s.d.push_back(desirability(goals[i], y[i]));
    s.desirability = overall_desirability(goals, y);
    out.push_back(std::move(s));
    if (out.size() >= options.max_solutions) break;
  }
  return out;
}

}  // namespace ricecal::doe
