// Bonded three-point-bending benchmark: a hollow "stalk" of rigid rings (each
// ring a clump of spheres) bonded ring to ring, on two cylinder supports,
// pressed at midspan by a descending cylinder probe. Local damping, no gravity.
#include <chrono>
#include <cmath>
#include <numbers>
#include <sstream>

#include "../simulation.hpp"
#include "dense_bed.hpp"

namespace ricecal::core::bench {

std::string BondedBendingResult::brief_report() const {
  std::ostringstream s;
  s << "bonded bending: " << spheres << " spheres, " << bonds << " bonds, " << threads << " thread(s), " << steps
    << " steps in " << wall_seconds << " s = " << bond_steps_per_s << " bond-steps/s; probe force " << probe_force_n
    << " N";
  return s.str();
}

BondedBendingResult run_bonded_bending(const BondedBendingOptions& o) {
  const double pi = std::numbers::pi;
  const double r = 0.5e-3, ring_radius = 2e-3, pitch = 2 * r;
  Scene scene;
  const MaterialId stalk = scene.add_material({"stalk", 1e8, 0.3, 500});
  const MaterialId steel = scene.add_material({"steel", 2e11, 0.3, 7800});
  scene.set_pair(stalk, stalk, {.restitution = 0.5, .friction = 0.5});
  scene.set_pair(stalk, steel, {.restitution = 0.5, .friction = 0.3});
  std::vector<ClumpSphere> ring;
  for (int k = 0; k < o.spheres_per_ring; ++k) {
    const double phi = 2 * pi * k / o.spheres_per_ring;
    ring.push_back({{0, ring_radius * std::cos(phi), ring_radius * std::sin(phi)}, r});
  }
  Quat to_body;
  const ClumpTemplate shape = make_clump_template(ring, 500, {}, &to_body);
  for (int k = 0; k < o.rings; ++k) scene.add_clump(shape, {pitch * k, 0, 0}, to_body.conjugate(), stalk);
  const int bonds = scene.add_bonds_by_proximity(1e-6, {.normal_stiffness_pa_per_m = 5e10,
                                                        .shear_stiffness_pa_per_m = 2e10,
                                                        .critical_normal_stress_pa = 5e7,
                                                        .critical_shear_stress_pa = 5e7,
                                                        .disk_scale = 0.8});
  const double length = pitch * (o.rings - 1), below = -ring_radius - r;
  for (double x : {0.1 * length, 0.9 * length})
    scene.add_wall(
        {.name = "support",
         .shape = Cylinder{.base = {x, -0.005, below - 1e-3}, .axis = {0, 1, 0}, .length_m = 0.01, .radius_m = 1e-3},
         .material = steel});
  const WallId probe = scene.add_wall({.name = "probe",
                                       .shape = Cylinder{.base = {0.5 * length, -0.005, ring_radius + r + 1e-3},
                                                         .axis = {0, 1, 0},
                                                         .length_m = 0.01,
                                                         .radius_m = 1e-3},
                                       .material = steel,
                                       .motion = {{{0.0, {0, 0, -0.01}}}}});
  Simulation sim(std::move(scene),
                 {.gravity = Vec3::Zero(), .damping = "local", .local_damping = 0.3, .threads = o.threads});
  sim.run_steps(1000);
  const auto t0 = std::chrono::steady_clock::now();
  sim.run_steps(o.timed_steps);
  BondedBendingResult res;
  res.wall_seconds = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
  res.spheres = sim.sphere_count();
  res.bonds = bonds;
  res.threads = o.threads;
  res.steps = o.timed_steps;
  res.bond_steps_per_s = bonds * static_cast<double>(o.timed_steps) / res.wall_seconds;
  res.probe_force_n = sim.wall_force(probe).z();
  return res;
}

}  // namespace ricecal::core::bench
