#include "sims/lab/particle_factory.hpp"

#include "sims/error.hpp"

#include <catch2/catch.hpp>

using namespace ricecal::sims;

namespace {
// A sphere of 2 mm and a 3-sphere rod (1 mm spheres, 1 mm apart).
std::vector<ParticleShape> shapes() {
  ParticleShape ball{{Eigen::Vector3d::Zero()}, {1e-3}};
  ParticleShape rod{{Eigen::Vector3d(-1e-3, 0, 0), Eigen::Vector3d::Zero(), Eigen::Vector3d(1e-3, 0, 0)},
                    {0.5e-3, 0.5e-3, 0.5e-3}};
  return {ball, rod};
}
FillRegion box() {
  FillRegion r;
  r.lo = Eigen::Vector3d(-0.01, -0.005, 0.02);
  r.hi = Eigen::Vector3d(0.01, 0.005, 0.04);
  return r;
}
bool inside(const std::vector<ParticleShape>& s, const std::vector<Placement>& p, const FillRegion& r) {
  for (const auto& q : p)
    for (std::size_t i = 0; i < s[q.shape].centres.size(); ++i)
      if (!r.contains(q.position + q.orientation * s[q.shape].centres[i], s[q.shape].radii_m[i] * (1 - 1e-9)))
        return false;
  return true;
}
}  // namespace

TEST_CASE("The particle factory places the requested particles inside the region without overlaps", "[sims]") {
  const auto s = shapes();
  FactoryOptions o;
  o.seed = 7;
  const auto p = factory_fill(s, {60, 40}, box(), o);
  REQUIRE(p.size() == 100);
  int rods = 0;
  for (const auto& q : p) rods += q.shape;
  CHECK(rods == 40);
  CHECK_FALSE(placements_overlap(s, p));
  CHECK(inside(s, p, box()));
  // The overlap check itself can fail: two balls 1 mm apart overlap.
  CHECK(placements_overlap(s, {{0, Eigen::Vector3d::Zero(), Eigen::Quaterniond::Identity()},
                               {0, Eigen::Vector3d(1e-3, 0, 0), Eigen::Quaterniond::Identity()}}));
  FillRegion tube;  // and the cylinder region
  tube.cylinder_radius_m = 0.006;
  tube.lo.z() = 0;
  tube.hi.z() = 0.03;
  const auto c = factory_fill(s, {50, 0}, tube, o);
  CHECK_FALSE(placements_overlap(s, c));
  CHECK(inside(s, c, tube));
}

TEST_CASE("The particle factory is a pure function of its seed", "[sims]") {
  const auto s = shapes();
  FactoryOptions a, b;
  a.seed = b.seed = 11;
  const auto p = factory_fill(s, {30, 30}, box(), a), q = factory_fill(s, {30, 30}, box(), b);
  REQUIRE(p.size() == q.size());
  bool same = true;
  for (std::size_t i = 0; i < p.size(); ++i)
    same = same && p[i].shape == q[i].shape && p[i].position == q[i].position &&
           p[i].orientation.coeffs() == q[i].orientation.coeffs();
  CHECK(same);
  b.seed = 12;
  const auto r = factory_fill(s, {30, 30}, box(), b);
  CHECK((r[0].position - p[0].position).norm() > 1e-6);
}

TEST_CASE("A factory region too small for the particles is an error naming the fill", "[sims]") {
  FactoryOptions o;
  o.attempts_per_particle = 200;
  FillRegion tiny = box();
  tiny.hi.z() = tiny.lo.z() + 0.0015;  // lower than a 2 mm ball
  try {
    factory_fill(shapes(), {1, 0}, tiny, o);
    FAIL("no error");
  } catch (const Error& e) {
    CHECK_THAT(e.what(), Catch::Contains("sims.run.392") && Catch::Contains("/stack/fill"));
  }
}

TEST_CASE("The packed fill lays rods along y in non-overlapping cells, layer over layer", "[sims]") {
  const auto s = shapes();
  FillRegion r = box();
  r.lo.z() = 0;
  const auto p = packed_fill(s, {20, 20}, r, 3, false, "/stack/box_length_m");
  REQUIRE(p.size() == 40);
  CHECK_FALSE(placements_overlap(s, p));
  for (const auto& q : p)
    if (q.shape == 1) CHECK(std::abs((q.orientation * Eigen::Vector3d::UnitX()).y()) == Approx(1.0).epsilon(1e-12));
}
