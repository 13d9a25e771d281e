#pragma once
// Simulation: runs a Scene. One step is
//   kick + drift -> neighbours -> bonds -> contacts -> body forces -> kick
// (see Simulation::step in simulation.cpp). Results are bit-identical for any
// number of OpenMP threads. A run that blows up (a non-finite state, a sphere
// leaving the domain) stops with Error [core.run.5xx] naming the cause, the
// step and the time-step limit that governs.
#include <functional>
#include <memory>
#include <string>
#include <vector>

#include "bond.hpp"
#include "scene.hpp"
#include "time_step.hpp"
#include "types.hpp"

namespace ricecal::core {

namespace detail {
struct State;
}

struct SimulationOptions {
  Vec3 gravity = Vec3(0, 0, -9.81);             // [m/s^2]
  double time_step_s = 0.0;                     // 0 = automatic: min(auto_step_fraction * stable step,
                                                //     contact duration / steps_per_contact)
  double auto_step_fraction = 0.5;              // used when time_step_s = 0, in (0, 1]
  double max_rayleigh_fraction = 0.4;           // stable contact step = this * Rayleigh time (EDEM uses 0.2-0.4)
  double impact_speed_m_s = 0.0;                // largest expected impact speed; 0 = from the scene's initial and
                                                // prescribed speeds and its height (expected_impact_speed)
  double steps_per_contact = 100.0;             // the automatic step resolves an impact at impact_speed_m_s in this
                                                // many steps (restitution within 1 % down to e = 0.1), >= 5
  bool allow_unstable_time_step = false;        // true: run a too-large step with a loud warning on stderr
  std::string contact_model = "hertz_mindlin";  // "hertz_mindlin" or "hooke" (models/contact_model_registry.cpp)
  std::string rolling_model = "none";           // "none", "cdt", "epsd" (models/rolling_model_registry.cpp)
  std::string bond_model = "parallel_bond";     // models/bond_model_registry.cpp
  // Coulomb limit on the whole tangential force (spring + dashpot); false: on the spring alone, the dashpot
  // added while sticking (LIGGGHTS). Defaults: core/README.md.
  bool total_tangential_limit = true;
  // The damped normal force is clipped at zero (never tensile; LIGGGHTS limitForce on), with the dashpot
  // solved for the clipped law so the restitution stays e.
  bool clip_tensile_normal = true;
  double hooke_characteristic_speed_m_s = 0.0;  // hooke stiffness speed (LIGGGHTS characteristicVelocity); 0 = the
                                                // impact speed in use
  std::string damping = "none";                 // "none" or "local" (PFC non-viscous, quasi-static only)
  double local_damping = 0.7;                   // alpha in F -= alpha |F| sgn(v), in [0, 1)
  double epsd_viscous_damping = 0.0;            // eta_r of the epsd rolling dashpot, in [0, 1]
  double skin_m = 0.0;                          // Verlet skin; 0 = 0.1 * smallest sphere diameter
  double domain_margin_m = 0.0;  // a sphere farther than this outside the initial bounding box of spheres and walls
                                 // stops the run; 0 = 100 x the box's largest side, at least 1 m
  bool track_sphere_orientation = false;  // integrate free spheres' orientations (sphere_orientation); costs a little
  int threads = 0;                        // OpenMP threads; 0 = OpenMP default (1 below 4000 spheres + bonds)
  bool packed_contacts = true;            // sphere pairs four at a time where the CPU has AVX2 (same results;
                                          // false: one at a time, e.g. to compare the two)
  bool packed_bonds = true;               // elastic bonds four at a time where the CPU has AVX2 (same results;
                                          // false: one at a time)
  bool packed_rotations = true;           // clumps' free rotations, and their spheres' moves, four at a time where
                                          // the CPU has AVX2 (same results; false: one at a time)
  std::vector<std::string> validate() const;
  TimeStepSettings time_step_settings() const;  // the part estimate_time_step reads
};

// One touching contact, as visit_contacts reports it.
struct ContactView {
  SphereId i = -1;
  SphereId j = -1;                       // the other sphere, or -1 for a wall
  WallId wall = -1;                      // the wall, or -1 for a sphere pair
  double overlap_m = 0.0;                // > 0
  Vec3 normal = Vec3::Zero();            // unit, from j (or the wall) to i
  Vec3 normal_force = Vec3::Zero();      // on i [N]
  Vec3 tangential_force = Vec3::Zero();  // on i [N]
  bool sliding = false;                  // |F_t| at the Coulomb limit
};

// Energies of the system [J]. elastic = Hertz normal + tangential springs +
// bond springs; dissipated = work done by contact damping, sliding friction,
// rolling friction and local damping, accumulated since t = 0.
struct Energies {
  double kinetic = 0.0;  // translational + rotational of spheres, clumps, hinged bodies
  double elastic = 0.0;
  double gravitational = 0.0;  // -m g . x summed (relative to the origin)
  double dissipated = 0.0;
};

struct RunSummary {
  long steps = 0;
  double time_s = 0.0;
  double time_step_s = 0.0;
  int spheres = 0, clumps = 0, bonds_intact = 0, bonds_broken = 0, contacts = 0;
  int neighbour_rebuilds = 0;
  double wall_seconds = 0.0;
  std::string time_step_limit;    // what governs the step: "Rayleigh", "contact duration", "bond", "clump rotation",
                                  // or "explicit" (time_step_s given)
  double time_step_margin = 0.0;  // the next limit / the governing one (>= 1; infinite if there is no other)
  std::string brief_report() const;
};

class Simulation {
 public:
  // Checks the scene and the options (models, pair table, time step) and
  // throws Error with the offending part named.
  Simulation(Scene scene, const SimulationOptions& options);
  ~Simulation();
  Simulation(Simulation&&) noexcept;
  Simulation& operator=(Simulation&&) noexcept;

  void step();  // one time step
  void run_steps(long n);
  void run_for(double duration_s);  // ceil(duration / dt) steps

  double time() const;
  double time_step() const;
  double neighbour_skin() const;  // the Verlet skin in use [m]
  long step_count() const;
  const TimeStepEstimate& time_step_estimate() const;
  const SimulationOptions& options() const;
  const Scene& scene() const;  // the scene as built (initial state)

  // --- spheres (current state; for clump spheres the clump's motion) ----------
  int sphere_count() const;
  Vec3 position(SphereId s) const;
  Vec3 velocity(SphereId s) const;
  Vec3 angular_velocity(SphereId s) const;
  Vec3 force(SphereId s) const;   // total force of the last step: contacts + bonds + external, plus gravity
                                  // for free spheres; for a fixed sphere this is the clamp reaction (no gravity)
  Vec3 torque(SphereId s) const;  // about the sphere centre
  double radius(SphereId s) const;
  double mass(SphereId s) const;  // of the sphere alone; clump spheres: clump mass / sphere count
  ClumpId clump_of(SphereId s) const;
  // Orientation of a sphere (body to world): its clump's for a clump sphere; a free sphere's is integrated
  // only with SimulationOptions::track_sphere_orientation (else Error [core.read.152]).
  Quat sphere_orientation(SphereId s) const;
  // An extra constant force or torque on a sphere (a load; goes to its clump if it has one). Replaces the
  // previous one.
  void set_external_force(SphereId s, const Vec3& force);
  void set_external_torque(SphereId s, const Vec3& torque);
  // Holds a free sphere's spin at omega (torques then ignored for its rotation); release_angular_velocity ends it.
  void prescribe_angular_velocity(SphereId s, const Vec3& omega);
  void release_angular_velocity(SphereId s);

  // --- clumps -------------------------------------------------------------
  int clump_count() const;
  Vec3 clump_position(ClumpId c) const;
  Quat clump_orientation(ClumpId c) const;
  Vec3 clump_velocity(ClumpId c) const;
  Vec3 clump_angular_velocity(ClumpId c) const;  // world frame
  Vec3 clump_angular_momentum(ClumpId c) const;  // world frame, about its centre
  Vec3 clump_force(ClumpId c) const;
  Vec3 clump_torque(ClumpId c) const;
  void set_clump_external_force(ClumpId c, const Vec3& force);          // at its centre of mass; replaces the previous
  void set_clump_external_torque(ClumpId c, const Vec3& torque);        // world frame; replaces the previous
  void prescribe_clump_angular_velocity(ClumpId c, const Vec3& omega);  // world frame, held until released
  void release_clump_angular_velocity(ClumpId c);

  // --- bonds -----------------------------------------------------------------
  int bond_count() const;
  BondView bond(BondId b) const;
  int intact_bond_count() const;

  // --- walls and hinged bodies ----------------------------------------------
  int wall_count() const;
  Vec3 wall_force(WallId w) const;  // force the spheres exert on the wall (last step)
  Vec3 wall_torque(WallId w)
      const;  // about the wall's reference point (plane point, cylinder base, box centre; hinge for hinged walls)
  Vec3 wall_displacement(WallId w) const;
  WallShape wall_shape(WallId w) const;                    // the shape at its current pose (world frame)
  void set_wall_velocity(WallId w, const Vec3& velocity);  // replaces the schedule from now on
  int hinged_body_count() const;
  double hinged_angle(HingedBodyId h) const;                          // theta [rad]
  double hinged_angular_velocity(HingedBodyId h) const;               // dtheta/dt [rad/s]
  double hinged_contact_torque(HingedBodyId h) const;                 // about the axis, from contacts (last step)
  void set_hinged_external_torque(HingedBodyId h, double torque_nm);  // about the axis; replaces the previous
  void prescribe_hinged_angular_velocity(HingedBodyId h, double rate_rad_s);  // held (released or not) until released
  void release_hinged_angular_velocity(HingedBodyId h);

  // --- phases -----------------------------------------------------------------
  // Between steps: a new time step (checked as in the constructor: refused above the stable step unless
  // allow_unstable_time_step; 0 = automatic) and a new damping ("none" or "local", alpha in [0, 1)),
  // e.g. settle with local damping, then release.
  void set_time_step(double time_step_s);
  void set_damping(const std::string& damping, double local_damping);

  // --- system -------------------------------------------------------------------
  Energies energies() const;
  int contact_count() const;  // touching sphere-sphere and sphere-wall pairs
  // Calls visit for every touching contact of the last step: sphere pairs (i < j) in sphere order, then walls.
  void visit_contacts(const std::function<void(const ContactView&)>& visit) const;
  RunSummary summary() const;
  std::size_t bytes_per_sphere() const;  // memory of all per-sphere, per-pair and per-bond stores / spheres

 private:
  std::unique_ptr<detail::State> s_;
};

}  // namespace ricecal::core
