#pragma once
// Triangle mesh of the open tube wall: n = max(3, ceil(360 deg / angle_step)) azimuthal
// segments, one axial band, 2 n triangles facing the axis (the side the particles are on).
#include "dem/geometry/triangle_mesh.h"
#include "dem/geometry/tube.h"

namespace tribo::geometry {

// Throws std::invalid_argument unless 0 < angle_step_deg <= 120.
TriangleMesh mesh_tube(const Tube& tube, double angle_step_deg = 3.0);

}  // namespace tribo::geometry
