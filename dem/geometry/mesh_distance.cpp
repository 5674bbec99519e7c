#include "dem/geometry/mesh_distance.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>

namespace tribo::geometry {

using Vec3 = Eigen::Vector3d;

Vec3 closest_point_on_triangle(const Vec3& p, const Vec3& a, const Vec3& b, const Vec3& c) {
    const Vec3 ab = b - a, ac = c - a, ap = p - a;
    const double d1 = ab.dot(ap), d2 = ac.dot(ap);
    if (d1 <= 0.0 && d2 <= 0.0) return a;  // vertex a
    const Vec3 bp = p - b;
    const double d3 = ab.dot(bp), d4 = ac.dot(bp);
    if (d3 >= 0.0 && d4 <= d3) return b;  // vertex b
    const double vc = d1 * d4 - d3 * d2;
    if (vc <= 0.0 && d1 >= 0.0 && d3 <= 0.0) return a + (d1 / (d1 - d3)) * ab;  // edge ab
    const Vec3 cp = p - c;
    const double d5 = ab.dot(cp), d6 = ac.dot(cp);
    if (d6 >= 0.0 && d5 <= d6) return c;  // vertex c
    const double vb = d5 * d2 - d1 * d6;
    if (vb <= 0.0 && d2 >= 0.0 && d6 <= 0.0) return a + (d2 / (d2 - d6)) * ac;  // edge ac
    const double va = d3 * d6 - d5 * d4;
    if (va <= 0.0 && (d4 - d3) >= 0.0 && (d5 - d6) >= 0.0)
        return b + ((d4 - d3) / ((d4 - d3) + (d5 - d6))) * (c - b);  // edge bc
    const double denom = 1.0 / (va + vb + vc);  // the face: barycentric coordinates
    return a + ab * (vb * denom) + ac * (vc * denom);
}

MeshDistance::MeshDistance(TriangleMesh mesh, double horizon) : mesh_(std::move(mesh)), horizon_(horizon) {
    if (!(horizon > 0.0)) throw std::invalid_argument("mesh distance: the horizon must be positive");
    if (mesh_.triangles.empty()) throw std::invalid_argument("mesh distance: an empty mesh");
    Vec3 lo = mesh_.vertices[0], hi = lo;
    for (const Vec3& v : mesh_.vertices) lo = lo.cwiseMin(v), hi = hi.cwiseMax(v);
    lo_ = lo.array() - horizon_;
    const Vec3 size = (hi - lo).array() + 2.0 * horizon_;
    // Cells of side >= horizon, at most about 64^3 of them.
    cell_ = std::max(horizon_, size.maxCoeff() / 64.0);
    for (int k = 0; k < 3; ++k) n_[k] = std::max(1, static_cast<int>(std::ceil(size[k] / cell_)));
    cells_.assign(static_cast<std::size_t>(n_[0]) * n_[1] * n_[2], {});
    for (std::size_t t = 0; t < mesh_.triangles.size(); ++t) {
        const auto& tri = mesh_.triangles[t];
        Vec3 a = mesh_.vertices[tri[0]], b = a;
        for (int k = 1; k < 3; ++k) a = a.cwiseMin(mesh_.vertices[tri[k]]), b = b.cwiseMax(mesh_.vertices[tri[k]]);
        Eigen::Vector3i i0, i1;
        for (int k = 0; k < 3; ++k) {
            i0[k] = std::clamp(static_cast<int>(std::floor((a[k] - horizon_ - lo_[k]) / cell_)), 0, n_[k] - 1);
            i1[k] = std::clamp(static_cast<int>(std::floor((b[k] + horizon_ - lo_[k]) / cell_)), 0, n_[k] - 1);
        }
        for (int x = i0[0]; x <= i1[0]; ++x)
            for (int y = i0[1]; y <= i1[1]; ++y)
                for (int z = i0[2]; z <= i1[2]; ++z)
                    cells_[(static_cast<std::size_t>(x) * n_[1] + y) * n_[2] + z].push_back(static_cast<int>(t));
    }
}

long MeshDistance::cell_of(const Vec3& p) const {
    long index = 0;
    for (int k = 0; k < 3; ++k) {
        const double u = std::floor((p[k] - lo_[k]) / cell_);
        if (!(u >= 0.0 && u < n_[k])) return -1;  // outside the grid: farther than the horizon
        index = index * n_[k] + static_cast<long>(u);
    }
    return index;
}

MeshPoint MeshDistance::nearest(const Vec3& p) const {
    MeshPoint best{std::numeric_limits<double>::infinity(), Vec3::Zero(), -1};
    const long cell = cell_of(p);
    if (cell < 0) return best;
    double best_sq = horizon_ * horizon_;
    for (int t : cells_[static_cast<std::size_t>(cell)]) {
        const auto& tri = mesh_.triangles[t];
        const Vec3 q = closest_point_on_triangle(p, mesh_.vertices[tri[0]], mesh_.vertices[tri[1]], mesh_.vertices[tri[2]]);
        const double d_sq = (q - p).squaredNorm();
        if (d_sq <= best_sq) best_sq = d_sq, best.point = q, best.triangle = t;
    }
    if (best.triangle >= 0) best.distance = std::sqrt(best_sq);
    return best;
}

}  // namespace tribo::geometry
