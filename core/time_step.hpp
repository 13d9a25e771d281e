#pragma once
// Stable time step of a scene.
//
//  - contacts: Rayleigh time dt_R = pi R sqrt(rho/G) / (0.1631 nu + 0.8766)
//    (LIGGGHTS fix_check_timestep_gran, EDEM), smallest over all spheres; a
//    step up to max_rayleigh_fraction * dt_R is accepted as stable. For a
//    sphere of a clump, dt_R is scaled by sqrt(m_eff / m_sphere), m_eff the
//    clump's effective mass at that sphere's surface (rotation included).
//  - bonds: sqrt(m / k_sum) per body (k_sum = sum of its bonds' axial or shear
//    stiffness S A), and sqrt(I / kr_sum) for rotation (bending S_n I, twisting
//    S_t J and the force stiffness times the arm squared); the explicit
//    central-difference limit of a chain (dem_anchors.md section 8.1).
//  - hinged bodies are slow modes and do not limit the step.
#include <string>

namespace ricecal::core {

class Scene;

struct TimeStepEstimate {
  double rayleigh_s = 0.0;       // smallest Rayleigh time over spheres (infinite if none)
  double contact_limit_s = 0.0;  // max_rayleigh_fraction * rayleigh (clump-scaled)
  double bond_limit_s = 0.0;     // smallest bond estimate (infinite if no bonds)
  double stable_s = 0.0;         // min(contact_limit_s, bond_limit_s)
  std::string limited_by;        // "contacts (Rayleigh)" or "bonds" or "none"
  std::string brief_report() const;
};

TimeStepEstimate estimate_time_step(const Scene& scene, double max_rayleigh_fraction);

}  // namespace ricecal::core
