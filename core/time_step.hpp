#pragma once
// Time-step limits of a scene.
//
// Stability (a step above it is refused unless allow_unstable_time_step):
//  - contacts: Rayleigh time dt_R = pi R sqrt(rho/G) / (0.1631 nu + 0.8766)
//    (LIGGGHTS fix_check_timestep_gran, EDEM), smallest over the free
//    spheres; a step up to max_rayleigh_fraction * dt_R is stable.
//  - clump rotation: for a sphere of a clump, dt_R scaled by
//    sqrt(m_eff / m_sphere), m_eff the clump's effective mass at that
//    sphere's surface (rotation included): a long clump turns fast.
//  - bonds: sqrt(m / k_sum) per body (k_sum = sum of its bonds' axial or shear
//    stiffness S A), and sqrt(I / kr_sum) for rotation (bending S_n I, twisting
//    S_t J and the force stiffness times the arm squared); the explicit
//    central-difference limit of a chain (dem_anchors.md section 8.1).
//  - hinged bodies are slow modes and do not limit the step.
// Accuracy (the automatic step respects it too; an explicit step above it is
// accepted): a contact must last enough steps for its restitution to come
// out right. The contact model's duration of an elastic impact at the scene's
// largest expected impact speed, over steps_per_contact.
#include <string>
#include <vector>

#include "models/contact_settings.hpp"
#include "types.hpp"

namespace ricecal::core {

class Scene;

struct TimeStepSettings {
  double max_rayleigh_fraction = 0.4;
  double impact_speed_m_s = 0.0;  // 0: expected_impact_speed(scene, gravity)
  double steps_per_contact = 100.0;
  Vec3 gravity = Vec3(0, 0, -9.81);
  std::string contact_model = "hertz_mindlin";
  std::string bond_model = "parallel_bond";
  models::ContactSettings contact;
};

struct TimeStepEstimate {
  double rayleigh_s = 0.0;                // smallest Rayleigh time over spheres (infinite if none)
  double rayleigh_limit_s = 0.0;          // max_rayleigh_fraction * rayleigh over free spheres
  double clump_limit_s = 0.0;             // the same over clump spheres, clump-scaled (infinite if no clumps)
  double contact_limit_s = 0.0;           // min(rayleigh_limit_s, clump_limit_s)
  double bond_limit_s = 0.0;              // smallest bond estimate (infinite if no bonds)
  double stable_s = 0.0;                  // min(contact_limit_s, bond_limit_s)
  std::string limited_by;                 // "contacts (Rayleigh)", "clump rotation", "bonds (sqrt(m/k))" or "none"
  double impact_speed_m_s = 0.0;          // the speed the contact duration is taken at
  double contact_duration_s = 0.0;        // shortest elastic impact at that speed (infinite if no contacts)
  double contact_duration_limit_s = 0.0;  // contact_duration_s / steps_per_contact
  std::string brief_report() const;
};

// The largest impact speed a scene can be expected to see from its initial
// state: twice the fastest sphere or clump surface (two such meet head on),
// plus the fastest wall or hinged body surface, plus the speed gained by
// falling across the height the spheres span (at least 1 mm/s).
double expected_impact_speed(const Scene& scene, const Vec3& gravity);

TimeStepEstimate estimate_time_step(const Scene& scene, const TimeStepSettings& settings);
// The stability limits with default settings otherwise.
TimeStepEstimate estimate_time_step(const Scene& scene, double max_rayleigh_fraction);

// The limits of one body (a free sphere or a clump), for finding what holds
// the step: bond translation and rotation, and the clump-rotation contact limit.
struct BodyStepLimit {
  bool is_clump = false;
  int id = -1;                      // SphereId or ClumpId
  double bond_translation_s = 0.0;  // sqrt(m / k_sum) (infinite without bonds)
  double bond_rotation_s = 0.0;     // sqrt(I_min / kr_sum)
  double clump_rotation_s = 0.0;    // clump-scaled Rayleigh limit of its spheres (infinite: sphere)
  double limit_s = 0.0;             // the smallest of the three
  std::string governing() const;    // "bond translation", "bond rotation" or "clump rotation"
};
// Every body with a bond or a clump limit (fixed ones left out), smallest limit first.
std::vector<BodyStepLimit> body_step_limits(const Scene& scene, const TimeStepSettings& settings);

}  // namespace ricecal::core
