#pragma once
// Hand formulas of a junction test of several bonds (the structure-structure
// junctions, junction_cut.hpp): the held piece still, the moved piece
// translated by d along the unit direction u (tensile: the junction axis;
// shear: across it), both rigid and without rotation, so every bond sees the
// same relative displacement d u and no relative rotation (no bending or
// twisting moment). Per bond k (unit axis n_k from held to moved sphere at
// the start, centres L_k apart, c = u . n_k, s = sqrt(1 - c^2); Potyondy &
// Cundall 2004, core/models/parallel_bond.hpp, whose normal force grows with
// the bond's length and whose shear force grows with the transverse motion
// and turns with the bond):
//   the bond at travel d       r = L n_k + d u,  |r| = sqrt(L^2 + 2 L c d + d^2)
//   normal force               F_n = S_n A (|r| - L)                  (tension positive)
//   shear force                F_t = S_t A L s [asinh((d + L c)/(L s)) - asinh(c/s)]
//                              (the transverse speed d' L s / |r| integrated; ~ S_t A s d)
//   force against the motion   F_u = (F_n (L c + d) + F_t L s) / |r|
//   breaks at the first d with F_n / A >= sigma_c or F_t / A >= tau_c
// and the junction's force is the sum over the bonds still intact; bonds
// break in the order of their travels (the fibre bundle under displacement
// control); the peak is the largest sum, just before a bond breaks or, when
// the bonds turn far, where the sum falls again before any breaks. At small
// travel F_u ~ A (S_n c^2 + S_t s^2) d: bonds along u give k = sum S_n A and,
// breaking together, F = sum sigma_c A. The stiffness is the hand curve's
// least-squares slope in the run's elastic window (the same fractions of the
// peak), so both see the same part of the curve.
// Assumed: rigid pieces that do not turn, linear elastic-brittle bonds (no
// yield), no contact between the pieces (their spheres start apart or
// bonded), quasi-static loading (the pieces are kinematic: no inertia).
#include "sims/plant/bond_classes.hpp"

#include <Eigen/Core>

#include <string>
#include <vector>

namespace ricecal::sims {

struct JunctionBondLine {
  Eigen::Vector3d axis = Eigen::Vector3d::UnitZ();  // unit n_k, held sphere -> moved sphere
  double length_m = 0;                              // L_k, centre to centre
  BondParameters parameters;                        // as placed (after the effects' hook)
};

struct JunctionHand {
  double initial_stiffness_N_m = 0;  // sum of A (S_n c^2 + S_t s^2): the curve's slope at d = 0
  double stiffness_N_m = 0;          // the hand curve's slope in the elastic window
  double failure_N = 0;              // the peak force
  double peak_travel_m = 0;          // d at the peak
  double last_failure_travel_m = 0;  // d at which the last bond breaks (0: none breaks within max_travel)
  std::string limited_by;            // "tension" | "shear": what the bond breaking at the peak reaches; "none": the
                                     // peak comes before any bond breaks
  int bonds_at_peak = 0;             // bonds intact at the peak (all of them: they break together)
  double turn_at_peak_deg = 0;       // largest turn of a bond axis at the peak travel
};

// Bonds that do not break within max_travel_m are intact to its end.
JunctionHand junction_hand(const std::vector<JunctionBondLine>& bonds, const Eigen::Vector3d& direction,
                           double max_travel_m, double window_low_fraction, double window_high_fraction);

}  // namespace ricecal::sims
