#pragma once
// Tensile and shear tests of a sample of one member structure (Section 2.3:
// 40 mm samples), closing the loop on the bond derivation (Eqs 1-10).
//
// Tensile: the sample (rings or a chain along z) is held by its end rings;
// the bottom one is fixed, the top one moves up at the clamp speed. The
// interior is free. Responses: the slope of force vs clamp travel (the
// sample's stiffness) and the maximum force (failure), set beside
//   Eq 5 with A_v:        k = A_v S_n / (N - 1)      (what Eq 8 assumes)
//   the model's bonds:    k = n A_B S_n / (N - 1)    (n bonds of disk area A_B per ring pair)
//   Eq 9 with A_r:        F = sigma_c A_r            (what Eq 9 assumes)
//   the model's bonds:    F = sigma_c n A_B          (uniform tension of one ring pair)
// Shear (double shear, as a blade through the slit of the plate): the rings
// under the blade move down at the blade speed, the rest are held; the bonds
// of the two shear planes carry the load. Responses: stiffness and maximum
// force beside Eq 10 (F = tau_c A_r) and the model's 2 tau_c n A_B.
#include "sims/lab/test_options.hpp"
#include "sims/plant/bond_classes.hpp"
#include "sims/plant/material_set.hpp"
#include "sims/plant/plant_options.hpp"

#include <nlohmann/json.hpp>

#include <string>
#include <vector>

namespace ricecal::sims {

struct SampleTestResult {
  std::vector<double> travel_m, force_N;  // the force-travel curve
  double stiffness_N_m = 0;               // least-squares slope between 10 % and 50 % of the peak force
  double failure_force_N = 0;             // maximum force
  double stiffness_eq5_N_m = 0;           // A_v S_n / (N-1)   (tensile) | 0 (shear)
  double stiffness_bonds_N_m = 0;         // n A_B S_n / (N-1) (tensile) | 2 n A_B S_t / thickness-free estimate (shear)
  double failure_eq_N = 0;                // sigma_c A_r (Eq 9) or tau_c A_r (Eq 10)
  double failure_bonds_N = 0;             // sigma_c n A_B or 2 tau_c n A_B
  double measured_stiffness_N_m = 0;      // Table A4 mean (tensile)
  double measured_failure_N = 0;          // Table A5 / A6 mean
  double loading_time_over_period =
      0;  // time to the expected failure / first axial period (tensile; >> 1 when quasi-static)
  int rings = 0, bonds_broken = 0;
  long steps = 0;
  double time_step_s = 0;
  std::vector<std::string> warnings;
  nlohmann::json responses() const;
};

SampleTestResult run_sample_test(const SampleTestOptions& options, const PlantOptions& plant, const BondTable& bonds,
                                 const MaterialSet& materials, const RunOptions& run);

}  // namespace ricecal::sims
