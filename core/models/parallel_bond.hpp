#pragma once
// Parallel bond of Potyondy & Cundall (2004), "A bonded-particle model for
// rock", IJRMMS 41, 1329, eqs. 6-12 -- the bond of EDEM's "Hertz-Mindlin with
// bonding". Incremental: forces and moments start at zero when the bond forms
// and grow with the relative motion at the bond:
//
//   A = pi R^2,  I = pi R^4 / 4,  J = pi R^4 / 2           (R = bond radius)
//   dF_n = S_n A (v_rel . n) dt       (scalar, tension positive; n from i to j)
//   dF_t = S_t A  v_rel,t dt
//   dM_n = S_t J (w_rel . n) dt n     (twist)      w_rel = omega_j - omega_i
//   dM_t = S_n I  w_rel,t dt          (bending)
//   sigma = F_n/A + |M_t| R / I   >= sigma_c  -> breaks   (PC2004 eq. 12, tension positive)
//   tau   = |F_t|/A + |M_n| R / J >= tau_c    -> breaks
//
// Stored vectors are turned with the bond each step (the rotation that carries
// the previous axis onto the current one, then the mean spin about the axis;
// dem_anchors.md section 8.5) so the law is objective under rigid rotation.
// v_rel is the velocity of j relative to i at the bond centre, so the forces
// here act on i; j receives the opposite force and moment.
#include "../types.hpp"

namespace ricecal::core::models {

struct ParallelBondSection {
  double radius = 0.0, area = 0.0, inertia = 0.0, polar = 0.0;   // R, A, I, J
  double s_n = 0.0, s_t = 0.0;                                    // per unit area [N/m^3]
  double sigma_c = 0.0, tau_c = 0.0;
  bool unbreakable = false;
};

ParallelBondSection make_parallel_bond_section(double radius, double s_n, double s_t, double sigma_c,
                                               double tau_c, bool unbreakable);

// The state a bond carries between steps (the "history").
struct ParallelBondState {
  Vec3 axis = Vec3::UnitX();          // n at the previous step
  double normal_force = 0.0;          // F_n, tension positive
  Vec3 shear_force = Vec3::Zero();    // on i
  double twist_moment = 0.0;          // M_n . n, on i
  Vec3 bending_moment = Vec3::Zero(); // on i
};

struct ParallelBondResult {
  Vec3 force_on_i = Vec3::Zero();     // F_n n + F_t
  Vec3 moment_on_i = Vec3::Zero();    // M_n n + M_t (pure moment; the arm of the force is added by the caller)
  double normal_stress = 0.0;         // sigma
  double shear_stress = 0.0;          // tau
  bool breaks = false;
  double elastic_energy = 0.0;        // F_n^2/(2 S_n A) + |F_t|^2/(2 S_t A) + M_n^2/(2 S_t J) + |M_t|^2/(2 S_n I)
};

// n: current unit axis from i to j; v_rel, w_rel as above.
ParallelBondResult parallel_bond(const ParallelBondSection& b, const Vec3& n, const Vec3& v_rel,
                                 const Vec3& w_rel, const Vec3& w_mean, double dt, ParallelBondState& state);

// sigma and tau of a stored state (for output).
void parallel_bond_stresses(const ParallelBondSection& b, const ParallelBondState& state, double& sigma,
                            double& tau);

}  // namespace ricecal::core::models
