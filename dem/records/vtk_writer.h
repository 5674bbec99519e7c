#pragma once
// Legacy VTK (ASCII polydata) snapshots of the particles, readable by ParaView: points with
// radius, velocity, species and id as point data. Use "Glyph" with a sphere scaled by radius.
#include "dem/engine/engine.h"

#include <string>

namespace tribo::records {

// Writes atomically (temporary file, then rename). Throws std::runtime_error naming the file.
void write_vtk_particles(const std::string& path, const engine::Engine& engine);

}  // namespace tribo::records
