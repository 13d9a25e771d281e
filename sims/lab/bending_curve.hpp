#pragma once
// What a bending run is compared with and read from: the ring-bond beam
// formula and the force-displacement curve, whose start is not quasi-static.
//
// The probe meets the sample at the loading speed, so the curve begins with an
// impact: a force spike, then a flight in which the sample bends off the
// supports (support force 0) and rings in its first mode while local damping
// brings it to rest. On the article's fast path (150 mm primary stalk, density
// x1e6) that lasts the first ~3-4 mm of the 15 mm descent. Only the part after
// it reads as the quasi-static curve a calibration can fit, so the responses
// name where it starts and give the slope over it.
#include "sims/plant/bond_classes.hpp"
#include "sims/plant/plant_options.hpp"

#include "base/atomic_file.hpp"

#include <memory>
#include <string>
#include <vector>

namespace ricecal::sims {

// Beam properties of a ring-bond stalk (rings of n spheres on radius R_c,
// pitch p, n axial bonds of disk radius R_B between neighbouring rings):
//   EI = p S_n sum_j (A_B y_j^2 + I_B),  A_B = pi R_B^2, I_B = pi R_B^4/4
//   GA = p S_t n A_B  (shear stiffness of the bond layer)
struct RingBeam {
  double EI_N_m2 = 0;
  double GA_N = 0;
  double mass_per_length_kg_m = 0;  // rings' mass / pitch
};
RingBeam ring_beam(const StalkOptions& stalk, const BondParameters& bond, double ring_mass_kg);
// Midspan stiffness of a simply supported beam under a central load:
// F/delta = 1 / (L^3/(48 EI) + L/(4 GA)).
double three_point_stiffness(const RingBeam& beam, double span_m);
// First bending period of the simply supported beam, T1 = 2 pi / omega1,
// omega1 = (pi/span)^2 sqrt(EI / (rho A)).
double first_bending_period_s(const RingBeam& beam, double span_m);

// The probe's descent (explicit mode) over `travel_m` (gap + descent): pieces of constant
// speed by probe travel from its start: a linear ramp over bending.ramp_m (10 steps from v/20 to
// 19v/20), then the loading speed v.
struct ProbePiece {
  double travel_m = 0;
  double speed_m_s = 0;
};
struct ProbeProfile {
  std::vector<ProbePiece> pieces;
  double duration_s() const;
  double time_at(double travel_m) const;  // time at which the probe has travelled travel_m
};
ProbeProfile probe_profile(double travel_m, double loading_speed_m_s, double ramp_m);

struct CurvePoint {
  double time_s = 0;
  double probe_travel_m = 0;   // probe displacement from its start
  double displacement_m = 0;   // probe travel after contact (the article's abscissa)
  double deflection_m = 0;     // midspan ring centre below the mean of the rings over the supports
  double force_N = 0;          // probe force (up = resisting)
  double support_force_N = 0;  // sum of the supports' vertical forces (down = positive)
  double kinetic_J = 0, elastic_J = 0;
};

// The curve as it is recorded: kept in `curve` and, with a path, written as CSV.
class CurveSink {
 public:
  // The CSV goes to a temporary file that commit() renames over csv_path
  // (base/atomic_file.hpp): a run that fails or is killed leaves no partial curve.
  CurveSink(std::vector<CurvePoint>& curve, const std::string& csv_path);  // throws sims.run.301 if not writable
  void keep(const CurvePoint& p);
  void commit();  // once the run has finished

 private:
  std::vector<CurvePoint>& curve_;
  std::unique_ptr<AtomicFileWriter> csv_;
};

// |F_probe + W - F_supports| / F_probe: the supports carry the probe force plus the weight at equilibrium.
double force_imbalance(const CurvePoint& p, double weight_N);
// E_kin / E_el (1 before the sample stores any elastic energy).
double kinetic_over_elastic(const CurvePoint& p);

// The quasi-static part of a loading curve: from the first point after which
// every point up to the peak has force imbalance and kinetic/elastic below
// `tolerance`, to the peak. Its slope (least squares of force over
// displacement, the curve's stiffness) is given when the part covers at least
// half of the travel to the peak: over a shorter part the first mode's
// remaining oscillation (a few % of the force) biases a fitted slope by tens
// of % (measured on the secondary stalk's fast path at 6 mm).
struct QuasiStaticWindow {
  bool found = false;               // the peak itself is settled
  std::size_t first = 0, last = 0;  // curve indices (inclusive); last = the peak
  double from_m = 0, to_m = 0;      // displacement at first and last
  int points = 0;
  bool slope_found = false;  // the part covers at least half the travel to the peak (and >= 3 points)
  double slope_N_m = 0;
};
QuasiStaticWindow quasi_static_window(const std::vector<CurvePoint>& loading, double weight_N, double tolerance);

// Least-squares slope of y over x (0 for fewer than 2 distinct x).
double least_squares_slope(const std::vector<double>& x, const std::vector<double>& y);

}  // namespace ricecal::sims
