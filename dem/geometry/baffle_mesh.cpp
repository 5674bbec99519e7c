// mesh_baffle: closed, outward-oriented triangle mesh of the solid helicoid baffle.
#include "dem/geometry/baffle_mesh.h"
#include "dem/geometry/parameter_error.h"

#include "dem/geometry/angles.h"

#include <algorithm>
#include <cmath>
#include <cstdint>
#include <numbers>
#include <sstream>
#include <stdexcept>
#include <string>

namespace tribo::geometry {

namespace {

constexpr int kMaxCount = 100000;       // per direction; guards against absurd step values
constexpr double kCountSlack = 1e-9;    // so that 540 deg / 3 deg gives 180, not 181

[[noreturn]] void reject(const std::string& parameter, double value, const std::string& rule) {
    reject_parameter("BaffleMeshOptions", parameter, value, rule);
}

// ceil(span / step) with a little slack for rounding, at least `minimum`.
int segment_count(const char* option, double span_deg, double step_deg, int minimum) {
    const double n = std::ceil(span_deg / step_deg - kCountSlack);
    if (n > kMaxCount) reject(option, step_deg, "large enough for at most 100000 segments [deg]");
    return std::max(minimum, static_cast<int>(n));
}

// A point of the cross-section loop: offset direction d = a N(s, z) + b u(z) from X(s, z),
// and the ridge vertex it collapses to at the end caps.
struct LoopPoint {
    double s;
    double a;
    double b;
    int ridge;
};

// The stadium loop, M = 2 n_s + 2 n_e points, traversed face +N (s from -R to R), half circle
// around s = R (d = cos psi N + sin psi u, psi from 0 to pi), face -N (s from R to -R), half
// circle around s = -R (d = -cos psi N - sin psi u).
std::vector<LoopPoint> make_loop(double R, int n_s, int n_e) {
    std::vector<LoopPoint> loop;
    loop.reserve(static_cast<std::size_t>(2 * n_s + 2 * n_e));
    const auto s_at = [&](int i) { return R * (static_cast<double>(2 * i - n_s) / n_s); };  // s_i
    for (int i = 0; i <= n_s; ++i) loop.push_back({s_at(i), 1.0, 0.0, i});
    for (int q = 1; q < n_e; ++q) {
        const double psi = std::numbers::pi * q / n_e;
        loop.push_back({R, std::cos(psi), std::sin(psi), n_s});
    }
    for (int i = n_s; i >= 0; --i) loop.push_back({s_at(i), -1.0, 0.0, i});
    for (int q = 1; q < n_e; ++q) {
        const double psi = std::numbers::pi * q / n_e;
        loop.push_back({-R, -std::cos(psi), -std::sin(psi), 0});
    }
    return loop;
}

// Surface point X(s, z) + (t/2) (cos(mu) (a N + b u) + sigma sin(mu) T): the offset of the
// mid-surface point along a unit direction of its normal cone (N, u, T orthonormal).
Eigen::Vector3d surface_point(const HelicoidBaffle& baffle, const LoopPoint& lp, double z,
                              double cos_mu, double sigma_sin_mu) {
    const Eigen::Vector3d d = lp.a * baffle.face_normal(lp.s, z) + lp.b * baffle.strip_direction(z);
    return baffle.point(lp.s, z) +
           0.5 * baffle.thickness() * (cos_mu * d + sigma_sin_mu * baffle.rise_direction(lp.s, z));
}

void add_triangle(TriangleMesh& mesh, std::uint32_t i, std::uint32_t j, std::uint32_t k) {
    if (i == j || j == k || k == i) return;  // collapsed at the ridge
    mesh.triangles.push_back({i, j, k});
}

// Joins ring `lower` to ring `upper` (index maps over the loop). `upward` means the rings
// advance like increasing z, so the winding (P00, P10, P11), (P00, P11, P01) faces outwards:
// its normal ~ (advance direction) x (loop tangent), e.g. T x u = N on the +N face.
void join_rings(TriangleMesh& mesh, const std::vector<std::uint32_t>& lower,
                const std::vector<std::uint32_t>& upper, bool upward) {
    const std::size_t M = lower.size();
    for (std::size_t k = 0; k < M; ++k) {
        const std::size_t k1 = (k + 1) % M;
        const std::uint32_t p00 = lower[k], p01 = lower[k1], p10 = upper[k], p11 = upper[k1];
        if (upward) {
            add_triangle(mesh, p00, p10, p11);
            add_triangle(mesh, p00, p11, p01);
        } else {
            add_triangle(mesh, p00, p11, p10);
            add_triangle(mesh, p00, p01, p11);
        }
    }
}

// Appends the vertices of one ring and returns their indices.
std::vector<std::uint32_t> add_ring(TriangleMesh& mesh, const HelicoidBaffle& baffle,
                                    const std::vector<LoopPoint>& loop, double z, double cos_mu,
                                    double sigma_sin_mu) {
    std::vector<std::uint32_t> ring;
    ring.reserve(loop.size());
    for (const LoopPoint& lp : loop) {
        ring.push_back(static_cast<std::uint32_t>(mesh.vertices.size()));
        mesh.vertices.push_back(surface_point(baffle, lp, z, cos_mu, sigma_sin_mu));
    }
    return ring;
}

// Closes one end (z_end = H with sigma = +1, or 0 with sigma = -1) starting from `ring`.
void add_cap(TriangleMesh& mesh, const HelicoidBaffle& baffle, const std::vector<LoopPoint>& loop,
             std::vector<std::uint32_t> ring, double z_end, double sigma, int n_s, int n_m) {
    const bool upward = sigma > 0.0;
    for (int m = 1; m < n_m; ++m) {
        const double mu = 0.5 * std::numbers::pi * m / n_m;
        std::vector<std::uint32_t> next = add_ring(mesh, baffle, loop, z_end, std::cos(mu),
                                                   sigma * std::sin(mu));
        join_rings(mesh, ring, next, upward);
        ring = std::move(next);
    }
    // Ridge: X(s_i, z_end) + sigma (t/2) T(s_i, z_end), i = 0..n_s.
    const std::uint32_t ridge0 = static_cast<std::uint32_t>(mesh.vertices.size());
    for (int i = 0; i <= n_s; ++i) {
        const double s = baffle.radius() * (static_cast<double>(2 * i - n_s) / n_s);
        mesh.vertices.push_back(baffle.point(s, z_end) +
                                sigma * 0.5 * baffle.thickness() * baffle.rise_direction(s, z_end));
    }
    std::vector<std::uint32_t> ridge;
    ridge.reserve(loop.size());
    for (const LoopPoint& lp : loop) ridge.push_back(ridge0 + static_cast<std::uint32_t>(lp.ridge));
    join_rings(mesh, ring, ridge, upward);
}

}  // namespace

BaffleMeshResolution baffle_mesh_resolution(const HelicoidBaffle& baffle,
                                            const BaffleMeshOptions& options) {
    if (!(options.angle_step_deg > 0.0 && options.angle_step_deg <= 90.0))
        reject("angle_step_deg", options.angle_step_deg, "in (0, 90] [deg]");
    if (!(options.edge_step_deg > 0.0 && options.edge_step_deg <= 180.0))
        reject("edge_step_deg", options.edge_step_deg, "in (0, 180] [deg]");
    const double normal_turn_deg =
        rad_to_deg(2.0 * std::atan(baffle.radius() * std::abs(baffle.twist_rate())));
    BaffleMeshResolution res;
    res.z_slices = segment_count("angle_step_deg", rad_to_deg(std::abs(baffle.twist())),
                                 options.angle_step_deg, 1);
    const double face_step = options.face_step_deg > 0.0 ? options.face_step_deg : options.angle_step_deg;
    if (!(face_step <= 90.0)) reject("face_step_deg", options.face_step_deg, "in (0, 90] [deg], or 0");
    res.s_segments = segment_count("face_step_deg", normal_turn_deg, face_step, 2);
    res.edge_segments = segment_count("edge_step_deg", 180.0, options.edge_step_deg, 1);
    res.cap_rings = segment_count("edge_step_deg", 90.0, options.edge_step_deg, 1);
    return res;
}

TriangleMesh mesh_baffle(const HelicoidBaffle& baffle, const BaffleMeshOptions& options) {
    const BaffleMeshResolution res = baffle_mesh_resolution(baffle, options);
    const int n_z = res.z_slices;
    const int n_s = res.s_segments;
    const int n_e = res.edge_segments;
    const int n_m = res.cap_rings;
    const std::vector<LoopPoint> loop = make_loop(baffle.radius(), n_s, n_e);
    const std::size_t M = loop.size();
    const double H = baffle.height();

    TriangleMesh mesh;
    mesh.vertices.reserve(M * static_cast<std::size_t>(n_z + 1 + 2 * (n_m - 1)) +
                          2 * static_cast<std::size_t>(n_s + 1));
    mesh.triangles.reserve(2 * M * static_cast<std::size_t>(n_z + 2 * (n_m - 1)) +
                           2 * static_cast<std::size_t>(4 * n_s + 2 * n_e));

    // Slices z_j = H j / n_z (exactly 0 and H at the ends), joined by quads.
    std::vector<std::uint32_t> bottom_ring = add_ring(mesh, baffle, loop, 0.0, 1.0, 0.0);
    std::vector<std::uint32_t> ring = bottom_ring;
    for (int j = 1; j <= n_z; ++j) {
        const double z = H * (static_cast<double>(j) / n_z);
        std::vector<std::uint32_t> next = add_ring(mesh, baffle, loop, z, 1.0, 0.0);
        join_rings(mesh, ring, next, true);
        ring = std::move(next);
    }
    add_cap(mesh, baffle, loop, std::move(ring), H, +1.0, n_s, n_m);
    add_cap(mesh, baffle, loop, std::move(bottom_ring), 0.0, -1.0, n_s, n_m);
    return mesh;
}

TriangleMesh mesh_baffle_stack(const BaffleStack& stack, const BaffleMeshOptions& options) {
    TriangleMesh all = mesh_baffle(stack.segment(0), options);
    for (int k = 1; k < stack.size(); ++k) {
        const TriangleMesh m = mesh_baffle(stack.segment(k), options);
        const auto base = static_cast<std::uint32_t>(all.vertices.size());
        for (const Eigen::Vector3d& v : m.vertices) all.vertices.push_back(v + Eigen::Vector3d(0.0, 0.0, stack.z_offset(k)));
        for (const auto& t : m.triangles) all.triangles.push_back({t[0] + base, t[1] + base, t[2] + base});
    }
    return all;
}

void clip_to_bore(TriangleMesh& mesh, double radius) {
    for (Eigen::Vector3d& v : mesh.vertices) {
        const double rho = std::hypot(v.x(), v.y());
        if (rho > radius) {
            v.x() *= radius / rho;
            v.y() *= radius / rho;
        }
    }
}

}  // namespace tribo::geometry
