#pragma once
// The stores a Simulation runs on (internal). Structure of arrays: one
// array per field. Per-pair and per-bond results are stored, then summed per
// sphere in a fixed order, so results do not depend on the thread count.
#include <climits>
#include <string>
#include <vector>

#include "../models/model_registry.hpp"
#include "../models/parallel_bond.hpp"
#include "../simulation.hpp"
#include "cell_grid.hpp"

namespace ricecal::core::detail {

struct SphereStore {
  std::vector<Vec3> x, v, w;         // position, velocity, angular velocity (clump spheres: rigid-body values)
  std::vector<Vec3> v_end, w_end;    // velocities predicted at the end of the step (v + dt/2 a_old), for dashpots
  std::vector<Vec3> f, t;            // total force, torque about the centre (last step)
  std::vector<Vec3> f_ext, t_ext;    // user loads
  std::vector<Quat> q;               // free spheres' orientation (only with track_sphere_orientation)
  std::vector<int> spin_held;        // spheres whose spin is prescribed, ascending
  std::vector<Vec3> spin_value;      // ... and the spin each is held at
  std::vector<Vec3> body_offset;     // clump spheres: centre in the clump body frame
  std::vector<Vec3> x_at_build;      // position at the last neighbour rebuild
  std::vector<double> r, mass;       // radius, own mass
  std::vector<double> contact_mass;  // mass used in m* (clump mass for clump spheres, 0 = infinite)
  std::vector<double> inv_mass;      // 1 / m (a multiplication in the kicks, not a division)
  std::vector<double> inv_inertia;   // free spheres: 1 / (0.4 m r^2)
  std::vector<double> power;         // dissipation of the step, per sphere (fixed-order sum)
  std::vector<int> material, clump;
  std::vector<unsigned char> fixed;
  // The spheres the per-step passes visit, ascending: free and fixed spheres,
  // and those clump spheres that have a contact or wall candidate, a bond or
  // a load. The other clump spheres cannot touch anything before the next
  // neighbour rebuild, so their x, v, w are left stale between rebuilds
  // (refreshed at every rebuild; readouts compute them from the clump).
  std::vector<int> active;
  std::vector<unsigned char> is_active;
  int size() const { return static_cast<int>(x.size()); }
};

struct ClumpStore {
  std::vector<Vec3> x, v, L;  // centre of mass, velocity, angular momentum (world)
  std::vector<Vec3> f, t;     // force, torque about the centre
  std::vector<Vec3> inertia;  // principal moments
  std::vector<Quat> q;        // body to world
  std::vector<double> m;
  std::vector<int> first, count;
  std::vector<unsigned char> fixed;            // moves at constant velocity; its spheres are marked fixed too
  std::vector<int> live_offsets, live_sphere;  // per clump: its active spheres, ascending (set at rebuild)
  std::vector<Vec3> x_at_build;                // centre at the last rebuild
  std::vector<Quat> q_at_build;                // orientation at the last rebuild
  std::vector<double> extent;                  // max |body offset| + 0: bounds a sphere's move by the clump's
  std::vector<Vec3> f_ext, t_ext;              // user loads on the clump
  std::vector<unsigned char> spin_held;        // angular velocity prescribed ...
  std::vector<Vec3> spin_value;                // ... at this (world frame)
  int size() const { return static_cast<int>(x.size()); }
};

// Candidate sphere pairs (i < j) within reach + skin: a half list in CSR form.
struct PairStore {
  std::vector<int> offsets;            // per i: [offsets[i], offsets[i+1])
  std::vector<int> partner;            // j, ascending within each i
  std::vector<int> owner;              // i of each entry
  std::vector<int> rev_offsets;        // per j: [rev_offsets[j], rev_offsets[j+1]) the slots of the entries naming j
  std::vector<double> r_star, m_star;  // R* and m* of the pair (mixed once per rebuild, not per step)
  std::vector<Vec3> shear, rolling;    // history: tangential spring, rolling spring (epsd only)
  std::vector<int> rev_slot;           // per entry k: its slot among the entries naming partner[k] (ascending k)
  std::vector<int> first_rev_owner;    // per j: the lowest sphere with an entry naming j (INT_MAX if none)
  // The j side for the reduction, stored at the pair's reverse slot (so j sums
  // a contiguous run -- scattered writes here are cheaper than scattered reads
  // there): force on i (j gets -force), torque on j. Zero while not touching.
  std::vector<Vec3> force, torque_j;
  std::vector<unsigned char> touching;
  int size() const { return static_cast<int>(partner.size()); }
};

// Candidate sphere-wall pairs, grouped by sphere.
struct WallContactStore {
  std::vector<int> offsets;    // per sphere
  std::vector<int> wall_part;  // wall * 8 + part
  std::vector<Vec3> shear, rolling;
  std::vector<Vec3> force, wall_torque;  // on the sphere; torque on the wall about its reference point
  std::vector<unsigned char> touching;
  int size() const { return static_cast<int>(wall_part.size()); }
};

struct BondStore {
  std::vector<int> i, j;
  std::vector<models::ParallelBondSection> section;
  std::vector<models::ParallelBondState> state;
  std::vector<unsigned char> intact;
  std::vector<double> break_time;
  std::vector<Vec3> force, torque_i, torque_j;    // on i (j: -force)
  std::vector<int> sphere_offsets, sphere_entry;  // per sphere: entries 2*bond + (0 if it is i, 1 if j)
  std::vector<int> elastic, yielding;             // intact bonds: four at a time / one at a time (bond_pass.cpp)
  bool lists_stale = true;                        // elastic, yielding to be sorted again (a bond broke)
  int size() const { return static_cast<int>(i.size()); }
};

struct WallState {
  WallShape shape;  // at time 0, normalised
  MaterialId material = 0;
  WallMotion motion;
  int owner = -1;  // hinged body, or -1
  int parts = 1;
  Vec3 reference = Vec3::Zero();  // torque reference at time 0 (hinge point for hinged walls)
  double extent = 0.0;            // for rotating walls
  // pose: x_world = rot (x0 - pivot) + pivot + displacement
  Mat3 rot = Mat3::Identity();
  Vec3 pivot = Vec3::Zero();
  Vec3 displacement = Vec3::Zero(), velocity = Vec3::Zero(), omega = Vec3::Zero();
  bool overridden = false;  // set_wall_velocity called
  double override_t0 = 0.0;
  Vec3 override_d0 = Vec3::Zero(), override_v = Vec3::Zero();
  Vec3 displacement_at_build = Vec3::Zero();
  double angle_at_build = 0.0;
  Vec3 force = Vec3::Zero(), torque = Vec3::Zero();
  // per step, from the pose (update_wall_poses): what every contact with the wall would recompute
  bool rotates = false;                 // hinged: rot is not the identity
  Vec3 origin = Vec3::Zero();           // pivot + displacement
  Vec3 reference_world = Vec3::Zero();  // the torque reference point, moved with the wall
};

struct HingedState {
  HingedBody body;
  double theta = 0.0, theta_dot = 0.0, alpha = 0.0;  // angle, rate, acceleration of the last force pass
  double inertia = 0.0, contact_torque = 0.0;
  double external_torque = 0.0;  // user load about the axis
  bool released = false;
  bool rate_held = false;  // angular velocity prescribed at held_rate
  double held_rate = 0.0;
};

// a b / (a + b), with 0 meaning infinite (reduced mass with fixed spheres).
inline double reduced(double a, double b) {
  if (a <= 0.0) return b;
  if (b <= 0.0) return a;
  return a * b / (a + b);
}

// Pair-table constants that depend only on the two materials.
struct MaterialPairConstants {
  bool set = false;
  double restitution = 0.0, friction = 0.0, rolling_friction = 0.0;
};

struct State {
  Scene scene;
  SimulationOptions opt;
  TimeStepEstimate estimate;
  models::RollingKind rolling = models::RollingKind::none;
  models::DampingKind damping = models::DampingKind::none;
  const models::ContactModelOps* contact_ops = nullptr;  // the chosen contact model's registry row
  const models::BondModelOps* bond_ops = nullptr;        // the chosen bond model's
  double dt = 0.0, t = 0.0;
  double inv_dt = 0.0;       // 1 / dt (0 for the force pass at dt = 0), for the contact energy books
  std::string step_limit;    // what governs dt (RunSummary::time_step_limit)
  double step_margin = 0.0;  // the next limit / the governing one
  Vec3 domain_lo = Vec3::Zero(), domain_hi = Vec3::Zero();  // a sphere outside stops the run
  long steps = 0;
  int threads = 1;
  double skin = 0.0;
  bool rebuild_needed = true;
  double max_sphere_move2 =
      0.0;  // largest squared move since the rebuild of a sphere not in a moving clump (drift pass)
  int rebuilds = 0;
  double dissipated = 0.0;
  double wall_seconds = 0.0;

  SphereStore sp;
  ClumpStore cl;
  PairStore pairs;
  WallContactStore wc;
  BondStore bonds;
  std::vector<WallState> walls;
  std::vector<HingedState> hinged;
  std::vector<MaterialPairConstants> pair_table;    // materials^2
  std::vector<models::PairConstants> contact_pair;  // materials^2, the contact model's; R* and m* left out
  int materials = 0;
  CellGrid grid;
  // Active spheres the contact pass left unfinished (finish_sphere.hpp) for
  // apply_body_forces; all of them when all_unfinished.
  std::vector<int> unfinished;
  bool all_unfinished = true;
  std::vector<std::vector<int>> unfinished_by_range;  // the contact pass's lists per thread range
};

// World position and velocity of sphere k of (non-fixed) clump c, from the
// clump's state: the one formula of the integrator and the readouts. Returns
// the arm rot * offset from the clump's centre to the sphere's.
// rot * offset with its sums in a fixed order: rows 0 and 1 (r0 o0 + r1 o1) + r2 o2, row 2 r0 o0 + (r1 o1 + r2 o2),
// the order Eigen's SSE2 product takes, written out so that the four-sphere path (rotation_packed.hpp) gives the
// same bits in any build.
inline Vec3 turn_offset(const Mat3& r, const Vec3& o) {
  return {(r(0, 0) * o.x() + r(0, 1) * o.y()) + r(0, 2) * o.z(), (r(1, 0) * o.x() + r(1, 1) * o.y()) + r(1, 2) * o.z(),
          r(2, 0) * o.x() + (r(2, 1) * o.y() + r(2, 2) * o.z())};
}
inline Vec3 clump_sphere_motion(const ClumpStore& cl, int c, const Mat3& rot, const Vec3& omega, const Vec3& offset,
                                Vec3& x, Vec3& v) {
  const Vec3 arm = turn_offset(rot, offset);
  x = cl.x[c] + arm;
  v = cl.v[c] + omega.cross(arm);
  return arm;
}
inline Vec3 clump_omega(const ClumpStore& cl, int c, const Mat3& rot) {
  return rot * (rot.transpose() * cl.L[c]).cwiseQuotient(cl.inertia[c]);
}

// The passes of Simulation::step, one file each.
void update_wall_poses(State& s);                                // integrator.cpp
void integrate_first_half(State& s);                             // integrator.cpp: kick, drift
void integrate_second_half(State& s, bool free_spheres_kicked);  // integrator.cpp: kick (free spheres: unless done)
void refresh_clump_spheres(State& s);          // integrator.cpp: x, v, w, v_end, w_end of every clump sphere
void update_neighbours(State& s, bool force);  // neighbours.cpp
void compute_bonds(State& s);                  // bond_pass.cpp (before the contacts: spheres are finished there)
void compute_contacts(State& s, bool kick_free_spheres);   // contact_pass.cpp; finishes the spheres it can
void apply_body_forces(State& s, bool kick_free_spheres);  // body_forces.cpp: the other spheres finished, clump,
                                                           // wall and hinge sums, dissipation; kick_free_spheres: the
                                                           // closing half kick of free spheres is done in finish_sphere
double elastic_energy(const State& s);                     // contact_pass.cpp
void hold_prescribed_spins(State& s);                      // integrator.cpp: prescribed angular velocities imposed
[[noreturn]] void blow_up(const State& s, const std::string& cause);  // simulation_controls.cpp: Error [core.run.501]
void check_state(const State& s);  // simulation_controls.cpp: non-finite state -> blow_up
void choose_time_step(State& s);   // simulation.cpp: dt from the options and the estimate
void rotate_free_rigid_body(Quat& q, Vec3& pi, const Vec3& inertia, double dt);  // integrator.cpp (NO_SQUISH)

}  // namespace ricecal::core::detail
