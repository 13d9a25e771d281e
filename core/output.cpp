#include "output.hpp"

#include <cmath>
#include <cstdio>
#include <numbers>

#include "base/atomic_file.hpp"
#include "error.hpp"
#include "simulation.hpp"

namespace ricecal::core {

namespace {

std::ofstream open(const std::string& path) {
  std::ofstream out(path);
  if (!out) throw Error("core.output.401", path + ": cannot open for writing (does the folder exist?)");
  out.precision(9);
  return out;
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

void vectors(std::ostream& out, const char* name, int n, auto&& get) {
  out << "VECTORS " << name << " double\n";
  for (int i = 0; i < n; ++i) {
    const Vec3 v = get(i);
    out << v.x() << ' ' << v.y() << ' ' << v.z() << '\n';
  }
}

void scalars(std::ostream& out, const char* name, const char* type, int n, auto&& get) {
  out << "SCALARS " << name << ' ' << type << " 1\nLOOKUP_TABLE default\n";
  for (int i = 0; i < n; ++i) out << get(i) << '\n';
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
    out << "# vtk DataFile Version 3.0\nricecal spheres t=" << sim.time() << "\nASCII\nDATASET POLYDATA\n";
    out << "POINTS " << n << " double\n";
    for (int i = 0; i < n; ++i) {
      const Vec3 x = sim.position(i);
      lo = lo.cwiseMin(x), hi = hi.cwiseMax(x);
      out << x.x() << ' ' << x.y() << ' ' << x.z() << '\n';
    }
    out << "VERTICES " << n << ' ' << 2 * n << '\n';
    for (int i = 0; i < n; ++i) out << "1 " << i << '\n';
    out << "POINT_DATA " << n << '\n';
    scalars(out, "radius", "double", n, [&](int i) { return sim.radius(i); });
    scalars(out, "clump_id", "int", n, [&](int i) { return sim.clump_of(i); });
    vectors(out, "velocity", n, [&](int i) { return sim.velocity(i); });
    vectors(out, "angular_velocity", n, [&](int i) { return sim.angular_velocity(i); });
    vectors(out, "force", n, [&](int i) { return sim.force(i); });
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
    out << "# vtk DataFile Version 3.0\nricecal bonds t=" << sim.time() << "\nASCII\nDATASET POLYDATA\n";
    out << "POINTS " << n << " double\n";
    for (int i = 0; i < n; ++i) {
      const Vec3 x = sim.position(i);
      out << x.x() << ' ' << x.y() << ' ' << x.z() << '\n';
    }
    out << "LINES " << nb << ' ' << 3 * nb << '\n';
    for (int k = 0; k < nb; ++k) {
      const auto b = sim.bond(k);
      out << "2 " << b.i << ' ' << b.j << '\n';
    }
    out << "CELL_DATA " << nb << '\n';
    scalars(out, "intact", "int", nb, [&](int k) { return sim.bond(k).intact ? 1 : 0; });
    scalars(out, "normal_stress", "double", nb, [&](int k) { return sim.bond(k).normal_stress_pa; });
    scalars(out, "shear_stress", "double", nb, [&](int k) { return sim.bond(k).shear_stress_pa; });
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
    out << "# vtk DataFile Version 3.0\nricecal walls t=" << sim.time() << "\nASCII\nDATASET POLYDATA\n";
    out << "POINTS " << mesh.points.size() << " double\n";
    for (const auto& x : mesh.points) out << x.x() << ' ' << x.y() << ' ' << x.z() << '\n';
    std::size_t total = 0;
    for (const auto& p : mesh.polygons) total += p.size() + 1;
    out << "POLYGONS " << mesh.polygons.size() << ' ' << total << '\n';
    for (const auto& p : mesh.polygons) {
      out << p.size();
      for (int k : p) out << ' ' << k;
      out << '\n';
    }
    out << "CELL_DATA " << mesh.polygons.size() << '\n';
    scalars(out, "wall_id", "int", static_cast<int>(mesh.wall_id.size()), [&](int k) { return mesh.wall_id[k]; });
    if (!out) throw Error("core.output.402", names.back() + ": write failed");
    file.commit();
  }
  return names;
}

TimeSeriesCsv::TimeSeriesCsv(const std::string& path, const Simulation& sim) : out_(open(path)), path_(path) {
  out_ << "time_s,kinetic_j,elastic_j,gravitational_j,dissipated_j,contacts,intact_bonds";
  for (int w = 0; w < sim.wall_count(); ++w)
    for (const char* c : {"fx_n", "fy_n", "fz_n", "tx_nm", "ty_nm", "tz_nm"}) out_ << ",wall" << w << '_' << c;
  for (int h = 0; h < sim.hinged_body_count(); ++h) out_ << ",hinged" << h << "_angle_rad,hinged" << h << "_rate_rad_s";
  out_ << '\n';
}

void TimeSeriesCsv::record(const Simulation& sim) {
  const Energies e = sim.energies();
  out_ << sim.time() << ',' << e.kinetic << ',' << e.elastic << ',' << e.gravitational << ',' << e.dissipated << ','
       << sim.contact_count() << ',' << sim.intact_bond_count();
  for (int w = 0; w < sim.wall_count(); ++w) {
    const Vec3 f = sim.wall_force(w), t = sim.wall_torque(w);
    out_ << ',' << f.x() << ',' << f.y() << ',' << f.z() << ',' << t.x() << ',' << t.y() << ',' << t.z();
  }
  for (int h = 0; h < sim.hinged_body_count(); ++h)
    out_ << ',' << sim.hinged_angle(h) << ',' << sim.hinged_angular_velocity(h);
  out_ << '\n';
  if (!out_) throw Error("core.output.402", path_ + ": write failed");
}

}  // namespace ricecal::core
