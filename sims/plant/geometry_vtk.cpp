#include "sims/plant/geometry_vtk.hpp"

#include "base/atomic_file.hpp"
#include "sims/error.hpp"

#include <cmath>

#include <sstream>

namespace ricecal::sims {

void write_geometry_vtk(const PlantGeometry& g, const std::string& path) {
  // A VTK value is a number: a sphere placed at NaN (geometry from settings beyond a
  // double) is refused, naming the file, before anything is written.
  for (std::size_t i = 0; i < g.spheres.size(); ++i)
    if (!g.spheres[i].centre.allFinite() || !std::isfinite(g.spheres[i].radius_m))
      throw Error("sims.output.402", path,
                  "sphere " + std::to_string(i) +
                      " has a centre or radius that is not finite; the VTK file is not "
                      "written");
  std::ostringstream f;  // written whole or not at all (base/atomic_file.hpp)
  f.precision(9);
  f << "# vtk DataFile Version 3.0\nricecal plant geometry\nASCII\nDATASET POLYDATA\n";
  f << "POINTS " << g.spheres.size() << " double\n";
  for (const auto& s : g.spheres) f << s.centre.x() << ' ' << s.centre.y() << ' ' << s.centre.z() << '\n';
  f << "VERTICES " << g.spheres.size() << ' ' << 2 * g.spheres.size() << '\n';
  for (std::size_t i = 0; i < g.spheres.size(); ++i) f << "1 " << i << '\n';
  f << "LINES " << g.bonds.size() << ' ' << 3 * g.bonds.size() << '\n';
  for (const auto& b : g.bonds) f << "2 " << b.i << ' ' << b.j << '\n';
  f << "POINT_DATA " << g.spheres.size() << "\nSCALARS radius double 1\nLOOKUP_TABLE default\n";
  for (const auto& s : g.spheres) f << s.radius_m << '\n';
  f << "SCALARS part int 1\nLOOKUP_TABLE default\n";
  for (const auto& s : g.spheres) f << static_cast<int>(g.bodies[s.body].part) << '\n';
  f << "SCALARS body int 1\nLOOKUP_TABLE default\n";
  for (const auto& s : g.spheres) f << s.body << '\n';
  f << "CELL_DATA " << g.spheres.size() + g.bonds.size() << "\nSCALARS bond_class int 1\nLOOKUP_TABLE default\n";
  for (std::size_t i = 0; i < g.spheres.size(); ++i) f << "-1\n";
  for (const auto& b : g.bonds) f << static_cast<int>(b.bond_class) << '\n';
  write_file_atomically(path, f.str(), "sims.output.401");
}

}  // namespace ricecal::sims
