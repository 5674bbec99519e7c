// mesh_tube: the open cylinder x^2 + y^2 = R^2, z in [z_bottom, z_top], facing the axis.
#include "dem/geometry/tube_mesh.h"

#include <cmath>
#include <numbers>
#include <sstream>
#include <stdexcept>

namespace tribo::geometry {

TriangleMesh mesh_tube(const Tube& tube, double angle_step_deg) {
    if (!(angle_step_deg > 0.0 && angle_step_deg <= 120.0)) {
        std::ostringstream message;
        message << "mesh_tube: angle_step_deg must be in (0, 120] [deg], got " << angle_step_deg;
        throw std::invalid_argument(message.str());
    }
    const double n_real = std::ceil(360.0 / angle_step_deg - 1e-9);
    if (n_real > 1e6) throw std::invalid_argument("mesh_tube: angle_step_deg too small (> 1e6 segments)");
    const int n = static_cast<int>(n_real);
    const double R = tube.radius();

    TriangleMesh mesh;
    mesh.vertices.reserve(2 * static_cast<std::size_t>(n));
    mesh.triangles.reserve(2 * static_cast<std::size_t>(n));
    // Vertices (R cos theta_i, R sin theta_i, z), theta_i = 2 pi i / n; 2i at the bottom, 2i+1 at the top.
    for (int i = 0; i < n; ++i) {
        const double theta = 2.0 * std::numbers::pi * i / n;
        const double x = R * std::cos(theta);
        const double y = R * std::sin(theta);
        mesh.vertices.emplace_back(x, y, tube.z_bottom());
        mesh.vertices.emplace_back(x, y, tube.z_top());
    }
    // Quad i between azimuths i and i+1; winding (b_i, t_i, t_i+1), (b_i, t_i+1, b_i+1) has normal
    // ~ e_z x e_theta = -e_r: towards the axis.
    for (int i = 0; i < n; ++i) {
        const auto b0 = static_cast<std::uint32_t>(2 * i);
        const auto t0 = b0 + 1;
        const auto b1 = static_cast<std::uint32_t>(2 * ((i + 1) % n));
        const auto t1 = b1 + 1;
        mesh.triangles.push_back({b0, t0, t1});
        mesh.triangles.push_back({b0, t1, b1});
    }
    return mesh;
}

}  // namespace tribo::geometry
