#pragma once
// The parallel bond (Potyondy & Cundall 2004; EDEM "Hertz-Mindlin with
// bonding"): parameters given per bond and the state a bond carries.
//
// Rest state: a bond's forces and moments start at zero at the distance and
// orientation the spheres have when the Simulation is made (EDEM incremental
// form), whatever the gap or overlap then; they grow only with relative motion.
// Contacts: an intact bonded pair is not a contact pair (PFC convention; the
// bond carries compression too). Once the bond breaks the two spheres interact
// by the contact model like any other pair; a broken bond never re-forms.
//
// Stiffnesses are per unit area (EDEM convention, N/m^3): the bond's axial
// stiffness is k_n = S_n A with A = pi R_B^2, its bending stiffness S_n I with
// I = pi R_B^4 / 4, its twisting stiffness S_t J with J = pi R_B^4 / 2.
#include <string>
#include <vector>

#include "types.hpp"

namespace ricecal::core {

struct BondParameters {
  double normal_stiffness_pa_per_m = 1e10;  // S_n [N/m^3], > 0
  double shear_stiffness_pa_per_m = 1e10;   // S_t [N/m^3], > 0
  double critical_normal_stress_pa = 1e6;   // sigma_c [Pa], > 0 (tension + bending)
  double critical_shear_stress_pa = 1e6;    // tau_c [Pa], > 0 (shear + twist)
  double disk_scale = 1.0;                  // lambda: R_B = lambda min(R_i, R_j) (EDEM "bonded disk scale")
  double radius_m = 0.0;                    // R_B [m]; 0 = use disk_scale (a positive value overrides it)
  bool unbreakable = false;                 // true: never fails (for stiffness-only tests)
  // Yield with linear hardening (parallel_bond.hpp): sigma rises elastically to
  // yield_fraction x sigma_c, then with hardening_ratio x the stiffness up to
  // sigma_c. yield_fraction = 1 or hardening_ratio = 1: elastic to failure.
  double yield_fraction = 1.0;   // sigma_y / sigma_c, in (0, 1]
  double hardening_ratio = 1.0;  // h: tangent stiffness after yield / elastic, in (0, 1]
  std::vector<std::string> validate() const;
};

// A bond as read back from a running Simulation. Forces and moments act on
// sphere i (sphere j receives the opposite); the normal force is signed,
// tension positive.
struct BondView {
  SphereId i = -1, j = -1;
  bool intact = true;
  double break_time_s = -1.0;   // simulation time of failure, -1 while intact
  double radius_m = 0.0;        // R_B
  double normal_force_n = 0.0;  // F_n along the bond axis, tension > 0
  Vec3 shear_force_n = Vec3::Zero();
  double twist_moment_nm = 0.0;  // M_n about the bond axis
  Vec3 bending_moment_nm = Vec3::Zero();
  double normal_stress_pa = 0.0;  // sigma = F_n/A + |M_t| R_B / I   (PC2004 eq. 8, tension positive)
  double shear_stress_pa = 0.0;   // tau = |F_t|/A + |M_n| R_B / J
};

}  // namespace ricecal::core
