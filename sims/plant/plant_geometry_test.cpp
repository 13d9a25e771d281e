#include "sims/plant/plant_geometry.hpp"

#include <catch2/catch.hpp>

#include <cmath>
#include <map>
#include <numbers>
#include <set>
#include <unordered_map>

using namespace ricecal::sims;
using Eigen::Vector3d;

namespace {
const PlantGeometry& plant() {
  static const PlantGeometry g = build_plant();
  return g;
}

// Pairs of spheres of different bodies closer than the sum of their radii (a
// uniform grid; cell = largest diameter).
std::vector<std::pair<int, int>> overlaps(const PlantGeometry& g, double tol) {
  double rmax = 0;
  for (const auto& s : g.spheres) rmax = std::max(rmax, s.radius_m);
  const double cell = 2 * rmax;
  auto key = [&](const Vector3d& x) {
    return std::array<long, 3>{std::lround(std::floor(x.x() / cell)), std::lround(std::floor(x.y() / cell)),
                               std::lround(std::floor(x.z() / cell))};
  };
  std::map<std::array<long, 3>, std::vector<int>> grid;
  for (int i = 0; i < static_cast<int>(g.spheres.size()); ++i) grid[key(g.spheres[i].centre)].push_back(i);
  std::vector<std::pair<int, int>> out;
  for (int i = 0; i < static_cast<int>(g.spheres.size()); ++i) {
    const auto k = key(g.spheres[i].centre);
    for (long dx = -1; dx <= 1; ++dx)
      for (long dy = -1; dy <= 1; ++dy)
        for (long dz = -1; dz <= 1; ++dz) {
          auto it = grid.find({k[0] + dx, k[1] + dy, k[2] + dz});
          if (it == grid.end()) continue;
          for (int j : it->second) {
            if (j <= i || g.spheres[i].body == g.spheres[j].body) continue;
            const double d = (g.spheres[i].centre - g.spheres[j].centre).norm();
            if (d < g.spheres[i].radius_m + g.spheres[j].radius_m - tol) out.emplace_back(i, j);
          }
        }
  }
  return out;
}
}  // namespace

TEST_CASE("The article's plant has 384, 502 and 607 rings of 18, 16 and 13 spheres", "[sims]") {
  const auto& g = plant();
  CHECK(g.body_count(Part::tertiary_stalk) == 384);
  CHECK(g.body_count(Part::secondary_stalk) == 502);
  CHECK(g.body_count(Part::primary_stalk) == 607);
  CHECK(g.sphere_count(Part::tertiary_stalk) == 384 * 18);
  CHECK(g.sphere_count(Part::secondary_stalk) == 502 * 16);
  CHECK(g.sphere_count(Part::primary_stalk) == 607 * 13);
  for (int b : g.bodies_of(Part::primary_stalk)) {
    const auto& body = g.bodies[b];
    for (int s = body.first_sphere; s < body.first_sphere + body.sphere_count; ++s) {
      CHECK(g.spheres[s].radius_m == Approx(0.2e-3));
      CHECK(std::hypot(g.spheres[s].centre.x(), g.spheres[s].centre.y()) == Approx(0.8e-3));
    }
  }
}

TEST_CASE("Ring spheres have the article's sizes and circles: 0.6 mm on 3.4 mm, 0.5 mm on 2.5 mm", "[sims]") {
  const auto& g = plant();
  const auto& t = g.bodies[g.bodies_of(Part::tertiary_stalk).front()];
  CHECK(g.spheres[t.first_sphere].radius_m == Approx(0.3e-3));
  CHECK(g.spheres[t.first_sphere].centre.head<2>().norm() == Approx(1.7e-3));
  CHECK(g.spheres[t.first_sphere].centre.z() == Approx(0.0).margin(1e-15));  // Appendix A origin
  const auto& s = g.bodies[g.bodies_of(Part::secondary_stalk).front()];
  CHECK(g.spheres[s.first_sphere].radius_m == Approx(0.25e-3));
  CHECK(g.spheres[s.first_sphere].centre.head<2>().norm() == Approx(1.25e-3));
  // Eq A2: the secondary stalk starts at 2 N_S3 R_S3 = 384 x 0.6 mm.
  CHECK(g.spheres[s.first_sphere].centre.z() == Approx(384 * 0.6e-3).epsilon(1e-12));
}

// The article prints "80 grains" but also 8 side branches x 7 + 2 top branches
// x 6 = 68 (Section 2.4.1, Eq A19 puts the 12 top grains on the two top
// branches' outer sides). The builder follows the per-branch counts; set
// grain.per_top_branch = 12 for 80.
TEST_CASE("The spike has a 42-sphere rachis, 10 branches and 8 x 7 + 2 x 6 five-sphere grains on grain stalks",
          "[sims]") {
  const auto& g = plant();
  CHECK(g.body_count(Part::rachis) == 42);
  CHECK(g.spheres[g.bodies[g.bodies_of(Part::rachis).front()].first_sphere].radius_m == Approx(1.0e-3));
  CHECK(g.body_count(Part::grain_stalk) == 68);
  CHECK(g.spheres[g.bodies[g.bodies_of(Part::grain_stalk).front()].first_sphere].radius_m == Approx(0.25e-3));
  CHECK(g.body_count(Part::grain) == 68);
  CHECK(g.sphere_count(Part::grain) == 68 * 5);
  CHECK(PlantOptions::article().grains() == 68);
  std::set<int> branches;
  std::map<int, int> grains_per_branch;
  for (const auto& b : g.bodies) {
    if (b.part == Part::primary_branch) branches.insert(b.branch);
    if (b.part == Part::grain) ++grains_per_branch[b.branch];
  }
  CHECK(branches.size() == 10);
  int sevens = 0, sixes = 0;
  for (auto [branch, n] : grains_per_branch) (n == 7 ? sevens : n == 6 ? sixes : n) += 1;
  CHECK(sevens == 8);
  CHECK(sixes == 2);
  // Grain clump: 2 x 2.5, 2 x 3.5 and 1 x 4 mm spheres.
  const auto& grain = g.bodies[g.bodies_of(Part::grain).front()];
  std::multiset<long> diam_um;
  for (int s = grain.first_sphere; s < grain.first_sphere + 5; ++s)
    diam_um.insert(std::lround(2e6 * g.spheres[s].radius_m));
  CHECK(diam_um == std::multiset<long>{2500, 2500, 3500, 3500, 4000});
}

TEST_CASE("Each bond class of Table A7 joins the parts it names", "[sims]") {
  const auto& g = plant();
  CHECK(g.bond_count(BondClass::tertiary_stalks) == 383 * 18);
  CHECK(g.bond_count(BondClass::secondary_stalks) == 501 * 16);
  CHECK(g.bond_count(BondClass::primary_stalks) == 606 * 13);
  CHECK(g.bond_count(BondClass::secondary_stalks_tertiary_stalks) == 16);
  CHECK(g.bond_count(BondClass::primary_stalks_secondary_stalks) == 13);
  CHECK(g.bond_count(BondClass::rachis_primary_stalk) == 13);
  CHECK(g.bond_count(BondClass::rachis) == 41);
  CHECK(g.bond_count(BondClass::primary_branches) == 10 * 63);
  CHECK(g.bond_count(BondClass::primary_branches_rachis) == 10);
  CHECK(g.bond_count(BondClass::grain_stalk) == 2 * 68);  // grain stalk to branch and to grain
  using P = Part;
  const std::map<BondClass, std::set<std::pair<P, P>>> allowed{
      {BondClass::tertiary_stalks, {{P::tertiary_stalk, P::tertiary_stalk}}},
      {BondClass::secondary_stalks, {{P::secondary_stalk, P::secondary_stalk}}},
      {BondClass::primary_stalks, {{P::primary_stalk, P::primary_stalk}}},
      {BondClass::secondary_stalks_tertiary_stalks, {{P::tertiary_stalk, P::secondary_stalk}}},
      {BondClass::primary_stalks_secondary_stalks, {{P::secondary_stalk, P::primary_stalk}}},
      {BondClass::rachis_primary_stalk, {{P::primary_stalk, P::rachis}}},
      {BondClass::rachis, {{P::rachis, P::rachis}}},
      {BondClass::primary_branches, {{P::primary_branch, P::primary_branch}}},
      {BondClass::primary_branches_rachis, {{P::rachis, P::primary_branch}}},
      {BondClass::grain_stalk, {{P::primary_branch, P::grain_stalk}, {P::grain_stalk, P::grain}}}};
  for (const auto& b : g.bonds) {
    P a = g.part_of_sphere(b.i), c = g.part_of_sphere(b.j);
    if (static_cast<int>(a) > static_cast<int>(c)) std::swap(a, c);
    INFO(name(b.bond_class) << ": " << name(a) << "-" << name(c));
    CHECK(allowed.at(b.bond_class).count({a, c}) == 1);
    CHECK(g.spheres[b.i].body != g.spheres[b.j].body);
  }
}

TEST_CASE("No two spheres of different bodies overlap in the article's plant", "[sims]") {
  const auto bad = overlaps(plant(), 1e-9);
  INFO(bad.size() << " overlaps; first " << (bad.empty() ? -1 : bad[0].first) << "-"
                  << (bad.empty() ? -1 : bad[0].second));
  CHECK(bad.empty());
}

TEST_CASE("Bonded spheres are tangent or close: no bond spans a gap wider than the spheres' radii", "[sims]") {
  const auto& g = plant();
  for (const auto& b : g.bonds) {
    const auto& s = g.spheres[b.i];
    const auto& t = g.spheres[b.j];
    const double gap = (s.centre - t.centre).norm() - s.radius_m - t.radius_m;
    INFO(name(b.bond_class) << " gap " << gap);
    CHECK(gap > -1e-9);
    CHECK(gap < s.radius_m + t.radius_m);
  }
}

TEST_CASE("Side branches leave the rachis at alpha and grains their branch at beta", "[sims]") {
  PlantOptions o = PlantOptions::article();
  o.primary_branch.alpha_deg = 40;
  o.grain.beta_deg = 50;
  const PlantGeometry g = build_plant(o);
  // Branch 0: first two spheres give its direction.
  std::vector<int> b0;
  for (const auto& b : g.bodies)
    if (b.part == Part::primary_branch && b.branch == 0) b0.push_back(b.first_sphere);
  const Vector3d dir = (g.spheres[b0[1]].centre - g.spheres[b0[0]].centre).normalized();
  CHECK(std::acos(dir.z()) * 180 / std::numbers::pi == Approx(40).epsilon(1e-9));
  for (const auto& b : g.bodies)
    if (b.part == Part::grain && b.branch == 0) {
      const Vector3d u = (g.spheres[b.first_sphere + 1].centre - g.spheres[b.first_sphere].centre).normalized();
      CHECK(std::acos(u.dot(dir)) * 180 / std::numbers::pi == Approx(50).epsilon(1e-9));
    }
  // Successive pairs are turned by the stagger angle (90 deg).
  std::vector<int> b2;
  for (const auto& b : g.bodies)
    if (b.part == Part::primary_branch && b.branch == 2 && b.index_in_part < 2) b2.push_back(b.first_sphere);
  const Vector3d dir2 = (g.spheres[b2[1]].centre - g.spheres[b2[0]].centre).normalized();
  CHECK(dir.head<2>().normalized().dot(dir2.head<2>().normalized()) == Approx(0).margin(1e-12));
}

TEST_CASE("A stalk segment of 375 primary rings is 150 mm long with 374 x 13 bonds", "[sims]") {
  const auto& s = PlantOptions::article().primary_stalk;
  const PlantGeometry g = build_stalk_segment(s, 375, BondClass::primary_stalks, Part::primary_stalk, Vector3d::Zero(),
                                              Vector3d::UnitX(), Vector3d::UnitZ());
  CHECK(g.bodies.size() == 375);
  CHECK(g.bonds.size() == 374 * 13);
  CHECK(375 * s.pitch_m() == Approx(0.150));
  const double x_last = g.spheres.back().centre.x();
  CHECK(x_last == Approx(374 * 0.4e-3));
  for (const auto& sp : g.spheres) CHECK(std::hypot(sp.centre.y(), sp.centre.z()) == Approx(0.8e-3));
}

TEST_CASE("Eighty grains when each top branch carries 12", "[sims]") {
  PlantOptions o = PlantOptions::article();
  o.grain.per_top_branch = 12;
  o.grain.top_step_branch_spheres = 4;
  CHECK(build_plant(o).body_count(Part::grain) == 80);
}

TEST_CASE("A ring count that does not fit the stalk length is refused with the fix", "[sims]") {
  PlantOptions o = PlantOptions::article();
  o.primary_stalk.rings = 600;
  try {
    build_plant(o);
    FAIL("no error");
  } catch (const Error& e) {
    CHECK(e.id() == "sims.settings.121");
    CHECK(e.path() == "/plant/primary_stalk/rings");
    CHECK(std::string(e.what()).find("set rings to 607") != std::string::npos);
  }
}

TEST_CASE("Plant settings from JSON change only the keys given and refuse unknown ones", "[sims]") {
  const auto j = nlohmann::json::parse(R"({"primary_branch": {"alpha_deg": 35}, "grain": {"beta_deg": 40}})");
  const PlantOptions o = plant_options_from_json(j, "/plant");
  CHECK(o.primary_branch.alpha_deg == 35);
  CHECK(o.grain.beta_deg == 40);
  CHECK(o.primary_stalk.rings == 607);
  CHECK_THROWS_WITH(
      plant_options_from_json(nlohmann::json::parse(R"({"rachis": {"spheres": 42, "colour": 1}})"), "/plant"),
      Catch::Contains("/plant/rachis/colour") && Catch::Contains("unknown key"));
  CHECK_THROWS_WITH(plant_options_from_json(nlohmann::json::parse(R"({"rachis": {"spheres": "many"}})"), "/plant"),
                    Catch::Contains("sims.settings.103") && Catch::Contains("/plant/rachis/spheres"));
  PlantOptions neg = PlantOptions::article();
  neg.grain.beta_deg = -5;
  const auto problems = neg.validate();
  REQUIRE(problems.size() == 1);
  CHECK(problems[0].path == "/plant/grain/beta_deg");
}

TEST_CASE("Multi-sphere bodies share shapes: 3 ring shapes and one grain shape place every sphere", "[sims]") {
  const auto& g = plant();
  CHECK(g.shapes.size() == 4);
  for (const auto& b : g.bodies) {
    if (b.shape < 0) {
      CHECK(b.sphere_count == 1);
      continue;
    }
    const auto& sh = g.shapes[b.shape];
    REQUIRE(static_cast<int>(sh.centres.size()) == b.sphere_count);
    for (int i = 0; i < b.sphere_count; ++i) {
      const Vector3d x = b.origin + b.rotation * sh.centres[i];
      CHECK((x - g.spheres[b.first_sphere + i].centre).norm() < 1e-15);
    }
    CHECK((b.rotation.transpose() * b.rotation - Eigen::Matrix3d::Identity()).norm() < 1e-12);
    CHECK(b.rotation.determinant() == Approx(1.0));
  }
}

TEST_CASE("A coarse stalk segment keeps the spheres and bonds only the ring pairs across its bodies", "[sims]") {
  const auto& s = PlantOptions::article().primary_stalk;
  const PlantGeometry fine = build_stalk_segment(s, 30, BondClass::primary_stalks, Part::primary_stalk);
  const PlantGeometry coarse = build_coarse_stalk_segment(s, 30, 5, BondClass::primary_stalks, Part::primary_stalk);
  REQUIRE(coarse.spheres.size() == fine.spheres.size());
  for (std::size_t i = 0; i < fine.spheres.size(); ++i)
    CHECK((coarse.spheres[i].centre - fine.spheres[i].centre).norm() < 1e-15);
  CHECK(coarse.bodies.size() == 6);
  CHECK(coarse.bonds.size() == 5 * 13);
  BondParameters b;
  b.normal_stiffness_pa_per_m = 10, b.shear_stiffness_pa_per_m = 5, b.critical_normal_stress_pa = 3, b.radius_m = 1;
  CHECK(coarse_bond(b, 5).normal_stiffness_pa_per_m == 2);
  CHECK(coarse_bond(b, 5).critical_normal_stress_pa == 3);
  CHECK_THROWS_WITH(build_coarse_stalk_segment(s, 30, 7, BondClass::primary_stalks, Part::primary_stalk),
                    Catch::Contains("divisor"));
}

TEST_CASE("The plant's size counted from its settings is what build_plant makes", "[sims]") {
  std::vector<PlantOptions> plants(4, PlantOptions::article());
  plants[1].grain.per_top_branch = 12;  // more grains on the top branches
  plants[1].grain.top_step_branch_spheres = 4;
  plants[2].primary_branch.top_branches = 0;  // no top branches, fewer side branches
  plants[2].primary_branch.side_branches = 6;
  plants[3].secondary_stalk.spheres_per_ring = 20;  // nodes bond the smaller ring's spheres
  plants[3].rachis.spheres = 50;
  for (const auto& o : plants) {
    const PlantGeometry g = build_plant(o);
    const PlantSize n = plant_size(o);
    CHECK(n.spheres == static_cast<double>(g.spheres.size()));
    CHECK(n.bonds == static_cast<double>(g.bonds.size()));
  }
  // 502 rings of 16 spheres: more than 607 of 13 or 384 of 18
  CHECK(plant_size(plants[0]).largest == "/plant/secondary_stalk/rings and spheres_per_ring");
}

TEST_CASE("Every count at its upper bound is counted without overflow and names the largest part", "[sims]") {
  PlantOptions o = PlantOptions::article();
  for (StalkOptions* s : {&o.tertiary_stalk, &o.secondary_stalk, &o.primary_stalk})
    s->rings = 10000, s->spheres_per_ring = 1000;
  o.rachis.spheres = 10000;
  o.primary_branch.side_branches = 1000, o.primary_branch.top_branches = 2, o.primary_branch.spheres = 10000;
  o.grain.per_side_branch = 1000, o.grain.per_top_branch = 1000;
  const PlantSize n = plant_size(o);
  // 3 stalks of 1e7 spheres; 1002 branches of 1e4; 1 002 000 grains of 1 + 5 spheres.
  CHECK(n.spheres == 3e7 + 1e4 + 1002 * 1e4 + 1002000.0 * 6);
  CHECK(n.bonds == 3 * 9999e3 + 2 * 1000 + 9999 + 1000 + 1002 * 1e4 + 2 * 1002000.0);
  CHECK(n.largest == "/plant/primary_branch/side_branches and spheres");  // 2.004e7 elements, a stalk 2e7
}
