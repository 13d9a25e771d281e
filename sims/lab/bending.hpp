#pragma once
// Three-point bending of a stalk segment (Section 2.5.1): the sample lies on
// two cylindrical supports `span` apart; a cylindrical probe descends at the
// loading speed for `descent` after contact, then retracts. Responses: the
// force-displacement curve and the peak bending resistance force.
//
// Quasi-static acceleration is explicit (RunOptions: loading speed, local
// damping, density scaling) and checked: every run reports
//   - kinetic / elastic energy at the peak (<< 1 when quasi-static),
//   - the force imbalance |F_probe + F_supports + weight| / F_probe at the peak,
//   - the loading time over the first bending period T1 = 2 pi / omega1,
//     omega1 = (pi/span)^2 sqrt(EI / (rho A)) (simply supported beam).
//
// mode "relaxed" (quasi-static equilibrium mode): the probe
// moves by descent / increments at the loading speed, stops, and the damped
// sample settles (dynamic relaxation, local damping) until
// |F_probe + W - F_supports| / F_probe and E_kin / E_el are both below
// relax_tolerance; the curve is the equilibrium points and the peak is the
// largest equilibrium force. Equilibrium does not depend on the loading speed,
// the density scale or the step, only on the path (friction at the supports),
// which stays monotonic. No retraction in this mode.
#include "sims/lab/test_options.hpp"
#include "sims/plant/bond_classes.hpp"
#include "sims/plant/material_set.hpp"
#include "sims/plant/plant_options.hpp"

#include <nlohmann/json.hpp>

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

// The probe's descent (explicit mode): pieces of constant speed by probe travel from its
// start (the gap included): a linear ramp over bending.ramp_m (10 steps from v/20 to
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
ProbeProfile probe_profile(const BendingOptions& options);

struct CurvePoint {
  double time_s = 0;
  double probe_travel_m = 0;   // probe displacement from its start
  double displacement_m = 0;   // probe travel after contact (the article's abscissa)
  double deflection_m = 0;     // midspan ring centre below the mean of the rings over the supports
  double force_N = 0;          // probe force (up = resisting)
  double support_force_N = 0;  // sum of the supports' vertical forces (down = positive)
  double kinetic_J = 0, elastic_J = 0;
};

struct BendingResult {
  std::vector<CurvePoint> curve;
  double peak_force_N = 0;
  double displacement_at_peak_m = 0;
  double kinetic_over_elastic_at_peak = 0;
  double force_imbalance_at_peak = 0;
  double loading_time_over_period = 0;
  double beam_stiffness_N_m = 0;  // three_point_stiffness of the sample (theory)
  double time_step_s = 0;
  double physical_stable_step_s = 0;  // stable step of the unscaled model
  std::string time_step_limited_by;
  std::vector<std::string> warnings;  // e.g. the article's step is unstable for this model
  int bonds = 0, bonds_broken = 0;
  std::string mode;                // "explicit" or "relaxed" (BendingOptions::mode)
  int unconverged_increments = 0;  // relaxed: increments that hit relax_max_periods
  double hold_periods = 0;         // relaxed: total hold time in first bending periods
  long steps = 0;
  double wall_seconds = 0;           // of the time stepping (core's summary)
  double cpu_seconds = 0;            // process CPU time of the whole run, set-up included
  nlohmann::json responses() const;  // peak_force_N, quasi-static indicators, ...
};

BendingResult run_bending(const BendingOptions& options, const PlantOptions& plant, const BondTable& bonds,
                          const MaterialSet& materials, const RunOptions& run);

}  // namespace ricecal::sims
