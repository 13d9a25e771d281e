#pragma once
// Output for ParaView and spreadsheets.
//
// write_vtk writes three legacy-VTK ASCII POLYDATA files
//   <prefix>_spheres_<frame>.vtk  points with radius, clump_id, velocity, force, angular_velocity
//                                 (ParaView: Glyph filter, Sphere, scale by "radius", factor 2)
//   <prefix>_bonds_<frame>.vtk    lines between bonded sphere centres with intact (1/0),
//                                 normal_stress, shear_stress
//   <prefix>_walls_<frame>.vtk    triangulated wall surfaces with wall_id
// TimeSeriesCsv appends one line per record(): time, energies, contacts,
// intact bonds and every wall's force and torque.
#include <fstream>
#include <string>
#include <vector>

namespace ricecal::core {

class Simulation;

// Returns the three file names written. Throws Error [core.output.401] if a file cannot be written.
std::vector<std::string> write_vtk(const Simulation& sim, const std::string& prefix, int frame);

class TimeSeriesCsv {
 public:
  TimeSeriesCsv(const std::string& path, const Simulation& sim);  // writes the header
  void record(const Simulation& sim);

 private:
  std::ofstream out_;
  std::string path_;
};

}  // namespace ricecal::core
