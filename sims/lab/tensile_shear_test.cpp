#include "sims/lab/tensile_shear.hpp"

#include <catch2/catch.hpp>

using namespace ricecal::sims;

namespace {
SampleTestResult run(const std::string& kind, const std::string& structure, double density_scale) {
  SampleTestOptions o = SampleTestOptions::article(kind);
  o.structure = structure;
  RunOptions r;
  r.density_scale = density_scale;
  return run_sample_test(o, PlantOptions::article(), BondTable::article(), MaterialSet::article(), r);
}
}  // namespace

TEST_CASE("Tensile test of a 40 mm rachis: stiffness S_n A/(N-1) (Eq 5) and failure sigma_c A", "[sims]") {
  const SampleTestResult r = run("tensile", "rachis", 1e6);
  CHECK(r.rings == 20);
  CHECK(r.free_bodies == 18);  // all but the two clamped end rings
  CHECK(r.loading_time_over_period > 20);
  CHECK(r.responses().at("loading_time_over_first_period") == r.loading_time_over_period);
  CHECK(r.stiffness_N_m == Approx(r.stiffness_bonds_N_m).epsilon(0.03));
  CHECK(r.failure_force_N == Approx(r.failure_bonds_N).epsilon(0.03));
  // The rachis bond disk equals the sphere, so Eq 5's A_v is the bonds' area.
  CHECK(r.stiffness_eq5_N_m == Approx(r.stiffness_bonds_N_m).epsilon(1e-12));
}

TEST_CASE("Tensile test of a 40 mm primary stalk: 100 rings in series give n A_B S_n/(N-1), not Eq 5's A_v S_n/(N-1)",
          "[sims]") {
  const SampleTestResult r = run("tensile", "primary_stalks", 1e8);
  CHECK(r.rings == 100);
  CHECK(r.stiffness_N_m == Approx(r.stiffness_bonds_N_m).epsilon(0.03));
  CHECK(r.failure_force_N == Approx(r.failure_bonds_N).epsilon(0.05));
  // With the article's bonded disk radius the model is ~4x stiffer than Eq 8 assumed.
  CHECK(r.stiffness_N_m / r.stiffness_eq5_N_m > 3);
}

TEST_CASE("Double shear of a 40 mm primary stalk: stiffness 2 n A_B S_t and failure 2 tau_c n A_B", "[sims]") {
  const SampleTestResult r = run("shear", "primary_stalks", 1e8);
  CHECK(r.stiffness_N_m == Approx(r.stiffness_bonds_N_m).epsilon(0.02));
  CHECK(r.failure_force_N == Approx(r.failure_bonds_N).epsilon(0.03));
  CHECK(r.bonds_broken == 26);  // both planes of 13 bonds
  // Every ring is held or moved by the blade: no inertia, so no first period to compare the loading with.
  CHECK(r.free_bodies == 0);
  CHECK(r.responses().at("loading_time_over_first_period").is_null());
  CHECK(r.curve_json().at("displacement_m").size() == r.force_N.size());
}
