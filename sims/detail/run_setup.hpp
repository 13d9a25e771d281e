#pragma once
// Shared run set-up of the virtual tests: core options from RunOptions, and
// the check of the article's printed time step against the stable one.
#include "../test_options.hpp"

#include <core/simulation.hpp>

#include <cmath>
#include <cstdio>
#include <string>
#include <vector>

namespace ricecal::sims::detail {

inline core::SimulationOptions core_options(const RunOptions& run, double gravity = 9.81) {
  core::SimulationOptions o;
  o.gravity = core::Vec3(0, 0, -gravity / run.density_scale);  // weights stay physical under density scaling
  o.time_step_s = run.time_step_s;
  o.auto_step_fraction = run.time_step_fraction;
  o.damping = run.damping;
  o.rolling_model = run.rolling_model;
  o.local_damping = run.local_damping;
  o.threads = run.threads;
  return o;
}

// The stable step of the physical (unscaled) model: every limit scales with sqrt(mass).
inline double physical_stable_step(const core::Simulation& sim, double density_scale) {
  return sim.time_step_estimate().stable_s / std::sqrt(density_scale);
}

// A warning when the article's step exceeds the stable step of the model it describes.
inline void check_article_step(std::vector<std::string>& warnings, double article_dt, const core::Simulation& sim, double density_scale) {
  const double stable = physical_stable_step(sim, density_scale);
  if (article_dt > stable) {
    char buf[400];
    std::snprintf(buf, sizeof buf,
                  "the article's time step %.3g s exceeds this model's stable step %.3g s (limited by %s) by %.0fx and would be unstable; "
                  "running at %.3g s%s",
                  article_dt, stable, sim.time_step_estimate().limited_by.c_str(), article_dt / stable, sim.time_step(),
                  density_scale != 1 ? " (with density scaling)" : "");
    warnings.emplace_back(buf);
  }
}

}  // namespace ricecal::sims::detail
