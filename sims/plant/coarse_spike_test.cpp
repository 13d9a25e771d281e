#include "sims/plant/coarse_spike.hpp"

#include "sims/plant/plant_scene.hpp"

#include <catch2/catch.hpp>

#include <algorithm>
#include <map>
#include <numbers>

using namespace ricecal::sims;
namespace core = ricecal::core;

namespace {
CoarsePlant coarse_stalk_plant() {
  CoarseStalkOptions o;
  o.rings_per_body = 32;
  o.base_rings = 5;
  return coarsen_stalks(build_plant(), o);
}
CoarseSpikeOptions fast_spike() {
  CoarseSpikeOptions s;
  s.branch_spheres_per_body = 8;
  s.rachis_spheres_per_body = 7;
  s.grain_stalk_on_branch = true;
  s.twist_inertia_scale = 100;
  return s;
}
// Total mass and the mass of one part in a scene built from the plant.
struct Masses {
  double total = 0;
  std::map<Part, double> of;
};
Masses masses(const CoarsePlant& plant) {
  core::Scene scene;
  const SceneMaterials mats = add_materials(scene, MaterialSet::article());
  const PlacedGeometry placed = add_geometry(scene, plant, BondTable::article(), mats);
  Masses m;
  for (std::size_t b = 0; b < plant.geometry.bodies.size(); ++b) {
    const GeometryBody& body = plant.geometry.bodies[b];
    double mb;
    if (placed.clump[b] >= 0) {
      mb = scene.clumps()[placed.clump[b]].shape.mass_kg;
    } else {
      const auto& s = scene.spheres()[placed.sphere[body.first_sphere]];
      mb = scene.materials()[s.material].density_kg_m3 * 4.0 / 3.0 * std::numbers::pi * s.radius_m * s.radius_m *
           s.radius_m;
    }
    m.total += mb;
    m.of[body.part] += mb;
  }
  return m;
}
}  // namespace

TEST_CASE("The coarse spike makes rigid branch and rachis segments and puts each grain stalk on its branch", "[sims]") {
  const CoarsePlant in = coarse_stalk_plant();
  const CoarsePlant c = coarsen_spike(in, fast_spike());
  const PlantGeometry& g = c.geometry;
  // Every sphere kept at the same place.
  REQUIRE(g.spheres.size() == in.geometry.spheres.size());
  const PlantGeometry fine = build_plant();
  for (std::size_t s = 0; s < fine.spheres.size(); ++s) {
    CHECK((g.spheres[c.sphere_of_fine_sphere[s]].centre - fine.spheres[s].centre).norm() == 0.0);
    CHECK(g.spheres[c.sphere_of_fine_sphere[s]].radius_m == fine.spheres[s].radius_m);
  }
  // 10 branches of 64 spheres -> 8 segments each; 42 rachis spheres -> 6 segments of 7; no grain-stalk bodies left.
  CHECK(g.body_count(Part::primary_branch) == 80);
  CHECK(g.body_count(Part::rachis) == 6);
  CHECK(g.body_count(Part::grain_stalk) == 0);
  CHECK(g.body_count(Part::grain) == 68);
  CHECK(g.sphere_count(Part::primary_branch) == 640 + 68);  // the grain stalks ride on their branch segments
  CHECK(g.body_count(Part::primary_stalk) == in.geometry.body_count(Part::primary_stalk));
  // Bonds: 7 joints per branch, 5 rachis joints, one grain bond per grain; nodes and stalk bonds unchanged.
  CHECK(g.bond_count(BondClass::primary_branches) == 70);
  CHECK(g.bond_count(BondClass::rachis) == 5);
  CHECK(g.bond_count(BondClass::grain_stalk) == 68);
  for (BondClass k : {BondClass::primary_branches_rachis, BondClass::rachis_primary_stalk, BondClass::primary_stalks,
                      BondClass::secondary_stalks, BondClass::tertiary_stalks,
                      BondClass::primary_stalks_secondary_stalks, BondClass::secondary_stalks_tertiary_stalks})
    CHECK(g.bond_count(k) == in.geometry.bond_count(k));
  // Stiffness divisors: k bond layers in series per joint, 2 for the grain bond, the coarse stalk's unchanged.
  std::map<BondClass, std::vector<double>> divisors;
  for (std::size_t k = 0; k < g.bonds.size(); ++k)
    divisors[g.bonds[k].bond_class].push_back(c.bond_stiffness_divisor[k]);
  for (double d : divisors[BondClass::primary_branches]) CHECK(d == 8.0);
  for (double d : divisors[BondClass::rachis]) CHECK(d == 7.0);
  for (double d : divisors[BondClass::grain_stalk]) CHECK(d == 2.0);
  for (double d : divisors[BondClass::primary_branches_rachis]) CHECK(d == 1.0);
  for (double d : divisors[BondClass::rachis_primary_stalk]) CHECK(d == 1.0);
  // Each kept grain bond joins a grain to a branch segment (the grain stalk's sphere on it).
  for (const GeometryBond& b : g.bonds)
    if (b.bond_class == BondClass::grain_stalk) {
      const Part a = g.part_of_sphere(b.i), z = g.part_of_sphere(b.j);
      CHECK(((a == Part::grain && z == Part::primary_branch) || (a == Part::primary_branch && z == Part::grain)));
    }
}

TEST_CASE("The coarse spike keeps every part's mass and scales only the smallest moment of elongated bodies",
          "[sims]") {
  const CoarsePlant in = coarse_stalk_plant();
  CoarseSpikeOptions plain = fast_spike();
  plain.twist_inertia_scale = 1;
  const Masses a = masses(in), b = masses(coarsen_spike(in, plain));
  // Segments' masses come from one-sphere templates integrated on core's grid: within 0.5 % of the exact spheres.
  CHECK(b.total == Approx(a.total).epsilon(5e-3));
  CHECK(b.of.at(Part::rachis) == Approx(a.of.at(Part::rachis)).epsilon(5e-3));
  CHECK(b.of.at(Part::primary_branch) ==
        Approx(a.of.at(Part::primary_branch) + a.of.at(Part::grain_stalk)).epsilon(5e-3));
  CHECK(b.of.at(Part::grain) == Approx(a.of.at(Part::grain)).epsilon(1e-12));

  // Twist scale: the smallest principal moment x 100 capped at the middle one; mass and the other two unchanged.
  const CoarsePlant p1 = coarsen_spike(in, plain), p100 = coarsen_spike(in, fast_spike());
  core::Scene s1, s100;
  const PlacedGeometry g1 = add_geometry(s1, p1, BondTable::article(), add_materials(s1, MaterialSet::article()));
  const PlacedGeometry g100 =
      add_geometry(s100, p100, BondTable::article(), add_materials(s100, MaterialSet::article()));
  int scaled = 0, capped = 0;
  for (std::size_t body = 0; body < p1.geometry.bodies.size(); ++body) {
    if (g1.clump[body] < 0) continue;
    const auto& c1 = s1.clumps()[g1.clump[body]].shape;
    const auto& c100 = s100.clumps()[g100.clump[body]].shape;
    CHECK(c100.mass_kg == c1.mass_kg);
    CHECK(c100.principal_inertia(1) == c1.principal_inertia(1));
    CHECK(c100.principal_inertia(2) == c1.principal_inertia(2));
    const Part part = p1.geometry.bodies[body].part;
    if (part == Part::grain) {
      CHECK(c100.principal_inertia(0) == c1.principal_inertia(0));  // grains are not elongated bodies of the option
      continue;
    }
    CHECK(c100.principal_inertia(0) ==
          Approx(std::min(100 * c1.principal_inertia(0), c1.principal_inertia(1))).epsilon(1e-12));
    scaled += c100.principal_inertia(0) > 1.5 * c1.principal_inertia(0) ? 1 : 0;
    capped += c100.principal_inertia(0) == c1.principal_inertia(1) ? 1 : 0;
  }
  CHECK(scaled >= 80 + 6);  // at least every branch and rachis segment
  CHECK(capped > 0);
}

TEST_CASE("Coarse-spike settings below 1 are errors naming the field", "[sims]") {
  CoarseSpikeOptions o;
  o.branch_spheres_per_body = 0;
  CHECK_THROWS_WITH(coarsen_spike(coarse_stalk_plant(), o), Catch::Contains("/threshing/branch_spheres_per_body"));
  o = CoarseSpikeOptions{};
  o.twist_inertia_scale = 0.5;
  CHECK_THROWS_WITH(coarsen_spike(coarse_stalk_plant(), o), Catch::Contains("/threshing/twist_inertia_scale"));
}
