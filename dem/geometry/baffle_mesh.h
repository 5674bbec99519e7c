#pragma once
// Closed triangle mesh of the solid helicoid baffle's surface; every vertex lies exactly (to
// rounding) on the surface at distance t/2 from the mid-surface.
#include "dem/geometry/baffle_stack.h"
#include "dem/geometry/helicoid_baffle.h"
#include "dem/geometry/triangle_mesh.h"

namespace tribo::geometry {

struct BaffleMeshOptions {
    double angle_step_deg = 3.0;  // max twist per z slice, and max turn of the face normal per
                                  // s segment across the strip [deg], in (0, 90]
    double edge_step_deg = 30.0;  // angular step around the rounded edges and corners [deg], in
                                  // (0, 180]; 180 gives flat side strips and a two-plane top roof
    double face_step_deg = 0.0;   // max turn of the face normal per s segment [deg], in (0, 90];
                                  // 0: angle_step_deg
};

// Resolution chosen for given options:
//   z_slices      n_z = ceil(|twist| / angle_step)
//   s_segments    n_s = max(2, ceil(2 atan(R |k|) / angle_step))  (N turns by 2 atan(R k) across)
//   edge_segments n_e = ceil(180 deg / edge_step)   around each side edge's half circle
//   cap_rings     n_m = ceil(90 deg / edge_step)    from a face over the top (or bottom) edge
struct BaffleMeshResolution {
    int z_slices = 0;
    int s_segments = 0;
    int edge_segments = 0;
    int cap_rings = 0;
};

// Throws std::invalid_argument naming the option when a step is out of range.
BaffleMeshResolution baffle_mesh_resolution(const HelicoidBaffle& baffle,
                                            const BaffleMeshOptions& options);

// Construction: the cross-section of the solid at height z is a closed "stadium" loop of
// M = 2 n_s + 2 n_e points (face +N, half circle around s = R, face -N, half circle around
// s = -R); loops at the n_z + 1 heights are joined by quads. Each end is closed by n_m rings
// that tilt the loop's offset directions d towards +-T: cos(mu) d +- sin(mu) T, mu in [0, pi/2];
// the last ring collapses onto the ridge line X(s, end) +- (t/2) T. The mesh is watertight and
// outward oriented, with 2 n_z M + 2 (2 M (n_m - 1) + 4 n_s + 2 n_e) triangles.
TriangleMesh mesh_baffle(const HelicoidBaffle& baffle, const BaffleMeshOptions& options = {});

// The meshes of the stack's segments (mesh_baffle, each moved to its z offset) in one mesh of N
// closed shells; with one segment, mesh_baffle of it.
TriangleMesh mesh_baffle_stack(const BaffleStack& stack, const BaffleMeshOptions& options = {});

// Moves every vertex farther than `radius` from the axis radially onto that radius (same azimuth
// and z). The rounded side edges of a baffle as wide as the bore reach R + t/2, into the tube
// wall; this cuts them to the bore, as the part that is built is cut.
void clip_to_bore(TriangleMesh& mesh, double radius);

}  // namespace tribo::geometry
