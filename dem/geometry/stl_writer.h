#pragma once
// ASCII STL output of the charger geometry (coordinates in metres, as everywhere in tribo).
// Files are written to a temporary file in the target's directory, flushed to disk and renamed
// over the target, so a reader never sees a half-written file. Any failure throws
// std::runtime_error naming the target file (and leaves no temporary file behind).
#include "dem/geometry/baffle_mesh.h"
#include "dem/geometry/triangle_mesh.h"
#include "dem/geometry/tube.h"

#include <filesystem>
#include <string_view>

namespace tribo::geometry {

// Writes `mesh` as one ASCII STL solid named `solid_name`. Facet normals follow the right-hand
// rule of each triangle; coordinates are printed in the shortest form that reads back exactly.
void write_stl_ascii(const std::filesystem::path& path, const TriangleMesh& mesh,
                     std::string_view solid_name);

// The solid baffle, all its segments (mesh_baffle_stack) cut to the bore (clip_to_bore at the
// segments' radius, the tube's inner radius), as solid "baffle".
void write_baffle_stl(const std::filesystem::path& path, const BaffleStack& baffle,
                      const BaffleMeshOptions& options = {});
void write_baffle_stl(const std::filesystem::path& path, const HelicoidBaffle& baffle,
                      const BaffleMeshOptions& options = {});

// The open tube wall (mesh_tube) as solid "tube".
void write_tube_stl(const std::filesystem::path& path, const Tube& tube, double angle_step_deg = 3.0);

}  // namespace tribo::geometry
