// The junction tests of the four structure-structure junctions (junction_class): the cut, the runs against hand
// formulas written here from Potyondy & Cundall (2004) apart from junction_hand.cpp, the fast path's bonds, errors.
#include "sims/lab/junction.hpp"
#include "sims/lab/junction_hand.hpp"
#include "sims/lab/virtual_test.hpp"
#include "sims/plant/coarse_spike.hpp"
#include "sims/plant/coarse_stalk.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <cmath>
#include <numbers>

using namespace ricecal::sims;

namespace {
const char* const kClasses[] = {"primary_branches-rachis", "rachis-primary_stalk", "primary_stalks-secondary_stalks",
                                "secondary_stalks-tertiary_stalks"};

JunctionTestResult run(const std::string& cls, const std::string& kind, const BondTable& bonds, double speed_x = 1,
                       RunOptions r = {}) {
  JunctionTestOptions o = JunctionTestOptions::article(kind);
  o.junction_class = cls;
  o.speed_m_s *= speed_x;
  return run_junction_test(o, PlantOptions::article(), bonds, MaterialSet::article(), r);
}

// The article's bonds (Table A7) with the junction's strengths x `strength`: a smaller failure travel against the
// bond length, where the first-order formulas below hold to ~0.1 %.
BondTable weaker(const std::string& cls, double strength) {
  BondTable t = BondTable::article();
  BondParameters& p = t[*bond_class_from_name(cls)];
  p.critical_normal_stress_pa *= strength;
  p.critical_shear_stress_pa *= strength;
  return t;
}

// First order in the travel d, bonds at angle c_k = u . n_k to the motion: k_k = A (S_n c^2 + S_t s^2), bond k
// breaks at d_k = min(sigma_c / (S_n c), tau_c / (S_t s)); the peak is max_m d_(m) sum_{k >= m} k_(k).
struct FirstOrder {
  double k = 0, f = 0;
};
FirstOrder first_order(const JunctionGeometry& j, const BondParameters& p, const Eigen::Vector3d& u) {
  const double area = std::numbers::pi * p.radius_m * p.radius_m;
  std::vector<std::pair<double, double>> travel_k;
  FirstOrder out;
  for (const GeometryBond& b : j.geometry.bonds) {
    const Eigen::Vector3d n = (j.geometry.spheres[b.j].centre - j.geometry.spheres[b.i].centre).normalized();
    const double c = u.dot(n), s = std::sqrt(1 - c * c);
    const double k = area * (p.normal_stiffness_pa_per_m * c * c + p.shear_stiffness_pa_per_m * s * s);
    const double dt = c > 1e-9 ? p.critical_normal_stress_pa / (p.normal_stiffness_pa_per_m * c) : 1e9;
    const double ds = s > 1e-9 ? p.critical_shear_stress_pa / (p.shear_stiffness_pa_per_m * s) : 1e9;
    travel_k.push_back({std::min(dt, ds), k});
    out.k += k;
  }
  std::sort(travel_k.begin(), travel_k.end());
  double intact = out.k;
  for (const auto& [d, k] : travel_k) out.f = std::max(out.f, d * intact), intact -= k;
  return out;
}
}  // namespace

TEST_CASE("Each structure junction is cut from the threshing plant with every bond of its class between two pieces",
          "[sims]") {
  const PlantOptions p = PlantOptions::article();
  const PlantGeometry plant = build_plant(p);
  struct Expect {
    BondClass c;
    Part held, moved;
    int bonds;
  };
  for (const Expect& e : {Expect{BondClass::primary_branches_rachis, Part::rachis, Part::primary_branch, 1},
                          Expect{BondClass::rachis_primary_stalk, Part::primary_stalk, Part::rachis,
                                 p.primary_stalk.spheres_per_ring},
                          Expect{BondClass::primary_stalks_secondary_stalks, Part::secondary_stalk, Part::primary_stalk,
                                 p.primary_stalk.spheres_per_ring},
                          Expect{BondClass::secondary_stalks_tertiary_stalks, Part::tertiary_stalk,
                                 Part::secondary_stalk, p.secondary_stalk.spheres_per_ring}}) {
    INFO(name(e.c));
    const JunctionGeometry j = cut_junction(plant, e.c);
    REQUIRE(j.geometry.bodies.size() == 2);
    CHECK(j.geometry.bodies[0].part == e.held);
    CHECK(j.geometry.bodies[1].part == e.moved);
    CHECK(static_cast<int>(j.geometry.bonds.size()) == e.bonds);
    CHECK(j.plant_bonds.size() == j.geometry.bonds.size());
    for (const GeometryBond& b : j.geometry.bonds) {
      CHECK(b.bond_class == e.c);
      CHECK(j.geometry.spheres[b.i].body == 0);
      CHECK(j.geometry.spheres[b.j].body == 1);
    }
    for (const int k : j.plant_bonds) CHECK(plant.bonds[k].bond_class == e.c);
    CHECK(std::abs(j.axis.dot(j.across)) < 1e-12);
    // The three ring junctions are pulled along the stalk axis (z, Appendix A), the branch along its base bond.
    if (e.c != BondClass::primary_branches_rachis) CHECK(j.axis.z() == Approx(1.0).epsilon(1e-12));
  }
  // Appendix A's tangency: the rachis (d 2 mm) sits on the primary ring (circle 1.6 mm, spheres 0.4 mm) where
  // (r_s + r_r)^2 = R^2 + z^2, so every bond is 1.2 mm long.
  const JunctionGeometry r = cut_junction(plant, BondClass::rachis_primary_stalk);
  CHECK(r.centre_distance_m == Approx(0.5 * p.primary_stalk.sphere_diameter_m + 0.5 * p.rachis.sphere_diameter_m));
}

TEST_CASE("The structure junctions pulled and sheared meet the hand formulas of their bonds within 1 %", "[sims]") {
  for (const char* cls : kClasses)
    for (const char* kind : {"tensile", "shear"}) {
      const JunctionTestResult r = run(cls, kind, BondTable::article());
      INFO(cls << " " << kind);
      CHECK(r.junction_bonds == static_cast<int>(r.bonds_broken));
      CHECK(r.stiffness_N_m == Approx(r.stiffness_bond_N_m).epsilon(0.01));
      CHECK(r.failure_force_N == Approx(r.failure_bond_N).epsilon(0.01));
      CHECK(std::max(r.normal_stress_ratio_at_peak, r.shear_stress_ratio_at_peak) == Approx(1.0).epsilon(0.01));
      CHECK(r.measured_failure_N > 0);
    }
}

TEST_CASE(
    "The structure junctions in tension at small travel: k = sum A (S_n c^2 + S_t s^2) and the bonds' "
    "fibre-bundle peak, sum sigma_c A when they lie along the pull",
    "[sims]") {
  const PlantOptions p = PlantOptions::article();
  const PlantGeometry plant = build_plant(p);
  for (const char* cls : kClasses) {
    const BondTable t = weaker(cls, 0.2);
    const BondParameters& b = t[*bond_class_from_name(cls)];
    const JunctionGeometry j = cut_junction(plant, *bond_class_from_name(cls));
    const FirstOrder hand = first_order(j, b, j.axis);
    const JunctionTestResult r = run(cls, "tensile", t);
    INFO(cls);
    CHECK(r.stiffness_N_m == Approx(hand.k).epsilon(0.01));
    CHECK(r.failure_force_N == Approx(hand.f).epsilon(0.01));
    CHECK(r.initial_stiffness_bond_N_m == Approx(hand.k).epsilon(1e-9));
  }
  // The branch base: one bond along the pull.
  const BondTable t = weaker("primary_branches-rachis", 0.2);
  const BondParameters& b = t[BondClass::primary_branches_rachis];
  const double area = std::numbers::pi * b.radius_m * b.radius_m;
  const JunctionTestResult r = run("primary_branches-rachis", "tensile", t);
  CHECK(r.stiffness_N_m == Approx(b.normal_stiffness_pa_per_m * area).epsilon(0.005));
  CHECK(r.failure_force_N == Approx(b.critical_normal_stress_pa * area).epsilon(0.005));
  // The rachis on the primary ring: 13 bonds at one angle, cos = z / (r_s + r_r), break together in tension.
  const double R = 0.5 * p.primary_stalk.ring_circle_diameter_m, L = 0.5 * (p.primary_stalk.sphere_diameter_m +
                                                                              p.rachis.sphere_diameter_m);
  const double c = std::sqrt(L * L - R * R) / L, s2 = 1 - c * c;
  const BondTable tr = weaker("rachis-primary_stalk", 0.2);
  const BondParameters& q = tr[BondClass::rachis_primary_stalk];
  const double aq = std::numbers::pi * q.radius_m * q.radius_m, n = p.primary_stalk.spheres_per_ring;
  const double k = n * aq * (q.normal_stiffness_pa_per_m * c * c + q.shear_stiffness_pa_per_m * s2);
  const JunctionTestResult rr = run("rachis-primary_stalk", "tensile", tr);
  CHECK(rr.stiffness_N_m == Approx(k).epsilon(0.01));
  CHECK(rr.failure_force_N == Approx(k * q.critical_normal_stress_pa / (q.normal_stiffness_pa_per_m * c)).epsilon(0.01));
  CHECK(rr.bonds_at_peak == n);
  CHECK(rr.limited_by == "tension");
}

TEST_CASE(
    "A compliant structure junction moved millimetres (a turn of tens of degrees) still meets the large-travel hand "
    "curve within 1 %, at 100x the clamp speed too",
    "[sims]") {
  // kn, ks / 100: the junction stretches ~1 mm before it breaks, as the bonds fitted to Tables A4-A6 do.
  for (const char* cls : {"rachis-primary_stalk", "secondary_stalks-tertiary_stalks"})
    for (const char* kind : {"tensile", "shear"}) {
      BondTable t = BondTable::article();
      BondParameters& b = t[*bond_class_from_name(cls)];
      b.normal_stiffness_pa_per_m /= 100;
      b.shear_stiffness_pa_per_m /= 100;
      const JunctionTestResult r = run(cls, kind, t, 100);
      INFO(cls << " " << kind);
      CHECK(r.stiffness_N_m == Approx(r.stiffness_bond_N_m).epsilon(0.01));
      CHECK(r.failure_force_N == Approx(r.failure_bond_N).epsilon(0.01));
      const JunctionTestResult slow = run(cls, kind, t, 10);
      CHECK(r.failure_force_N == Approx(slow.failure_force_N).epsilon(0.01));
      CHECK(r.stiffness_N_m == Approx(slow.stiffness_N_m).epsilon(0.01));
    }
}

TEST_CASE("A junction whose bonds turn so far that its force falls before any bond breaks peaks where the hand curve "
          "does",
          "[sims]") {
  // Moved 1.1 mm across, the 16 stretched and sheared bonds of the secondary-tertiary node pass their largest
  // component along the motion while still intact (tau_c out of reach): the peak is no bond's break.
  BondTable t = BondTable::article();
  BondParameters& b = t[BondClass::secondary_stalks_tertiary_stalks];
  b.normal_stiffness_pa_per_m = 5e9, b.shear_stiffness_pa_per_m = 1.5e11;
  b.critical_normal_stress_pa = 36.07e6, b.critical_shear_stress_pa = 300e6;
  const JunctionTestResult r = run("secondary_stalks-tertiary_stalks", "shear", t, 100);
  CHECK(r.limited_by == "none");
  CHECK(r.bonds_at_peak == r.junction_bonds);
  CHECK(r.failure_force_N == Approx(r.failure_bond_N).epsilon(0.01));
  CHECK(r.stiffness_N_m == Approx(r.stiffness_bond_N_m).epsilon(0.01));
}

TEST_CASE("The threshing fast path keeps every structure junction's bonds as built (the same spheres, divisor 1)",
          "[sims]") {
  const PlantGeometry plant = build_plant(PlantOptions::article());
  CoarseStalkOptions stalk;
  stalk.rings_per_body = 64;
  stalk.bonded_rings_only = true;
  CoarseSpikeOptions spike;
  spike.branch_spheres_per_body = 8;
  spike.rachis_spheres_per_body = 7;
  spike.grain_stalk_on_branch = true;
  const CoarsePlant c = coarsen_spike(coarsen_stalks(plant, stalk), spike);
  for (const char* cls : kClasses) {
    const JunctionGeometry j = cut_junction(plant, *bond_class_from_name(cls));
    INFO(cls);
    int kept = 0;
    for (const int k : j.plant_bonds) {
      const int a = c.sphere_of_fine_sphere[plant.bonds[k].i], b = c.sphere_of_fine_sphere[plant.bonds[k].j];
      for (std::size_t m = 0; m < c.geometry.bonds.size(); ++m)
        if (c.geometry.bonds[m].i == std::min(a, b) && c.geometry.bonds[m].j == std::max(a, b)) {
          ++kept;
          CHECK(c.bond_stiffness_divisor[m] == 1.0);
          CHECK(c.geometry.bonds[m].bond_class == *bond_class_from_name(cls));
        }
    }
    CHECK(kept == static_cast<int>(j.plant_bonds.size()));
  }
}

TEST_CASE("The structure junction tests give the same numbers on one and two threads", "[sims]") {
  RunOptions two;
  two.threads = 2;
  const JunctionTestResult a = run("secondary_stalks-tertiary_stalks", "shear", BondTable::article(), 10);
  const JunctionTestResult b = run("secondary_stalks-tertiary_stalks", "shear", BondTable::article(), 10, two);
  CHECK(a.force_N == b.force_N);
}

TEST_CASE("A junction class that is not a junction, or the grain's fast-path divisor on a structure, is refused",
          "[sims]") {
  using Catch::Matchers::Contains;
  auto message = [](const nlohmann::json& s) {
    try {
      run_virtual_test("junction-tensile", s);
    } catch (const ricecal::Error& e) {
      return std::string(e.what());
    }
    return std::string("no error");
  };
  CHECK_THAT(message({{"junction", {{"junction_class", "rachis_primary"}}}}),
             Contains("sims.settings.283") && Contains("/junction/junction_class") && Contains("rachis-primary_stalk"));
  CHECK_THAT(message({{"junction", {{"junction_class", "rachis"}}}}),
             Contains("sims.settings.283") && Contains("`tensile` and `shear`"));
  CHECK_THAT(message({{"junction", {{"junction_class", "rachis-primary_stalk"}, {"grain_stalk_on_branch", true}}}}),
             Contains("sims.settings.284") && Contains("/junction/grain_stalk_on_branch"));
  const nlohmann::json r =
      run_virtual_test("junction-tensile", {{"junction", {{"junction_class", "primary_branches-rachis"}}}});
  CHECK(r.at("responses").at("junction_class") == "primary_branches-rachis");
  CHECK(r.at("responses").at("measured_stiffness_N_m").get<double>() == Approx(2120));  // Table A4
  CHECK(r.at("responses").at("measured_failure_N").get<double>() == Approx(5.58));      // Table A5
}
