#pragma once
// Benchmarks of the engine (not tests: they measure, they do not assert).
//
// dense_bed: the anchor of ../shared/bench/liggghts_pour_random_settle.in +
// liggghts_dense_random_bed.in in ricecal: 17 355 spheres (d 2.5 mm,
// rho 1005, E 287.35 MPa, nu 0.34, e 0.383, mu 0.898, mu_r 0.05 cdt) poured
// into a 60 x 60 mm box and settled, then 10 000 steps of dt 2e-6 s timed.
// The settled bed is cached (a text file) so reruns only time the 10 000 steps.
//
// bonded_bending: rigid rings of spheres bonded ring to ring, pressed in
// three-point bending by a cylinder probe; reports bond-steps per second.
#include <string>

namespace ricecal::core::bench {

struct DenseBedOptions {
  int threads = 1;                 // OpenMP threads for the timed steps
  long timed_steps = 10000;        // steps timed on the settled bed
  int spheres = 17355;             // spheres poured (the anchor's count)
  double pour_time_s = 0.25;       // pour + settle duration
  double pour_time_step_s = 4e-6;  // pour step (0.31 Rayleigh; the timed steps use 2e-6 like the anchor)
  std::string cache_dir = ".";     // where the settled bed is cached
  double skin_m = 0.0;             // Verlet skin of the timed steps; 0 = the engine's default (0.1 d);
                                   // the anchor's `neighbor 0.0005` is 5e-4
  bool verbose = true;             // progress on stderr
  // The contact limits of the run (pour and timed steps): false = core's defaults (Coulomb limit on the whole
  // tangential force, tensile normal force clipped); true = LIGGGHTS's (spring-only limit, tensile force kept),
  // the physics of the bench before those defaults (state_digest 747dec2b30ebff3e with the cached bed).
  bool liggghts_limits = false;
};

struct DenseBedResult {
  int spheres = 0;
  int threads = 0;
  long steps = 0;
  double wall_seconds = 0.0;
  double skin_m = 0.0;       // the Verlet skin used
  double cpu_seconds = 0.0;  // process CPU time of the timed steps (all threads): on a shared
                             // machine, the 1-thread figure that being descheduled does not inflate
  double particle_steps_per_s = 0.0;
  double contacts_per_sphere = 0.0;  // touching sphere-sphere + sphere-wall pairs / spheres
  std::size_t bytes_per_sphere = 0;
  int neighbour_rebuilds = 0;
  std::string state_digest;  // FNV-1a of the bits of every sphere's x, v, w after the timed steps:
                             // equal digests = bit-identical runs (threads, skins, builds)
  bool bed_from_cache = false;
  double pour_wall_seconds = 0.0;  // 0 if the bed came from the cache
  std::string cache_file;
  std::string json() const;
  std::string brief_report() const;
};

DenseBedResult run_dense_bed(const DenseBedOptions& options);

struct BondedBendingOptions {
  int threads = 1;
  int rings = 60;  // rings along the stalk
  int spheres_per_ring = 16;
  long timed_steps = 20000;
  bool verbose = true;
};

struct BondedBendingResult {
  int spheres = 0, bonds = 0, threads = 0;
  long steps = 0;
  double wall_seconds = 0.0;
  double bond_steps_per_s = 0.0;
  double probe_force_n = 0.0;
  std::string brief_report() const;
};

BondedBendingResult run_bonded_bending(const BondedBendingOptions& options);

}  // namespace ricecal::core::bench
