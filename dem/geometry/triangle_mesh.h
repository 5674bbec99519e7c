#pragma once
// An indexed triangle mesh: shared vertices, triangles as index triples wound counter-clockwise
// seen from the side the surface faces (right-hand rule gives the facet normal).
#include <Eigen/Core>

#include <array>
#include <cstdint>
#include <vector>

namespace tribo::geometry {

struct TriangleMesh {
    std::vector<Eigen::Vector3d> vertices;
    std::vector<std::array<std::uint32_t, 3>> triangles;
};

}  // namespace tribo::geometry
