#pragma once
// A legacy-VTK file of plant geometry (spheres as points with radius, part
// and body; bonds as lines with their class) for ParaView: Glyph filter,
// Sphere, scale by "radius" x 2.
#include "sims/plant/plant_geometry.hpp"

#include <string>

namespace ricecal::sims {

// Throws Error [sims.output.401] if the file cannot be written, [sims.output.402] if a
// sphere is not finite (nothing is written then).
void write_geometry_vtk(const PlantGeometry& g, const std::string& path);

}  // namespace ricecal::sims
