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
//
// Every file is whole or absent (base/atomic_file.hpp): a VTK frame is written to a temporary
// file and renamed when complete; the time series grows in its temporary file and becomes
// the target at commit(). A value that is not finite (a run gone unstable between the
// engine's checks) is refused with Error [core.output.403] naming the file and the value,
// and nothing is written in its place.
#include <string>
#include <vector>

#include "base/atomic_file.hpp"

namespace ricecal::core {

class Simulation;

// Returns the three file names written. Throws Error [core.output.401] if a file cannot be
// written, [core.output.403] if a value is not finite.
std::vector<std::string> write_vtk(const Simulation& sim, const std::string& prefix, int frame);

class TimeSeriesCsv {
 public:
  // Writes the header to a temporary file beside `path`; throws [core.output.401] if it cannot.
  TimeSeriesCsv(const std::string& path, const Simulation& sim);
  void record(const Simulation& sim);  // one line; [core.output.403] for a value that is not finite
  // The series is complete: it replaces `path`. Without commit() (an exception, an interrupted
  // run) the temporary file is removed and a previous file at `path` stays as it was.
  void commit();

 private:
  ricecal::AtomicFileWriter file_;
  std::string path_;
};

}  // namespace ricecal::core
