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
// The section of ring layers: the heights z_j of the bonds (sphere 0 on top,
// angle 2 pi j / n from it) and the sums the beam needs.
struct Layer {
  double area = 0, inertia = 0;  // A_B, I_B of one bond
  double sum = 0;                // n (A R_c^2 / 2 + I): M / (S_n theta), the layer's rotation per moment x S_n
  std::vector<double> lever;     // R_B - z_j: sigma_j = S_n theta lever_j (tension positive)
};
Layer layer_of(const StalkOptions& s, const BondParameters& b) {
  const double pi = std::numbers::pi;
  Layer l;
  l.area = pi * b.radius_m * b.radius_m, l.inertia = 0.25 * pi * std::pow(b.radius_m, 4);
  const double rc = 0.5 * s.ring_circle_diameter_m;
  const int n = s.spheres_per_ring;
  l.sum = n * (l.area * rc * rc / 2 + l.inertia);
  for (int j = 0; j < n; ++j) l.lever.push_back(b.radius_m - rc * std::cos(2 * pi * j / n));
  return l;
}
// The bending failure moment of a layer of equal bonds: its most stressed (lowest) bond at sigma_c.
double failure_moment(const Layer& l, double sigma_c) {
  return sigma_c * l.sum / *std::max_element(l.lever.begin(), l.lever.end());
}
// int_0^x m(xi)^2 dxi, m = min(xi, L - xi) / 2: the unit-load moment of a central load.
double moment_squared_integral(double x, double L) {
  const double h = 0.5 * L;
  return x <= h ? x * x * x / 12 : 2 * h * h * h / 12 - (L - x) * (L - x) * (L - x) / 12;
}

// The ring layers inside the span: layer k joins rings k and k+1 and spans
// the axial interval [k p, (k + 1) p] from the first ring's centre.
struct SpanLayer {
  int k = 0;
  double a = 0, b = 0;  // its part of the span, from the left support
  double m = 0;         // unit-load moment at its centre (the moment its bonds carry per newton)
};
std::vector<SpanLayer> span_layers(const BendingOptions& o, const StalkOptions& s, double& x_support) {
  const double L = o.span_m, p = s.pitch_m();
  const int rings = static_cast<int>(std::lround(o.sample_length_m / p));
  x_support = 0.5 * (o.sample_length_m - L) - 0.5 * p;
  std::vector<SpanLayer> out;
  for (int k = 0; k + 1 < rings; ++k) {
    const double a = std::max(0.0, k * p - x_support), b = std::min(L, (k + 1) * p - x_support);
    if (b <= a) continue;
    const double c = (k + 0.5) * p - x_support;
    out.push_back({k, a, b, 0.5 * std::clamp(std::min(c, L - c), 0.0, 0.5 * L)});
  }
  return out;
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
  const Layer uniform = layer_of(stalk, bond);
  double x_support = 0;
  const std::vector<SpanLayer> layers = span_layers(o, stalk, x_support);
  double m_max = 0;
  for (const auto& l : layers) m_max = std::max(m_max, l.m);
  AnalyticBendingResult r;
  r.beam_stiffness_N_m = three_point_stiffness(beam, L);
  r.bending_failure_force_N = failure_moment(uniform, bond.critical_normal_stress_pa) / m_max;
  r.shear_failure_force_N = 2 * stalk.spheres_per_ring * uniform.area * bond.critical_shear_stress_pa;
  r.failure_position_m = 0.5 * L;
  // bond_plasticity's bond hook sets the DEM's yield law; here it acts below, not on the section.
  r.variable_section = effects.has_ring_hook();
  for (const auto& v : effects.active)
    if (v.effect->bond && std::string(v.effect->name) != "bond_plasticity") r.variable_section = true;
  const int n = stalk.spheres_per_ring;
  if (r.variable_section) {
    // Layer by layer: the uniform closed form + the integral of the difference (exact for a
    // section constant over each layer); the first bond to fail is the one with the
    // smallest sigma_c / (m lever / sum).
    double extra = 0, bend = std::numeric_limits<double>::infinity(), shear = bend;
    for (const auto& sl : layers) {
      const double axial = (sl.k + 0.5) * stalk.pitch_m();
      StalkOptions s = stalk;
      const RingScale scale = effects.ring(axial, 0.5 * (o.sample_length_m - stalk.pitch_m()));
      s.ring_circle_diameter_m *= scale.circle;
      s.sphere_diameter_m *= scale.sphere;
      BondParameters b0 = bond;  // the layer's stiffness: its first bond's (stiffness hooks act per layer)
      effects.bond(BondSite{cls, axial, static_cast<std::uint64_t>(sl.k) * n}, seed, b0);
      const RingBeam local = ring_beam(s, b0, 0.0);
      const double m2 = moment_squared_integral(sl.b, L) - moment_squared_integral(sl.a, L);
      extra += m2 * (1 / local.EI_N_m2 - 1 / beam.EI_N_m2) + 0.25 * (sl.b - sl.a) * (1 / local.GA_N - 1 / beam.GA_N);
      const Layer geometry = layer_of(s, b0);
      for (int j = 0; j < n; ++j) {
        BondParameters bj = bond;
        effects.bond(BondSite{cls, axial, static_cast<std::uint64_t>(sl.k) * n + j}, seed, bj);
        if (geometry.lever[j] > 0 && sl.m > 0) {
          const double f = bj.critical_normal_stress_pa * geometry.sum / (geometry.lever[j] * sl.m);
          if (f < bend) bend = f, r.failure_position_m = 0.5 * (sl.a + sl.b);
        }
        shear = std::min(shear, 2 * n * geometry.area * bj.critical_shear_stress_pa);
      }
    }
    r.beam_stiffness_N_m = 1 / (1 / r.beam_stiffness_N_m + extra);
    r.bending_failure_force_N = bend;
    r.shear_failure_force_N = shear;
  }
  const double K = r.beam_stiffness_N_m, at_descent = K * o.descent_m;
  double loaded = at_descent;  // the force at full descent, plastic layers included
  double F_y = std::numeric_limits<double>::infinity(), plastic_compliance = 1 / K;
  if (const EffectValues* plastic = effects.find("bond_plasticity")) {
    const double f_y = (*plastic)["yield_fraction"], h = (*plastic)["hardening_ratio"];
    F_y = f_y * r.bending_failure_force_N;
    if (at_descent > F_y) {
      // The layers at the largest moment yield together (a plastic hinge under the probe).
      double hinge = 0;
      for (const auto& l : layers)
        if (l.m >= m_max * (1 - 1e-12)) hinge += l.m * l.m;
      const double k_layer = bond.normal_stiffness_pa_per_m * uniform.sum;
      plastic_compliance = 1 / K + hinge * (1 / h - 1) / k_layer;
      loaded = F_y + (o.descent_m - F_y / K) / plastic_compliance;
    }
  }
  r.peak_force_N = std::min({loaded, r.bending_failure_force_N, r.shear_failure_force_N});
  r.limited_by = r.peak_force_N == loaded                      ? "descent"
                 : r.peak_force_N == r.bending_failure_force_N ? "bond_bending"
                                                               : "bond_shear";
  r.displacement_at_peak_m = r.limited_by == "descent" ? o.descent_m
                             : r.peak_force_N > F_y    ? F_y / K + (r.peak_force_N - F_y) * plastic_compliance
                                                       : r.peak_force_N / K;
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
