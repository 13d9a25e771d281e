#pragma once
// Simulation: runs a Scene. One step is
//   neighbours -> contacts -> bonds -> body forces -> integrate
// (see Simulation::step in simulation.cpp). Results are bit-identical for any
// number of OpenMP threads.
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
  double time_step_s = 0.0;                     // 0 = auto_step_fraction * stable step
  double auto_step_fraction = 0.5;              // used when time_step_s = 0, in (0, 1]
  double max_rayleigh_fraction = 0.4;           // stable contact step = this * Rayleigh time (EDEM uses 0.2-0.4)
  bool allow_unstable_time_step = false;        // true: run a too-large step with a loud warning on stderr
  std::string contact_model = "hertz_mindlin";  // see models/contact_model_registry.cpp
  std::string rolling_model = "none";           // "none", "cdt", "epsd" (models/rolling_model_registry.cpp)
  std::string bond_model = "parallel_bond";     // models/bond_model_registry.cpp
  std::string damping = "none";                 // "none" or "local" (PFC non-viscous, quasi-static only)
  double local_damping = 0.7;                   // alpha in F -= alpha |F| sgn(v), in [0, 1)
  double epsd_viscous_damping = 0.0;            // eta_r of the epsd rolling dashpot, in [0, 1]
  double skin_m = 0.0;                          // Verlet skin; 0 = 0.1 * smallest sphere diameter
  int threads = 0;                              // OpenMP threads; 0 = OpenMP default (1 below 4000 spheres + bonds)
  bool packed_contacts = true;                  // sphere pairs four at a time where the CPU has AVX2 (same results;
                                                // false: one at a time, e.g. to compare the two)
  std::vector<std::string> validate() const;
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
  std::string brief_report() const;
};

class Simulation {
 public:
  // Checks the scene and the options (models, pair table, time step) and
  // throws CoreError with the offending part named.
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
  // An extra constant force on a sphere (a load; goes to its clump if it has one). Replaces the previous one.
  void set_external_force(SphereId s, const Vec3& force);

  // --- clumps -------------------------------------------------------------
  int clump_count() const;
  Vec3 clump_position(ClumpId c) const;
  Quat clump_orientation(ClumpId c) const;
  Vec3 clump_velocity(ClumpId c) const;
  Vec3 clump_angular_velocity(ClumpId c) const;  // world frame
  Vec3 clump_angular_momentum(ClumpId c) const;  // world frame, about its centre
  Vec3 clump_force(ClumpId c) const;
  Vec3 clump_torque(ClumpId c) const;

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
  double hinged_angle(HingedBodyId h) const;             // theta [rad]
  double hinged_angular_velocity(HingedBodyId h) const;  // dtheta/dt [rad/s]
  double hinged_contact_torque(HingedBodyId h) const;    // about the axis, from contacts (last step)

  // --- system -------------------------------------------------------------------
  Energies energies() const;
  int contact_count() const;  // touching sphere-sphere and sphere-wall pairs
  RunSummary summary() const;
  std::size_t bytes_per_sphere() const;  // memory of all per-sphere, per-pair and per-bond stores / spheres

 private:
  std::unique_ptr<detail::State> s_;
};

}  // namespace ricecal::core
