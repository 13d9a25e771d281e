#pragma once
// Pull-off (tensile) and shear tests of a junction: one grain on its grain
// stalk (junction_class grain_stalk, the default), or one of the four
// structure-structure junctions (primary_branches-rachis, rachis-primary_stalk,
// primary_stalks-secondary_stalks, secondary_stalks-tertiary_stalks; the two
// pieces and the bonds that are cut: junction_cut.hpp; their hand formulas:
// junction_hand.hpp). Tables A4-A6 rows of the class (Section 2.3: a texture analyser, the
// lower clamp still, the upper one moving at 30 mm/min in tension; a 1 mm
// blade at 60 mm/min in shear; five samples, mean and sd).
//
// The junction is cut from the plant that threshing builds (build_plant):
// the first grain (a 5-sphere clump), its grain-stalk sphere and the
// grain_stalk bond between them, with that bond class's parameters, so a
// bond class calibrated here is the one the threshing plant breaks. The grain
// stalk is clamped (held still, like the coarse spike's grain stalk rigid on
// its branch; with grain_stalk_on_branch the bond also gets the stiffness
// divisor 2 that coarsen_spike gives it: the threshing fast path's junction)
// and the grain, held by the moving clamp, is moved
//   tensile: along the bond axis, from the stalk's centre to the grain's
//            first sphere (the grain's pull-off direction);
//   shear:   across it, in the plane of the branch and the grain, away from
//            the branch (a side load across the junction).
// Both bodies are kinematic, so the one bond carries the whole load and the
// force follows the imposed travel without inertia (free_bodies 0, as in the
// shear of a member): the density scale only sets the step. The two spheres
// start tangent and move apart, so no contact acts.
//
// Hand formulas beside the run (Potyondy & Cundall 2004; core/models/parallel_bond.hpp):
//   tensile: k = S_n A,  F = sigma_c A                          (A = pi R_B^2)
//   shear:   k = S_t A,  F = tau_c A if the shear strength is reached first;
//            the bond also lengthens as the grain moves across it, by
//            sqrt(L^2 + d^2) - L ~ d^2 / (2 L) (L the centre distance), and no
//            relative rotation means no bending moment, so sigma = S_n d^2/(2L)
//            and the bond fails in tension at d* = sqrt(2 L sigma_c / S_n),
//            F ~ S_t A d*, when d* < tau_c / S_t (the limited_by response).
//
// A structure junction (junction_class other than grain_stalk) is tested the
// same way: the two members' pieces either side of it (junction_cut.hpp) are
// rigid and kinematic, the piece nearer the base held, the other moved along
// the junction axis (tensile) or across it (shear), so the junction's bonds
// (1 for primary_branches-rachis, 13-16 for the ring junctions) carry the
// whole load. The members' own compliance is left out: Table A4 measured
// 40 mm samples with member material in series with the node, so the
// measured stiffness is a lower bound of the node's own and a bond class
// fitted to it alone makes the node as compliant as the whole sample. The
// hand formulas (junction_hand.hpp) sum the bonds with their angles to the
// motion; bonds along the motion give k = sum S_n A, F = sum sigma_c A.
#include "sims/effects/effect.hpp"
#include "sims/lab/junction_cut.hpp"
#include "sims/lab/progress.hpp"
#include "sims/lab/run_options.hpp"
#include "sims/plant/bond_classes.hpp"
#include "sims/plant/material_set.hpp"
#include "sims/plant/plant_geometry.hpp"
#include "sims/plant/plant_options.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace ricecal::sims {

// The settings block "junction". Defaults: data/article_defaults.json "tests" junction_tensile / junction_shear.
struct JunctionTestOptions {
  std::string kind;                    // "tensile" (pull-off along the bond axis) or "shear" (across it)
  double speed_m_s = 0;                // clamp speed (Section 2.3: 30 mm/min tensile, 60 mm/min shear)
  double max_travel_m = 0;             // stop after this travel if the bond has not broken
  double window_low_fraction = 0.1;    // elastic window for the stiffness: from this fraction of the peak force ...
  double window_high_fraction = 0.5;   // ... to this one, before the peak
  bool grain_stalk_on_branch = false;  // the coarse spike's junction (threshing-fast.json): the bond's S_n, S_t / 2
  std::string junction_class = "grain_stalk";  // the Table A7 row of the junction tested (junction_cut.hpp)
  static JunctionTestOptions article(const std::string& kind);
  std::vector<Problem> validate(const std::string& path) const;
};

JunctionTestOptions junction_options_from_json(const nlohmann::json& j, const std::string& path,
                                               JunctionTestOptions base);
nlohmann::json to_json(const JunctionTestOptions& o);

struct JunctionTestResult {
  std::vector<double> travel_m, force_N;   // the force-travel curve (clamp travel, force against it)
  double stiffness_N_m = 0;                // least-squares slope in the elastic window
  double failure_force_N = 0;              // maximum force
  std::string junction_class = "grain_stalk";
  int junction_bonds = 1;                  // bonds of the class between the two pieces
  int bonds_at_peak = 1;                   // of them intact at the run's peak (structure junctions)
  double stiffness_bond_N_m = 0;           // S_n A (tensile) | S_t A (shear), S the bond's as placed; summed over
                                           // the bonds with their angles for a structure junction (junction_hand.hpp:
                                           // the hand curve's slope in the same elastic window)
  double initial_stiffness_bond_N_m = 0;   // structure junction: sum A (S_n c^2 + S_t s^2), the slope at d = 0
  double stiffness_divisor = 1;            // the bond's S_n, S_t divided by this (2: grain_stalk_on_branch)
  double failure_bond_N = 0;               // hand formula of the failure force (header comment)
  std::string limited_by;                  // "tension" | "shear": which strength the hand formula reaches first
  double normal_stress_ratio_at_peak = 0;  // sigma / sigma_c of the bond at the peak record (the largest over bonds)
  double shear_stress_ratio_at_peak = 0;   // tau / tau_c (the largest over bonds)
  double measured_stiffness_N_m = 0, measured_stiffness_sd_N_m = 0;  // Table A4 row of the class (tensile)
  double measured_failure_N = 0, measured_failure_sd_N = 0;          // Table A5 (tensile) or A6 (shear)
  double centre_distance_m = 0;
  int bonds_broken = 0;
  long steps = 0;
  double time_step_s = 0;
  std::vector<std::string> warnings;
  nlohmann::json responses() const;
  nlohmann::json curve_json() const;  // {"displacement_m": clamp travel, "force_N": [...]}
};

// `effects`: the per-bond hook (bond_strength_scatter) acts on the junction's bonds (site index 0 for the grain's one
// bond, the plant's bond index for a structure junction's); `seed` their draws.
JunctionTestResult run_junction_test(const JunctionTestOptions& options, const PlantOptions& plant,
                                     const BondTable& bonds, const MaterialSet& materials, const RunOptions& run,
                                     const ActiveEffects& effects = {}, const ProgressObserver& progress = {});

// `ricecal sim junction-tensile` and `junction-shear` (kind "tensile" / "shear").
std::vector<std::string> junction_test_fields();
nlohmann::json junction_test_defaults(const std::string& kind);
nlohmann::json run_junction_test_settings(const std::string& kind, const nlohmann::json& settings,
                                          const ProgressObserver& progress);

}  // namespace ricecal::sims
