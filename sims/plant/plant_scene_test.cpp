#include "sims/plant/plant_scene.hpp"

#include <catch2/catch.hpp>

using namespace ricecal::sims;

TEST_CASE("The plant's scene has every sphere where the geometry puts it, clumps for rings and grains, and all bonds",
          "[sims]") {
  const PlantGeometry g = build_plant();
  ricecal::core::Scene scene;
  const SceneMaterials m = add_materials(scene, MaterialSet::article());
  const PlacedGeometry placed = add_geometry(scene, g, BondTable::article(), m);
  CHECK(scene.sphere_count() == static_cast<int>(g.spheres.size()));
  CHECK(scene.bond_count() == static_cast<int>(g.bonds.size()));
  CHECK(scene.clump_count() == 384 + 502 + 607 + 68);
  double worst = 0;
  for (std::size_t i = 0; i < g.spheres.size(); ++i) {
    const auto& s = scene.spheres()[placed.sphere[i]];
    worst = std::max(worst, (s.position - g.spheres[i].centre).norm());
    CHECK(s.radius_m == g.spheres[i].radius_m);
  }
  CHECK(worst < 1e-12);
  // The bond parameters are those of the bond's class.
  for (std::size_t b = 0; b < g.bonds.size(); ++b) {
    const auto& p = scene.bonds()[placed.bond[b]].parameters;
    CHECK(p.normal_stiffness_pa_per_m == BondTable::article()[g.bonds[b].bond_class].normal_stiffness_pa_per_m);
  }
}
