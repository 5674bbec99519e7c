#pragma once
// Distance from a point to a triangle mesh, for the bookkeeping of a wall that another engine
// meshes (the LIGGGHTS baffle, dem/liggghts): the overlap of a sphere with the mesh is
// r - distance to the mesh's nearest point, the surface LIGGGHTS' mesh contacts act on.
// A uniform grid of cells of side >= the query horizon lists every triangle whose bounding box,
// grown by the horizon, meets the cell; a query reads its point's cell only. Pure geometry, SI.
#include "dem/geometry/triangle_mesh.h"

#include <Eigen/Core>

#include <vector>

namespace tribo::geometry {

// Closest point of triangle (a, b, c) to p, by the Voronoi regions of its vertices, edges and
// face (Ericson, Real-Time Collision Detection, Section 5.1.5).
Eigen::Vector3d closest_point_on_triangle(const Eigen::Vector3d& p, const Eigen::Vector3d& a, const Eigen::Vector3d& b,
                                          const Eigen::Vector3d& c);

struct MeshPoint {
    double distance;        // from the query point to the mesh [m]; +inf beyond the horizon
    Eigen::Vector3d point;  // nearest point of the mesh [m]
    int triangle;           // its triangle, -1 beyond the horizon
};

class MeshDistance {
public:
    // `horizon`: the largest distance a query needs exactly [m] (a sphere's radius).
    MeshDistance(TriangleMesh mesh, double horizon);
    // The nearest point of the mesh to p if it lies within the horizon; otherwise distance is +inf
    // (nothing within the horizon).
    MeshPoint nearest(const Eigen::Vector3d& p) const;
    double horizon() const { return horizon_; }
    std::size_t triangles() const { return mesh_.triangles.size(); }
    const TriangleMesh& mesh() const { return mesh_; }

private:
    TriangleMesh mesh_;
    double horizon_, cell_;
    Eigen::Vector3d lo_;
    Eigen::Vector3i n_;
    std::vector<std::vector<int>> cells_;  // triangle indices per cell
    long cell_of(const Eigen::Vector3d& p) const;
};

}  // namespace tribo::geometry
