#pragma once
// The static walls of a DEM run, all of one material: an optional tube (the charger's tube and
// collar), any number of planes, and an optional helicoid baffle (one or more segments in series). Each wall answers one query:
// where is its contact surface nearest to a sphere centre.
#include "dem/geometry/baffle_stack.h"
#include "dem/geometry/mesh_distance.h"
#include "dem/geometry/plane.h"
#include "dem/geometry/tube.h"

#include <Eigen/Core>

#include <memory>
#include <optional>
#include <string>
#include <vector>

namespace tribo::engine {

using Vec3 = Eigen::Vector3d;

struct WallQuery {
    double surface_distance;  // from the centre to the wall's contact surface; overlap = r - this [m]
    Vec3 point;               // nearest point of the contact surface [m]
    Vec3 normal;              // unit, from the wall towards the centre
    int part;                 // wall part code (see WallSet::part_name)
    bool exact;               // false: the wall is farther than the query's horizon (a lower bound)
};

// Puts a query's point and normal in entry m of a block's px, py, pz, nx, ny, nz arrays
// (WallBlock, TubeBatch).
template <class Block>
void store_point_and_normal(Block& b, int m, const WallQuery& q) {
    b.px[m] = q.point.x();
    b.py[m] = q.point.y();
    b.pz[m] = q.point.z();
    b.nx[m] = q.normal.x();
    b.ny[m] = q.normal.y();
    b.nz[m] = q.normal.z();
}

// The tube's answer (WallSet::query for the tube; tube_batch.h answers many at once).
WallQuery query_tube(const geometry::Tube& tube, const Vec3& p);

// The walls in query order: the tube (if any) is wall 0, then the planes, then the baffle.
class WallSet {
public:
    std::optional<geometry::Tube> tube;
    std::vector<geometry::Plane> planes;
    std::optional<geometry::BaffleStack> baffle;  // one wall: the nearest segment answers
    // If set, the baffle's contact surface is this triangle mesh of it (charger.baffle_surface =
    // "mesh"): distance, point and normal come from the mesh, the part from the helicoid.
    std::shared_ptr<const geometry::MeshDistance> baffle_mesh;

    int count() const { return (tube ? 1 : 0) + static_cast<int>(planes.size()) + (baffle ? 1 : 0); }
    // Nearest contact surface of wall w to centre p; beyond `horizon` (distance from the
    // surface) the answer may be approximate but its surface_distance is then a lower bound.
    WallQuery query(int w, const Vec3& p, double horizon) const;
    // "tube", "tube-rim", "plane", "baffle-face", "baffle-top-edge", ...
    std::string part_name(int w, int part) const;
    bool is_baffle(int w) const { return baffle && w == count() - 1; }
    // The curvature class of a contact on wall w at `part`, which picks its particle-wall
    // parameters (Engine): the tube's inside is concave, the baffle's rounded edges (radius t/2)
    // are convex, everything else (baffle faces, planes, the tube's rims) is taken as flat.
    enum CurvatureClass { flat = 0, concave_tube = 1, convex_edge = 2, curvature_classes = 3 };
    int curvature_class(int w, int part) const;

private:
    WallQuery query_baffle_mesh(const Vec3& p, double horizon) const;
};

}  // namespace tribo::engine
