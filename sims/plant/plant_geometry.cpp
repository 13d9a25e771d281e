#include "sims/plant/plant_geometry.hpp"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace ricecal::sims {
namespace {
using Vec3 = Eigen::Vector3d;
double rad(double deg) { return deg * std::numbers::pi / 180.0; }

// Appends one rigid body made of the given spheres; returns its index.
int add_body(PlantGeometry& g, Part part, int index_in_part, int branch, const std::vector<Vec3>& centres,
             double radius) {
  GeometryBody b;
  b.part = part;
  b.first_sphere = static_cast<int>(g.spheres.size());
  b.sphere_count = static_cast<int>(centres.size());
  b.index_in_part = index_in_part;
  b.branch = branch;
  const int id = static_cast<int>(g.bodies.size());
  for (const auto& c : centres) g.spheres.push_back({c, radius, id});
  g.bodies.push_back(b);
  return id;
}

// Appends a body of a shared shape placed at origin with rotation.
int add_shaped_body(PlantGeometry& g, Part part, int index_in_part, int branch, int shape, const Vec3& origin,
                    const Eigen::Matrix3d& rotation) {
  const GeometryShape& sh = g.shapes[shape];
  GeometryBody b;
  b.part = part;
  b.first_sphere = static_cast<int>(g.spheres.size());
  b.sphere_count = static_cast<int>(sh.centres.size());
  b.index_in_part = index_in_part;
  b.branch = branch;
  b.shape = shape;
  b.origin = origin;
  b.rotation = rotation;
  const int id = static_cast<int>(g.bodies.size());
  for (std::size_t i = 0; i < sh.centres.size(); ++i)
    g.spheres.push_back({origin + rotation * sh.centres[i], sh.radii_m[i], id});
  g.bodies.push_back(b);
  return id;
}

void add_bond(PlantGeometry& g, int a, int b, BondClass c) { g.bonds.push_back({std::min(a, b), std::max(a, b), c}); }

// Sphere centres of one ring: n spheres on a circle of radius rc about `centre`.
std::vector<Vec3> ring_centres(const Vec3& centre, const Vec3& e1, const Vec3& e2, double rc, int n, double phase) {
  std::vector<Vec3> out;
  for (int j = 0; j < n; ++j) {
    const double t = phase + 2.0 * std::numbers::pi * j / n;
    out.push_back(centre + rc * (std::cos(t) * e1 + std::sin(t) * e2));
  }
  return out;
}

// Bonds each sphere of the body with fewer spheres to the nearest sphere of the other.
void bond_nearest(PlantGeometry& g, int body_a, int body_b, BondClass c) {
  const GeometryBody& a0 = g.bodies[body_a];
  const GeometryBody& b0 = g.bodies[body_b];
  const GeometryBody& few = a0.sphere_count <= b0.sphere_count ? a0 : b0;
  const GeometryBody& many = a0.sphere_count <= b0.sphere_count ? b0 : a0;
  for (int i = few.first_sphere; i < few.first_sphere + few.sphere_count; ++i) {
    int best = many.first_sphere;
    double best_d = 1e300;
    for (int j = many.first_sphere; j < many.first_sphere + many.sphere_count; ++j) {
      const double d = (g.spheres[i].centre - g.spheres[j].centre).norm();
      if (d < best_d - 1e-15) best_d = d, best = j;
    }
    add_bond(g, i, best, c);
  }
}

// Axial offset that makes two coaxial rings (circle radii ra, rb, sphere radii
// sa, sb) at least tangent: the nearest spheres are |ra - rb| apart radially.
double tangent_offset(double ra, double sa, double rb, double sb) {
  const double reach = sa + sb, dr = std::abs(ra - rb);
  return dr >= reach ? 0.0 : std::sqrt(reach * reach - dr * dr);
}

struct StalkPart {
  const StalkOptions* o;
  Part part;
  BondClass inner;
  BondClass node_below;  // bond class of the node to the stalk below
};

// One primary branch with its grain stalks and grains. `base` is the centre
// of its first sphere, `dir` its direction, `side` the in-plane perpendicular
// on which grain stalks alternate (`both_sides`) or sit (outer side only).
void add_branch(PlantGeometry& g, const PlantOptions& p, int grain_shape, int branch_id, int rachis_sphere,
                const Vec3& base, const Vec3& dir, const Vec3& side, bool both_sides, int grains, int first, int step) {
  const double dp = p.primary_branch.sphere_diameter_m, rp = 0.5 * dp;
  std::vector<int> spheres;
  for (int k = 0; k < p.primary_branch.spheres; ++k) {
    const int b = add_body(g, Part::primary_branch, k, branch_id, {base + k * dp * dir}, rp);
    spheres.push_back(g.bodies[b].first_sphere);
    if (k > 0) add_bond(g, spheres[k - 1], spheres[k], BondClass::primary_branches);
  }
  add_bond(g, spheres[0], rachis_sphere, BondClass::primary_branches_rachis);

  const double rgs = 0.5 * p.grain_stalk.sphere_diameter_m;
  const auto& gd = p.grain.sphere_diameters_m;
  const double beta = rad(p.grain.beta_deg);
  for (int k = 0; k < grains; ++k) {
    // Eq A10 / A19: grain stalks alternate sides in pairs (both_sides) or
    // follow one another on the outer side.
    const double sign = both_sides && (k % 2 == 1) ? -1.0 : 1.0;
    const int at = both_sides ? first + (k / 2) * step : first + k * step;
    const Vec3 on_branch = g.spheres[spheres[at]].centre;
    const Vec3 s = sign * side;
    const Vec3 gs_centre = on_branch + (rp + rgs) * s;
    const int gs_body = add_body(g, Part::grain_stalk, k, branch_id, {gs_centre}, rgs);
    const int gs = g.bodies[gs_body].first_sphere;
    add_bond(g, gs, spheres[at], BondClass::grain_stalk);
    // Grain axis: the branch direction turned by beta toward the stalk's side.
    const Vec3 u = std::cos(beta) * dir + std::sin(beta) * s;
    // Design frame of the grain: z along its axis from the first sphere's centre.
    const Vec3 first_centre = gs_centre + (rgs + 0.5 * gd.front()) * u;
    const Vec3 xg = (s - s.dot(u) * u).normalized();
    Eigen::Matrix3d rot;
    rot.col(0) = xg;
    rot.col(1) = u.cross(xg);
    rot.col(2) = u;
    const int id =
        add_shaped_body(g, Part::grain, g.body_count(Part::grain), branch_id, grain_shape, first_centre, rot);
    const GeometryBody& body = g.bodies[id];
    add_bond(g, gs, body.first_sphere, BondClass::grain_stalk);
  }
}
}  // namespace

const char* name(Part p) {
  static const char* const names[] = {"tertiary_stalk", "secondary_stalk", "primary_stalk", "rachis",
                                      "primary_branch", "grain_stalk",     "grain"};
  return names[static_cast<int>(p)];
}

const char* material_of(Part p) {
  switch (p) {
    case Part::tertiary_stalk:
    case Part::secondary_stalk:
    case Part::primary_stalk: return "stalk";
    case Part::grain: return "grain";
    default: return "branch";
  }
}

int PlantGeometry::body_count(Part p) const {
  return static_cast<int>(
      std::count_if(bodies.begin(), bodies.end(), [p](const GeometryBody& b) { return b.part == p; }));
}
int PlantGeometry::sphere_count(Part p) const {
  int n = 0;
  for (const auto& b : bodies)
    if (b.part == p) n += b.sphere_count;
  return n;
}
int PlantGeometry::bond_count(BondClass c) const {
  return static_cast<int>(
      std::count_if(bonds.begin(), bonds.end(), [c](const GeometryBond& b) { return b.bond_class == c; }));
}
std::vector<int> PlantGeometry::bodies_of(Part p) const {
  std::vector<int> out;
  for (int i = 0; i < static_cast<int>(bodies.size()); ++i)
    if (bodies[i].part == p) out.push_back(i);
  return out;
}

void PlantGeometry::append(const PlantGeometry& o, const Eigen::Vector3d& offset) {
  const int s0 = static_cast<int>(spheres.size()), b0 = static_cast<int>(bodies.size()),
            sh0 = static_cast<int>(shapes.size());
  shapes.insert(shapes.end(), o.shapes.begin(), o.shapes.end());
  int branch0 = 0;
  for (const auto& b : bodies) branch0 = std::max(branch0, b.branch + 1);
  for (auto s : o.spheres) {
    s.centre += offset;
    s.body += b0;
    spheres.push_back(s);
  }
  for (auto b : o.bodies) {
    b.first_sphere += s0;
    b.origin += offset;
    if (b.shape >= 0) b.shape += sh0;
    if (b.branch >= 0) b.branch += branch0;
    bodies.push_back(b);
  }
  for (auto b : o.bonds) {
    b.i += s0;
    b.j += s0;
    bonds.push_back(b);
  }
}

PlantGeometry build_stalk_segment(const StalkOptions& s, int rings, BondClass c, Part part,
                                  const Eigen::Vector3d& origin, const Eigen::Vector3d& axis0,
                                  const Eigen::Vector3d& reference, double phase) {
  PlantGeometry g;
  const Vec3 axis = axis0.normalized();
  const Vec3 e1 = (reference - reference.dot(axis) * axis).normalized();
  const Vec3 e2 = axis.cross(e1);
  GeometryShape ring;
  ring.centres = ring_centres(Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY(), 0.5 * s.ring_circle_diameter_m,
                              s.spheres_per_ring, phase);
  ring.radii_m.assign(ring.centres.size(), 0.5 * s.sphere_diameter_m);
  g.shapes.push_back(ring);
  Eigen::Matrix3d rot;
  rot.col(0) = e1;
  rot.col(1) = e2;
  rot.col(2) = axis;
  int previous = -1;
  for (int k = 0; k < rings; ++k) {
    const int b = add_shaped_body(g, part, k, -1, 0, origin + k * s.pitch_m() * axis, rot);
    if (previous >= 0)
      for (int j = 0; j < s.spheres_per_ring; ++j)
        add_bond(g, g.bodies[previous].first_sphere + j, g.bodies[b].first_sphere + j, c);
    previous = b;
  }
  return g;
}

PlantGeometry build_coarse_stalk_segment(const StalkOptions& s, int rings, int m, BondClass c, Part part,
                                         const Eigen::Vector3d& origin, const Eigen::Vector3d& axis0,
                                         const Eigen::Vector3d& reference, double phase) {
  if (m < 1 || rings % m != 0)
    throw Error("sims.settings.123", "rings_per_body",
                std::to_string(rings) + " rings do not split into bodies of " + std::to_string(m) +
                    "; use a divisor of the ring count");
  PlantGeometry g;
  const Vec3 axis = axis0.normalized();
  const Vec3 e1 = (reference - reference.dot(axis) * axis).normalized();
  const Vec3 e2 = axis.cross(e1);
  GeometryShape seg;
  const std::vector<Vec3> ring = ring_centres(Vec3::Zero(), Vec3::UnitX(), Vec3::UnitY(),
                                              0.5 * s.ring_circle_diameter_m, s.spheres_per_ring, phase);
  for (int k = 0; k < m; ++k)
    for (const auto& x : ring) seg.centres.push_back(x + Vec3(0, 0, k * s.pitch_m()));
  seg.radii_m.assign(seg.centres.size(), 0.5 * s.sphere_diameter_m);
  g.shapes.push_back(seg);
  Eigen::Matrix3d rot;
  rot.col(0) = e1;
  rot.col(1) = e2;
  rot.col(2) = axis;
  const int n = s.spheres_per_ring;
  int previous = -1;
  for (int b = 0; b < rings / m; ++b) {
    const int id = add_shaped_body(g, part, b, -1, 0, origin + (b * m) * s.pitch_m() * axis, rot);
    if (previous >= 0)
      for (int j = 0; j < n; ++j)
        add_bond(g, g.bodies[previous].first_sphere + (m - 1) * n + j, g.bodies[id].first_sphere + j, c);
    previous = id;
  }
  return g;
}

BondParameters coarse_bond(const BondParameters& fine, int m) {
  BondParameters b = fine;
  b.normal_stiffness_pa_per_m /= m;
  b.shear_stiffness_pa_per_m /= m;
  return b;
}

PlantGeometry build_chain(int count, double d, BondClass c, Part part, const Eigen::Vector3d& origin,
                          const Eigen::Vector3d& axis0) {
  PlantGeometry g;
  const Vec3 axis = axis0.normalized();
  for (int k = 0; k < count; ++k) {
    add_body(g, part, k, -1, {origin + k * d * axis}, 0.5 * d);
    if (k > 0) add_bond(g, k - 1, k, c);
  }
  return g;
}

PlantGeometry build_plant(const PlantOptions& p) {
  throw_if_any(p.validate());
  PlantGeometry g;
  const Vec3 ez = Vec3::UnitZ(), ex = Vec3::UnitX(), ey = Vec3::UnitY();

  // --- stalks, bottom to top (Eqs A1-A4) ------------------------------------
  const StalkPart stalks[] = {
      {&p.tertiary_stalk, Part::tertiary_stalk, BondClass::tertiary_stalks, BondClass::tertiary_stalks},
      {&p.secondary_stalk, Part::secondary_stalk, BondClass::secondary_stalks,
       BondClass::secondary_stalks_tertiary_stalks},
      {&p.primary_stalk, Part::primary_stalk, BondClass::primary_stalks, BondClass::primary_stalks_secondary_stalks}};
  double z = 0;        // centre of the next part's first ring
  int last_ring = -1;  // body of the ring below
  const StalkOptions* below = nullptr;
  for (const auto& sp : stalks) {
    const StalkOptions& s = *sp.o;
    if (below) {
      // Appendix A: the next stalk starts one pitch of the lower stalk above its
      // last ring; at least tangent.
      const double z_last = z - below->pitch_m();
      z = std::max(z, z_last + tangent_offset(0.5 * below->ring_circle_diameter_m, 0.5 * below->sphere_diameter_m,
                                              0.5 * s.ring_circle_diameter_m, 0.5 * s.sphere_diameter_m));
    }
    PlantGeometry seg = build_stalk_segment(s, s.rings, sp.inner, sp.part, Vec3(0, 0, z), ez, ex);
    const int first_body = static_cast<int>(g.bodies.size());
    g.append(seg, Vec3::Zero());
    if (last_ring >= 0) bond_nearest(g, last_ring, first_body, sp.node_below);
    last_ring = static_cast<int>(g.bodies.size()) - 1;
    z += s.rings * s.pitch_m();
    below = &s;
  }

  // --- rachis (Eq A5), tangent to the top ring if Appendix A would overlap it -
  const double dr = p.rachis.sphere_diameter_m, rr = 0.5 * dr;
  {
    const double z_last = z - below->pitch_m();
    z = std::max(z,
                 z_last + tangent_offset(0.5 * below->ring_circle_diameter_m, 0.5 * below->sphere_diameter_m, 0.0, rr));
  }
  std::vector<int> rachis;
  for (int k = 0; k < p.rachis.spheres; ++k) {
    const int b = add_body(g, Part::rachis, k, -1, {Vec3(0, 0, z + k * dr)}, rr);
    rachis.push_back(g.bodies[b].first_sphere);
    if (k > 0) add_bond(g, rachis[k - 1], rachis[k], BondClass::rachis);
  }
  {
    const GeometryBody& top = g.bodies[last_ring];
    for (int j = top.first_sphere; j < top.first_sphere + top.sphere_count; ++j)
      add_bond(g, j, rachis[0], BondClass::rachis_primary_stalk);
  }

  // --- side primary branches (Eqs A6-A9): pairs at +-alpha, pairs staggered --
  // One grain shape for every grain: spheres along the design z axis.
  const int grain_shape = static_cast<int>(g.shapes.size());
  {
    GeometryShape sh;
    for (std::size_t i = 0; i < p.grain.sphere_diameters_m.size(); ++i) {
      sh.centres.push_back(Vec3(0, 0, static_cast<double>(i) * p.grain.sphere_spacing_m()));
      sh.radii_m.push_back(0.5 * p.grain.sphere_diameters_m[i]);
    }
    g.shapes.push_back(sh);
  }
  const BranchOptions& br = p.primary_branch;
  const double rp = 0.5 * br.sphere_diameter_m, alpha = rad(br.alpha_deg);
  int branch_id = 0;
  for (int level = 0; level < br.side_branches / 2; ++level) {
    const int m = br.first_level_rachis_sphere + level * br.level_step_rachis_spheres;
    for (int side = 0; side < 2; ++side) {
      const double phi = rad(level * br.stagger_deg) + side * std::numbers::pi;
      const Vec3 e = std::cos(phi) * ex + std::sin(phi) * ey;
      const Vec3 dir = std::cos(alpha) * ez + std::sin(alpha) * e;
      const Vec3 perp = -std::sin(alpha) * ez + std::cos(alpha) * e;
      const Vec3 base = g.spheres[rachis[m]].centre + (rr + rp) * e;
      add_branch(g, p, grain_shape, branch_id++, rachis[m], base, dir, perp, true, p.grain.per_side_branch,
                 p.grain.side_first_branch_sphere, p.grain.side_step_branch_spheres);
    }
  }
  // --- top primary branches (Eq A18): beside the top rachis sphere, along z ---
  for (int t = 0; t < br.top_branches; ++t) {
    const double phi = rad((br.side_branches / 2) * br.stagger_deg) + t * std::numbers::pi;
    const Vec3 e = std::cos(phi) * ex + std::sin(phi) * ey;
    const Vec3 base = g.spheres[rachis.back()].centre + (rr + rp) * e;
    add_branch(g, p, grain_shape, branch_id++, rachis.back(), base, ez, e, false, p.grain.per_top_branch,
               p.grain.top_first_branch_sphere, p.grain.top_step_branch_spheres);
  }
  return g;
}

}  // namespace ricecal::sims
