#include "output.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>
#include <type_traits>

#include "base/atomic_file.hpp"
#include "error.hpp"
#include "simulation.hpp"

namespace ricecal::core {

namespace {

// A VTK or CSV value is a number: NaN or infinity (a run gone unstable between the engine's
// checks of its state) has no place in either, so the file is not written.
// `what` names the value, e.g. "velocity of sphere"; the index (>= 0) follows it.
double finite(double v, const std::string& file, const std::string& what, int index) {
  if (!std::isfinite(v))
    throw Error("core.output.403", file,
                what + (index >= 0 ? " " + std::to_string(index) : "") +
                    " is not finite (the run has gone unstable: reduce the time step or check stiffness, masses "
                    "and speeds); the file is not written");
  return v;
}

std::string frame_name(const std::string& prefix, const char* what, int frame) {
  char buf[16];
  std::snprintf(buf, sizeof buf, "%04d", frame);
  return prefix + "_" + what + "_" + buf + ".vtk";
}

struct Mesh {
  std::vector<Vec3> points;
  std::vector<std::vector<int>> polygons;
  std::vector<int> wall_id;
};

void add_shape(Mesh& mesh, const WallShape& shape, int id, double plane_size) {
  const int base = static_cast<int>(mesh.points.size());
  auto poly = [&](std::vector<int> ids) {
    for (int& k : ids) k += base;
    mesh.polygons.push_back(std::move(ids));
    mesh.wall_id.push_back(id);
  };
  if (const auto* p = std::get_if<Plane>(&shape)) {
    const Vec3 n = p->normal.normalized(), u = n.unitOrthogonal(), v = n.cross(u);
    for (double a : {-1.0, 1.0})
      for (double b : {-1.0, 1.0}) mesh.points.push_back(p->point + plane_size * (a * u + (a * b) * v));
    poly({0, 1, 3, 2});
  } else if (const auto* c = std::get_if<Cylinder>(&shape)) {
    const int seg = 32;
    const Vec3 a = c->axis.normalized(), u = a.unitOrthogonal(), v = a.cross(u);
    for (int k = 0; k < seg; ++k) {
      const double phi = 2.0 * std::numbers::pi * k / seg;
      const Vec3 r = c->radius_m * (std::cos(phi) * u + std::sin(phi) * v);
      mesh.points.push_back(c->base + r);
      mesh.points.push_back(c->base + c->length_m * a + r);
    }
    for (int k = 0; k < seg; ++k) {
      const int k1 = (k + 1) % seg;
      poly({2 * k, 2 * k1, 2 * k1 + 1, 2 * k + 1});
    }
  } else {
    const auto& b = std::get<Box>(shape);
    for (int k = 0; k < 8; ++k) {
      const Vec3 s((k & 1) ? 1 : -1, (k & 2) ? 1 : -1, (k & 4) ? 1 : -1);
      mesh.points.push_back(b.centre + b.axes * s.cwiseProduct(b.half_extents_m));
    }
    poly({0, 1, 3, 2}), poly({4, 5, 7, 6}), poly({0, 1, 5, 4}), poly({2, 3, 7, 6}), poly({0, 2, 6, 4}),
        poly({1, 3, 7, 5});
  }
}

void point(std::ostream& out, const Vec3& v, const std::string& file, const std::string& what, int i) {
  out << finite(v.x(), file, what, i) << ' ' << finite(v.y(), file, what, i) << ' ' << finite(v.z(), file, what, i)
      << '\n';
}

// VTK arrays of spheres (POINT_DATA) or bonds (CELL_DATA); `item` names one in a message.
void vectors(std::ostream& out, const std::string& file, const char* item, const char* name, int n, auto&& get) {
  out << "VECTORS " << name << " double\n";
  for (int i = 0; i < n; ++i) point(out, get(i), file, std::string(name) + " of " + item, i);
}

void scalars(std::ostream& out, const std::string& file, const char* item, const char* name, const char* type, int n,
             auto&& get) {
  out << "SCALARS " << name << ' ' << type << " 1\nLOOKUP_TABLE default\n";
  for (int i = 0; i < n; ++i) {
    const auto v = get(i);
    if constexpr (std::is_floating_point_v<decltype(v)>)
      out << finite(v, file, std::string(name) + " of " + item, i) << '\n';
    else
      out << v << '\n';
  }
}

}  // namespace

std::vector<std::string> write_vtk(const Simulation& sim, const std::string& prefix, int frame) {
  std::vector<std::string> names;
  const int n = sim.sphere_count();
  Vec3 lo = Vec3::Constant(1e300), hi = -lo;
  {
    names.push_back(frame_name(prefix, "spheres", frame));
    // Whole or absent: a killed run leaves no truncated frame (base/atomic_file.hpp).
    ricecal::AtomicFileWriter file(names.back(), "core.output.401");
    std::ostream& out = file.stream();
    out.precision(9);
    const std::string& file_name = names.back();
    out << "# vtk DataFile Version 3.0\nricecal spheres t=" << finite(sim.time(), file_name, "the time", -1)
        << "\nASCII\nDATASET POLYDATA\n";
    out << "POINTS " << n << " double\n";
    for (int i = 0; i < n; ++i) {
      const Vec3 x = sim.position(i);
      lo = lo.cwiseMin(x), hi = hi.cwiseMax(x);
      point(out, x, file_name, "position of sphere", i);
    }
    out << "VERTICES " << n << ' ' << 2 * n << '\n';
    for (int i = 0; i < n; ++i) out << "1 " << i << '\n';
    out << "POINT_DATA " << n << '\n';
    scalars(out, file_name, "sphere", "radius", "double", n, [&](int i) { return sim.radius(i); });
    scalars(out, file_name, "sphere", "clump_id", "int", n, [&](int i) { return sim.clump_of(i); });
    vectors(out, file_name, "sphere", "velocity", n, [&](int i) { return sim.velocity(i); });
    vectors(out, file_name, "sphere", "angular_velocity", n, [&](int i) { return sim.angular_velocity(i); });
    vectors(out, file_name, "sphere", "force", n, [&](int i) { return sim.force(i); });
    if (!out) throw Error("core.output.402", names.back() + ": write failed");
    file.commit();
  }
  {
    names.push_back(frame_name(prefix, "bonds", frame));
    // Whole or absent: a killed run leaves no truncated frame (base/atomic_file.hpp).
    ricecal::AtomicFileWriter file(names.back(), "core.output.401");
    std::ostream& out = file.stream();
    out.precision(9);
    const int nb = sim.bond_count();
    const std::string& file_name = names.back();
    out << "# vtk DataFile Version 3.0\nricecal bonds t=" << finite(sim.time(), file_name, "the time", -1)
        << "\nASCII\nDATASET POLYDATA\n";
    out << "POINTS " << n << " double\n";
    for (int i = 0; i < n; ++i) point(out, sim.position(i), file_name, "position of sphere", i);
    out << "LINES " << nb << ' ' << 3 * nb << '\n';
    for (int k = 0; k < nb; ++k) {
      const auto b = sim.bond(k);
      out << "2 " << b.i << ' ' << b.j << '\n';
    }
    out << "CELL_DATA " << nb << '\n';
    scalars(out, file_name, "bond", "intact", "int", nb, [&](int k) { return sim.bond(k).intact ? 1 : 0; });
    scalars(out, file_name, "bond", "normal_stress", "double", nb, [&](int k) { return sim.bond(k).normal_stress_pa; });
    scalars(out, file_name, "bond", "shear_stress", "double", nb, [&](int k) { return sim.bond(k).shear_stress_pa; });
    if (!out) throw Error("core.output.402", names.back() + ": write failed");
    file.commit();
  }
  {
    names.push_back(frame_name(prefix, "walls", frame));
    // Whole or absent: a killed run leaves no truncated frame (base/atomic_file.hpp).
    ricecal::AtomicFileWriter file(names.back(), "core.output.401");
    std::ostream& out = file.stream();
    out.precision(9);
    const double size = n > 0 ? std::max(0.6 * (hi - lo).norm(), 1e-3) : 0.1;
    Mesh mesh;
    for (int w = 0; w < sim.wall_count(); ++w) add_shape(mesh, sim.wall_shape(w), w, size);
    const std::string& file_name = names.back();
    out << "# vtk DataFile Version 3.0\nricecal walls t=" << finite(sim.time(), file_name, "the time", -1)
        << "\nASCII\nDATASET POLYDATA\n";
    out << "POINTS " << mesh.points.size() << " double\n";
    for (std::size_t k = 0; k < mesh.points.size(); ++k)
      point(out, mesh.points[k], file_name, "wall point", static_cast<int>(k));
    std::size_t total = 0;
    for (const auto& p : mesh.polygons) total += p.size() + 1;
    out << "POLYGONS " << mesh.polygons.size() << ' ' << total << '\n';
    for (const auto& p : mesh.polygons) {
      out << p.size();
      for (int k : p) out << ' ' << k;
      out << '\n';
    }
    out << "CELL_DATA " << mesh.polygons.size() << '\n';
    scalars(out, file_name, "wall polygon", "wall_id", "int", static_cast<int>(mesh.wall_id.size()),
            [&](int k) { return mesh.wall_id[k]; });
    if (!out) throw Error("core.output.402", names.back() + ": write failed");
    file.commit();
  }
  return names;
}

TimeSeriesCsv::TimeSeriesCsv(const std::string& path, const Simulation& sim)
    : file_(path, "core.output.401"), path_(path) {
  std::ostream& out = file_.stream();
  out.precision(9);
  out << "time_s,kinetic_j,elastic_j,gravitational_j,dissipated_j,contacts,intact_bonds";
  for (int w = 0; w < sim.wall_count(); ++w)
    for (const char* c : {"fx_n", "fy_n", "fz_n", "tx_nm", "ty_nm", "tz_nm"}) out << ",wall" << w << '_' << c;
  for (int h = 0; h < sim.hinged_body_count(); ++h) out << ",hinged" << h << "_angle_rad,hinged" << h << "_rate_rad_s";
  out << '\n';
}

void TimeSeriesCsv::record(const Simulation& sim) {
  std::ostream& out = file_.stream();
  const Energies e = sim.energies();
  auto cell = [&](double v, const char* what, int index) { out << ',' << finite(v, path_, what, index); };
  out << finite(sim.time(), path_, "the time", -1);
  cell(e.kinetic, "the kinetic energy", -1);
  cell(e.elastic, "the elastic energy", -1);
  cell(e.gravitational, "the gravitational energy", -1);
  cell(e.dissipated, "the dissipated energy", -1);
  out << ',' << sim.contact_count() << ',' << sim.intact_bond_count();
  for (int w = 0; w < sim.wall_count(); ++w) {
    const Vec3 f = sim.wall_force(w), t = sim.wall_torque(w);
    for (const double v : {f.x(), f.y(), f.z()}) cell(v, "the force of wall", w);
    for (const double v : {t.x(), t.y(), t.z()}) cell(v, "the torque of wall", w);
  }
  for (int h = 0; h < sim.hinged_body_count(); ++h) {
    cell(sim.hinged_angle(h), "the angle of hinged body", h);
    cell(sim.hinged_angular_velocity(h), "the rate of hinged body", h);
  }
  out << '\n';
  if (!out) throw Error("core.output.402", path_ + ": write failed");
}

void TimeSeriesCsv::commit() { file_.commit(); }

}  // namespace ricecal::core
