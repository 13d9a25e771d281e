#include "sims/lab/bending_analytic.hpp"

#include "sims/lab/bending_curve.hpp"
#include "sims/lab/lab_settings.hpp"
#include "sims/plant/stalk_names.hpp"

#include <algorithm>
#include <cmath>
#include <limits>
#include <numbers>

namespace ricecal::sims {
namespace {
// Cells of the span integral when the section varies (midpoint rule; the
// ring pitch is 0.4 mm, so a 130 mm span has ~325 ring layers and each cell
// is a few times finer than a layer).
constexpr int kCells = 2000;

// The strength side of one ring layer: its bending failure moment and shear failure force.
struct LayerStrength {
  double moment_N_m = 0;
  double shear_N = 0;
};
LayerStrength layer_strength(const StalkOptions& s, const BondParameters& b) {
  const double pi = std::numbers::pi;
  const double A = pi * b.radius_m * b.radius_m, I = 0.25 * pi * std::pow(b.radius_m, 4);
  const double rc = 0.5 * s.ring_circle_diameter_m;
  const int n = s.spheres_per_ring;
  double y_t = 0;  // tension side: below the axis (sphere 0 on top, angle 2 pi j / n from it)
  for (int j = 0; j < n; ++j) y_t = std::max(y_t, -rc * std::cos(2 * pi * j / n));
  return {b.critical_normal_stress_pa * n * (A * rc * rc / 2 + I) / (y_t + b.radius_m),
          n * A * b.critical_shear_stress_pa};
}

// The section at axial position `axial_m` from the sample's first ring: ring and bond hooks of the effects.
void local_section(const ActiveEffects& effects, const StalkOptions& s0, const BondParameters& b0, BondClass cls,
                   double axial_m, double length_m, std::uint64_t seed, StalkOptions& s, BondParameters& b) {
  s = s0, b = b0;
  const RingScale r = effects.ring(axial_m, length_m);
  s.ring_circle_diameter_m *= r.circle;
  s.sphere_diameter_m *= r.sphere;
  effects.bond(BondSite{cls, axial_m, 0}, seed, b);
}
}  // namespace

nlohmann::json AnalyticBendingResult::responses() const {
  return {{"peak_force_N", peak_force_N},
          {"beam_stiffness_N_m", beam_stiffness_N_m},
          {"slope_N_m", beam_stiffness_N_m},
          {"displacement_at_peak_m", displacement_at_peak_m},
          {"bending_failure_force_N", bending_failure_force_N},
          {"shear_failure_force_N", shear_failure_force_N},
          {"failure_position_m", failure_position_m},
          {"limited_by", limited_by},
          {"variable_section", variable_section}};
}

AnalyticBendingResult run_bending_analytic(const BendingOptions& o, const PlantOptions& plant, const BondTable& bonds,
                                           const ActiveEffects& effects, std::uint64_t seed) {
  throw_if_any(o.validate(plant));
  const StalkOptions& stalk = plant.stalk(o.stalk);
  const BondClass cls = detail::stalk_bond_class(o.stalk);
  const BondParameters& bond = bonds[cls];
  const double L = o.span_m;
  const RingBeam beam = ring_beam(stalk, bond, 0.0);
  const LayerStrength strength = layer_strength(stalk, bond);
  AnalyticBendingResult r;
  r.beam_stiffness_N_m = three_point_stiffness(beam, L);
  r.bending_failure_force_N = 4 * strength.moment_N_m / L;
  r.shear_failure_force_N = 2 * strength.shear_N;
  r.failure_position_m = 0.5 * L;
  r.variable_section = effects.has_bond_hook() || effects.has_ring_hook();
  if (r.variable_section) {
    // Uniform closed form + the integral of the section's difference from uniform.
    const double x_support = 0.5 * (o.sample_length_m - L) - 0.5 * stalk.pitch_m();  // from the first ring's centre
    double extra = 0, bend = std::numeric_limits<double>::infinity(), shear = bend;
    StalkOptions s;
    BondParameters b;
    auto visit = [&](double x) {  // x from the left support
      local_section(effects, stalk, bond, cls, x_support + x, o.sample_length_m, seed, s, b);
      const LayerStrength st = layer_strength(s, b);
      const double m = 0.5 * std::min(x, L - x);
      if (m > 0 && st.moment_N_m / m < bend) bend = st.moment_N_m / m, r.failure_position_m = x;
      shear = std::min(shear, 2 * st.shear_N);
      return ring_beam(s, b, 0.0);
    };
    const double h = L / kCells;
    for (int k = 0; k < kCells; ++k) {
      const double x = (k + 0.5) * h, m = 0.5 * std::min(x, L - x);
      const RingBeam local = visit(x);
      extra += h * (m * m * (1 / local.EI_N_m2 - 1 / beam.EI_N_m2) + 0.25 * (1 / local.GA_N - 1 / beam.GA_N));
    }
    visit(0.5 * L);  // the midspan itself, where the uniform beam fails
    r.beam_stiffness_N_m = 1 / (1 / r.beam_stiffness_N_m + extra);
    r.bending_failure_force_N = bend;
    r.shear_failure_force_N = shear;
  }
  const double at_descent = r.beam_stiffness_N_m * o.descent_m;
  r.peak_force_N = std::min({at_descent, r.bending_failure_force_N, r.shear_failure_force_N});
  r.limited_by = r.peak_force_N == at_descent                  ? "descent"
                 : r.peak_force_N == r.bending_failure_force_N ? "bond_bending"
                                                               : "bond_shear";
  r.displacement_at_peak_m = r.peak_force_N / r.beam_stiffness_N_m;
  return r;
}

nlohmann::json bending_analytic_defaults() {
  nlohmann::json d = lab_defaults("bending-analytic");
  d["bending"] = to_json(BendingOptions::article());
  return d;
}

nlohmann::json run_bending_analytic_settings(const nlohmann::json& s, const ProgressObserver&) {
  const LabSettings c = read_lab_settings(s, "bending-analytic", "bending");
  const BendingOptions o =
      s.contains("bending") ? bending_options_from_json(s["bending"], "/bending") : BendingOptions::article();
  throw_if_any(c.run.validate());
  const AnalyticBendingResult r =
      run_bending_analytic(o, c.plant, c.bonds, c.effects, static_cast<std::uint64_t>(c.run.seed));
  return lab_result("bending-analytic", r.responses(), c, {});
}

}  // namespace ricecal::sims
