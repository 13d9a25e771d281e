#pragma once
// Bond parameters from measurements: the article's Eqs 1-10 (Section 2.4.2)
// applied to Tables A1, A4, A5 and A6, set beside Table A7 with a verdict per
// row and, where they disagree, what the printed numbers imply.
//
//   Eq 3   k_n / k_tau = E / G = 2 (1 + mu)           (shear from the Poisson ratio)
//   Eq 5   k^i_n = A_v k_n / (N - 1)                  (N bonded particles/rings in series)
//   Eq 8   k_n = (N - 1) k^r_n / A_v                  (k^r_n: measured tensile stiffness, Table A4)
//   Eq 9   sigma_max = F^max_n / A_r                  (Table A5 over the real cross-section)
//   Eq 10  tau_max   = F^max_tau / A_r                (Table A6)
// A_v = the model's cross-section (ring: annulus between the ring circle -/+ the
// sphere diameter; chain: the sphere's disk); A_r = the real cross-section from
// Table A1's mean diameters; N = model particles (rings) in the tested sample.
#include "sims/plant/bond_classes.hpp"
#include "sims/plant/plant_options.hpp"

#include <nlohmann/json.hpp>

#include <array>
#include <string>
#include <vector>

namespace ricecal::sims {

// --- the laws (pure functions) -------------------------------------------
double shear_to_normal_ratio(double poisson_ratio);                                          // Eq 3: 1 / (2(1+mu))
double chain_stiffness(double kn_N_m3, double model_area_m2, int particles);                 // Eq 5
double normal_stiffness_per_area(double measured_N_m, double model_area_m2, int particles);  // Eq 8
double critical_stress(double max_force_N, double real_area_m2);                             // Eqs 9, 10

// The cross-section of one model member (a stalk, the rachis, a branch, a grain stalk).
struct MemberSection {
  std::string name;            // "primary_stalk", "rachis", ...
  double pitch_m = 0;          // particle/ring spacing along the member
  int particles_in_model = 0;  // particles (rings) of the whole member in the plant model
  double model_area_m2 = 0;    // A_v
  double sphere_area_m2 = 0;   // sum of the sphere disks in one cross-section (alternative reading of A_v)
  double real_area_m2 = 0;     // A_r from Table A1 means
};
std::vector<MemberSection> member_sections(const PlantOptions& plant, const nlohmann::json& table_a1_mean_mm);

struct Range {
  double lo = 0, hi = 0;
  double mid() const { return 0.5 * (lo + hi); }
};

// One quantity of one row: derived beside printed, with a verdict.
struct Comparison {
  Range derived;        // from Eqs 1-10 and Tables A1, A4-A6 (min..max of the measurements)
  Range printed;        // Table A7
  bool agrees = false;  // both bounds within the tolerance
  double ratio = 0;     // printed.mid / derived.mid
  std::string implied;  // what the printed numbers imply where they disagree
};

struct DerivationRow {
  std::string structure;  // Table A7 row
  std::string member;     // model member whose section is used
  int particles = 0;      // N in the tested sample
  double model_area_m2 = 0, real_area_m2 = 0;
  Comparison kn, ks, sigma_c, tau_c;
  double printed_kn_ks_ratio_lo = 0, printed_kn_ks_ratio_hi = 0;  // Table A7's own kn/ks vs 2(1+mu)
  bool printed_ratio_consistent = false;
  bool agrees() const { return kn.agrees && ks.agrees && sigma_c.agrees && tau_c.agrees; }
  std::string verdict() const;
};

struct Derivation {
  double poisson_ratio = 0;
  double tolerance = 0;
  std::vector<DerivationRow> rows;
};

// Runs the derivation on the data of article_defaults.json ("measurements",
// "derivation") for the plant's geometry.
Derivation derive_bond_parameters(const PlantOptions& plant = PlantOptions::article());
Derivation derive_bond_parameters(const PlantOptions& plant, const nlohmann::json& data);

std::string format_table(const Derivation& d);  // fixed-width text for the terminal
nlohmann::json to_json(const Derivation& d);

}  // namespace ricecal::sims
