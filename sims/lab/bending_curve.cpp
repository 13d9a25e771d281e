#include "sims/lab/bending_curve.hpp"

#include "sims/error.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ricecal::sims {

RingBeam ring_beam(const StalkOptions& s, const BondParameters& b, double ring_mass) {
  const double pi = std::numbers::pi;
  const double A = pi * b.radius_m * b.radius_m, I = 0.25 * pi * std::pow(b.radius_m, 4);
  const double rc = 0.5 * s.ring_circle_diameter_m;
  const int n = s.spheres_per_ring;
  // sum_j y_j^2 = n rc^2 / 2 for n >= 3 spheres evenly on the circle.
  RingBeam r;
  r.EI_N_m2 = s.pitch_m() * b.normal_stiffness_pa_per_m * (A * n * rc * rc / 2 + n * I);
  r.GA_N = s.pitch_m() * b.shear_stiffness_pa_per_m * n * A;
  r.mass_per_length_kg_m = ring_mass / s.pitch_m();
  return r;
}

double three_point_stiffness(const RingBeam& beam, double span) {
  return 1.0 / (std::pow(span, 3) / (48 * beam.EI_N_m2) + span / (4 * beam.GA_N));
}

double first_bending_period_s(const RingBeam& beam, double span) {
  const double pi = std::numbers::pi;
  const double omega1 = std::pow(pi / span, 2) * std::sqrt(beam.EI_N_m2 / beam.mass_per_length_kg_m);
  return 2 * pi / omega1;
}

double ProbeProfile::duration_s() const {
  double t = 0;
  for (const auto& p : pieces) t += p.travel_m / p.speed_m_s;
  return t;
}

double ProbeProfile::time_at(double travel) const {
  double t = 0, x = 0;
  for (const auto& p : pieces) {
    const double d = std::min(p.travel_m, std::max(0.0, travel - x));
    t += d / p.speed_m_s;
    x += p.travel_m;
  }
  return t;
}

ProbeProfile probe_profile(double total, double v, double ramp_m) {
  // A linear ramp in kRampPieces steps softens the start: the probe's impact excites the
  // first bending mode, which local damping hardly damps while the sample moves one way
  // (sgn(v) does not change), and the peak then rides on that oscillation.
  constexpr int kRampPieces = 10;
  ProbeProfile p;
  const double ramp = std::min(ramp_m, total);
  if (ramp > 0)
    for (int k = 0; k < kRampPieces; ++k) p.pieces.push_back({ramp / kRampPieces, v * (k + 0.5) / kRampPieces});
  if (total > ramp) p.pieces.push_back({total - ramp, v});
  return p;
}

CurveSink::CurveSink(std::vector<CurvePoint>& curve, const std::string& csv_path) : curve_(curve) {
  if (csv_path.empty()) return;
  try {
    csv_ = std::make_unique<AtomicFileWriter>(csv_path, "sims.run.301");
  } catch (const ricecal::Error& e) {
    throw Error("sims.run.301", "/run/csv_path", "cannot write '" + csv_path + "': " + e.message());
  }
  csv_->stream() << "time_s,probe_travel_m,displacement_m,deflection_m,force_N,support_force_N,kinetic_J,elastic_J\n";
}

void CurveSink::commit() {
  if (csv_) csv_->commit();
}

void CurveSink::keep(const CurvePoint& p) {
  curve_.push_back(p);
  if (!csv_) return;
  // A CSV cell is a number: a point that is not one (a run gone unstable between the
  // engine's checks) ends the run here, and the temporary file goes with the writer.
  for (const double v : {p.time_s, p.probe_travel_m, p.displacement_m, p.deflection_m, p.force_N, p.support_force_N,
                         p.kinetic_J, p.elastic_J})
    if (!std::isfinite(v))
      throw Error("sims.output.402", "/run/csv_path",
                  "the curve point at t = " + std::to_string(p.time_s) + " s is not finite (the run went unstable: " +
                      "reduce run.time_step_s or check the stiffness and speeds); the CSV is not written");
  csv_->stream() << p.time_s << ',' << p.probe_travel_m << ',' << p.displacement_m << ',' << p.deflection_m << ','
                 << p.force_N << ',' << p.support_force_N << ',' << p.kinetic_J << ',' << p.elastic_J << '\n';
}

double force_imbalance(const CurvePoint& p, double weight) {
  return std::abs(p.force_N + weight - p.support_force_N) / std::max(p.force_N, 1e-12);
}

double kinetic_over_elastic(const CurvePoint& p) { return p.elastic_J > 0 ? p.kinetic_J / p.elastic_J : 1.0; }

double least_squares_slope(const std::vector<double>& x, const std::vector<double>& y) {
  const double n = static_cast<double>(x.size());
  double sx = 0, sy = 0, sxx = 0, sxy = 0;
  for (std::size_t i = 0; i < x.size(); ++i) sx += x[i], sy += y[i], sxx += x[i] * x[i], sxy += x[i] * y[i];
  const double d = n * sxx - sx * sx;
  return x.size() >= 2 && d > 0 ? (n * sxy - sx * sy) / d : 0.0;
}

QuasiStaticWindow quasi_static_window(const std::vector<CurvePoint>& c, double weight, double tolerance) {
  QuasiStaticWindow w;
  if (c.empty()) return w;
  const auto peak = std::max_element(c.begin(), c.end(),
                                     [](const CurvePoint& a, const CurvePoint& b) { return a.force_N < b.force_N; });
  const std::size_t last = static_cast<std::size_t>(peak - c.begin());
  auto settled = [&](const CurvePoint& p) {
    return p.force_N > 0 && force_imbalance(p, weight) < tolerance && kinetic_over_elastic(p) < tolerance;
  };
  if (!settled(c[last])) return w;
  std::size_t first = last;
  while (first > 0 && settled(c[first - 1])) --first;
  w.found = true;
  w.first = first, w.last = last;
  w.from_m = c[first].displacement_m, w.to_m = c[last].displacement_m;
  w.points = static_cast<int>(last - first + 1);
  if (w.points < 3 || w.from_m > 0.5 * w.to_m) return w;
  std::vector<double> x, y;
  for (std::size_t i = first; i <= last; ++i) x.push_back(c[i].displacement_m), y.push_back(c[i].force_N);
  w.slope_N_m = least_squares_slope(x, y);
  w.slope_found = true;
  return w;
}

}  // namespace ricecal::sims
