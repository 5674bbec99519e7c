// Unit tests of dem/geometry: closest points on the helicoid baffle (against an independent
// brute-force search and against closed forms), the tube, plane and disc, and the STL output.
#define BOOST_TEST_MODULE geometry
#include <boost/test/unit_test.hpp>

#include "dem/geometry/angles.h"
#include "dem/geometry/baffle_mesh.h"
#include "dem/geometry/helicoid_baffle.h"
#include "dem/geometry/plane.h"
#include "dem/geometry/stl_writer.h"
#include "dem/geometry/tube.h"
#include "dem/geometry/tube_mesh.h"

#include <Eigen/Geometry>

#include <algorithm>
#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <ostream>
#include <numbers>
#include <random>
#include <set>
#include <sstream>
#include <stdexcept>
#include <string>
#include <utility>
#include <vector>

// Printing of the part enums in Boost.Test messages (found by argument-dependent lookup).
namespace tribo::geometry {
std::ostream& operator<<(std::ostream& os, BafflePart part) { return os << to_string(part); }
std::ostream& operator<<(std::ostream& os, TubePart part) { return os << to_string(part); }
std::ostream& operator<<(std::ostream& os, DiscPart part) { return os << to_string(part); }
}  // namespace tribo::geometry

using namespace tribo::geometry;
using Eigen::Vector3d;
namespace fs = std::filesystem;

namespace {

constexpr double kR = 9.5e-3;   // default tube radius [m]
constexpr double kH = 45e-3;    // default baffle height [m]
constexpr double kT = 1e-3;     // default thickness [m]

HelicoidBaffleParams params_for(double twist_deg, double phi0 = 0.0) {
    HelicoidBaffleParams p;
    p.twist = deg_to_rad(twist_deg);
    p.phi0 = phi0;
    return p;
}

// The mid-surface written out again, independently of HelicoidBaffle::point:
// X(s, z) = (s cos phi, s sin phi, z), phi = phi0 + twist z / H.
Vector3d mid_surface(const HelicoidBaffleParams& prm, double s, double z) {
    const double phi = prm.phi0 + prm.twist * z / prm.height;
    return {s * std::cos(phi), s * std::sin(phi), z};
}

struct BruteForce {
    double s = 0.0;
    double z = 0.0;
    double distance = 0.0;
    double runner_up_gap = 0.0;  // distance of the best local minimum elsewhere, minus `distance`
};

// Brute force over the rectangle (s, z) in [-R, R] x [0, H], with no use of the helicoid's
// structure: a dense grid of |p - X|^2, every discrete local minimum of the grid (up to the 12
// lowest) as a seed, then zooming 13 x 13 sub-grids (spacing halved per level, 46 levels, down
// to ~1e-18 m, below rounding) around each seed, all samples clamped to the rectangle.
BruteForce brute_force_closest(const HelicoidBaffleParams& prm, const Vector3d& p) {
    constexpr int ns = 200;
    constexpr int nz = 1200;
    const double R = prm.radius;
    const double H = prm.height;
    const auto sq = [&](double s, double z) { return (p - mid_surface(prm, s, z)).squaredNorm(); };
    std::vector<double> grid((ns + 1) * (nz + 1));
    const auto at = [&](int i, int j) -> double& { return grid[static_cast<std::size_t>(j * (ns + 1) + i)]; };
    for (int j = 0; j <= nz; ++j) {
        const double z = H * j / nz;
        for (int i = 0; i <= ns; ++i) at(i, j) = sq(-R + 2.0 * R * i / ns, z);
    }
    std::vector<std::pair<double, std::pair<int, int>>> seeds;
    for (int j = 0; j <= nz; ++j)
        for (int i = 0; i <= ns; ++i) {
            bool local_min = true;
            for (int dj = -1; dj <= 1 && local_min; ++dj)
                for (int di = -1; di <= 1; ++di) {
                    const int ii = i + di, jj = j + dj;
                    if ((di == 0 && dj == 0) || ii < 0 || jj < 0 || ii > ns || jj > nz) continue;
                    if (at(ii, jj) < at(i, j)) { local_min = false; break; }
                }
            if (local_min) seeds.push_back({at(i, j), {i, j}});
        }
    std::sort(seeds.begin(), seeds.end());
    if (seeds.size() > 12) seeds.resize(12);

    std::vector<BruteForce> found;
    for (const auto& seed : seeds) {
        double s = -R + 2.0 * R * seed.second.first / ns;
        double z = H * seed.second.second / nz;
        double best = seed.first;
        double hs = 2.0 * R / ns;
        double hz = H / nz;
        for (int level = 0; level < 46; ++level) {
            double bs = s, bz = z;
            for (int a = -6; a <= 6; ++a)
                for (int b = -6; b <= 6; ++b) {
                    const double ts = std::clamp(s + a * hs, -R, R);
                    const double tz = std::clamp(z + b * hz, 0.0, H);
                    const double v = sq(ts, tz);
                    if (v < best) { best = v; bs = ts; bz = tz; }
                }
            s = bs;
            z = bz;
            hs *= 0.5;
            hz *= 0.5;
        }
        found.push_back({s, z, std::sqrt(best), 0.0});
    }
    std::sort(found.begin(), found.end(),
              [](const BruteForce& x, const BruteForce& y) { return x.distance < y.distance; });
    BruteForce out = found.front();
    out.runner_up_gap = std::numeric_limits<double>::infinity();
    for (const BruteForce& other : found)
        if ((mid_surface(prm, other.s, other.z) - mid_surface(prm, out.s, out.z)).norm() > 1e-7)
            out.runner_up_gap = std::min(out.runner_up_gap, other.distance - out.distance);
    return out;
}

Vector3d random_unit(std::mt19937_64& rng) {
    std::normal_distribution<double> normal(0.0, 1.0);
    Vector3d v;
    do v = Vector3d(normal(rng), normal(rng), normal(rng));
    while (v.norm() < 1e-6);
    return v.normalized();
}

// Checks that a query result is self-consistent: point = X(s, z) on the bounded rectangle,
// p - point = distance * normal with a unit normal.
void check_consistent(const HelicoidBaffle& baffle, const Vector3d& p, const BaffleClosestPoint& q) {
    // Tolerance 1e-15 m: the same formula in double precision, coordinates ~1e-2 m (eps ~ 2e-18 m).
    BOOST_TEST((q.point - mid_surface(baffle.params(), q.s, q.z)).norm() <= 1e-15);
    BOOST_TEST(std::abs(q.s) <= baffle.radius());
    BOOST_TEST((q.z >= 0.0 && q.z <= baffle.height()));
    // Tolerance 1e-15: a normalised vector and its rebuild, rounding only.
    BOOST_TEST(std::abs(q.normal.norm() - 1.0) <= 1e-15);
    BOOST_TEST((p - q.point - q.distance * q.normal).norm() <= 1e-15);
}

const std::vector<double> kPaperTwistsDeg = {180.0, 270.0, 360.0, 450.0, 540.0, -360.0};

}  // namespace

// ---------------------------------------------------------------------------------------------
BOOST_AUTO_TEST_SUITE(helicoid_bruteforce)

// (a) Random points near the baffle and anywhere in the tube: the query agrees with the
// brute-force search. The paper's twists, negative ones, a nearly flat one and a strong one;
// a nonzero phi0 for some.
BOOST_AUTO_TEST_CASE(matches_brute_force_search) {
    const std::vector<std::pair<double, double>> cases = {
        {180.0, 0.0}, {270.0, 0.0}, {360.0, 0.3}, {450.0, 0.0}, {540.0, -1.1},
        {-360.0, 0.0}, {-540.0, 2.0}, {30.0, 0.0}, {900.0, 0.0}};
    std::mt19937_64 rng(20240917);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    double worst_distance_error = 0.0;
    double worst_point_error = 0.0;
    int compared_points = 0;
    for (const auto& [twist_deg, phi0] : cases) {
        const HelicoidBaffleParams prm = params_for(twist_deg, phi0);
        const HelicoidBaffle baffle(prm);
        for (int n = 0; n < 200; ++n) {
            Vector3d p;
            if (n < 100) {
                // Near the (extended) mid-surface: a point of it with s in [-1.1R, 1.1R] and
                // z in [-2, H + 2] mm, displaced by up to 3 mm in a random direction.
                const double s = (2.0 * unit(rng) - 1.0) * 1.1 * kR;
                const double z = -2e-3 + unit(rng) * (kH + 4e-3);
                p = mid_surface(prm, s, z) + 3e-3 * unit(rng) * random_unit(rng);
            } else {
                // Anywhere in the tube, 3 mm beyond either end.
                const double rho = kR * std::sqrt(unit(rng));
                const double th = 2.0 * std::numbers::pi * unit(rng);
                p = Vector3d(rho * std::cos(th), rho * std::sin(th), -3e-3 + unit(rng) * (kH + 6e-3));
            }
            const BaffleClosestPoint q = baffle.closest_point(p);
            const BruteForce bf = brute_force_closest(prm, p);
            BOOST_TEST_CONTEXT("twist " << twist_deg << " deg, p = (" << p.transpose() << ")") {
                check_consistent(baffle, p, q);
                // Tolerance 1e-9 m (the requirement; 1e-6 of a particle radius): the brute force
                // resolves the distance to ~1e-12 m (zoom below 1e-17 m in s, z; the distance is
                // quadratic in the location error at a minimum).
                BOOST_TEST(std::abs(q.distance - bf.distance) <= 1e-9);
                // The query is exact, the brute force samples real surface points, so the query
                // may never be worse; 1e-13 m allows rounding of both.
                BOOST_TEST(q.distance <= bf.distance + 1e-13);
                worst_distance_error = std::max(worst_distance_error, std::abs(q.distance - bf.distance));
                // Locations are only comparable where the minimum is unique: a runner-up local
                // minimum more than 1e-6 m farther. Tolerance 1e-9 m: the brute force location is
                // limited by the flatness of |p - X|^2 at its minimum (~sqrt(eps) * distance ~
                // 5e-11 m for distances of a few mm).
                if (bf.runner_up_gap > 1e-6) {
                    const double e = (q.point - mid_surface(prm, bf.s, bf.z)).norm();
                    BOOST_TEST(e <= 1e-9);
                    worst_point_error = std::max(worst_point_error, e);
                    ++compared_points;
                }
            }
        }
    }
    BOOST_TEST_MESSAGE("brute force: worst |d - d_bf| = " << worst_distance_error
                       << " m, worst |X - X_bf| = " << worst_point_error << " m over "
                       << compared_points << " unique minima");
}

// The reduction to the height z alone (f(z) = squared distance to the segment at height z,
// already validated against the 2D search above) scanned densely: many more points, including
// points outside the tube (rho up to 1.5 R, the clamped branch) and beyond both ends, test the
// global part of the search (valley cores, window, pruning).
BOOST_AUTO_TEST_CASE(matches_dense_height_scan) {
    std::mt19937_64 rng(4242);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (double twist_deg : {180.0, 360.0, 540.0, -450.0, 900.0}) {
        const HelicoidBaffleParams prm = params_for(twist_deg, 0.9);
        const HelicoidBaffle baffle(prm);
        // f(z) written out: s = clamp(p . u, -R, R), f = |p - (s u, z)|^2.
        const auto f = [&](const Vector3d& p, double z) {
            const double phi = prm.phi0 + prm.twist * z / prm.height;
            const double s = std::clamp(p.x() * std::cos(phi) + p.y() * std::sin(phi), -kR, kR);
            return (p - Vector3d(s * std::cos(phi), s * std::sin(phi), z)).squaredNorm();
        };
        for (int n = 0; n < 600; ++n) {
            const double rho = 1.5 * kR * std::sqrt(unit(rng));
            const double th = 2.0 * std::numbers::pi * unit(rng);
            const Vector3d p(rho * std::cos(th), rho * std::sin(th), -5e-3 + unit(rng) * (kH + 10e-3));
            // Samples every 10 um (local minima of f are >= ~1 mm apart), then golden-section
            // search in the two cells around every sampled local minimum.
            constexpr int m = 4500;
            std::vector<double> v(m + 1);
            for (int i = 0; i <= m; ++i) v[i] = f(p, kH * i / m);
            double best = std::numeric_limits<double>::infinity();
            for (int i = 0; i <= m; ++i) {
                if ((i > 0 && v[i - 1] < v[i]) || (i < m && v[i + 1] < v[i])) continue;
                double a = kH * std::max(0, i - 1) / m, b = kH * std::min(m, i + 1) / m;
                for (int it = 0; it < 80; ++it) {
                    const double c = b - 0.6180339887498949 * (b - a), d = a + 0.6180339887498949 * (b - a);
                    if (f(p, c) < f(p, d)) b = d; else a = c;
                }
                best = std::min({best, v[i], f(p, 0.5 * (a + b))});
            }
            const BaffleClosestPoint q = baffle.closest_point(p);
            BOOST_TEST_CONTEXT("twist " << twist_deg << ", p = (" << p.transpose() << ")") {
                check_consistent(baffle, p, q);
                // Tolerance 1e-9 m as in matches_brute_force_search; 80 golden-section steps
                // shrink each 20 um bracket below 1e-15 m, leaving the value exact to rounding.
                BOOST_TEST(std::abs(q.distance - std::sqrt(best)) <= 1e-9);
            }
        }
    }
}

// A finite max_distance leaves the result exact when the true distance is within it, and
// otherwise returns a surface point farther than max_distance.
BOOST_AUTO_TEST_CASE(max_distance_cutoff_is_exact_within_range) {
    const HelicoidBaffle baffle(params_for(540.0));
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (int n = 0; n < 2000; ++n) {
        const double rho = kR * std::sqrt(unit(rng));
        const double th = 2.0 * std::numbers::pi * unit(rng);
        const Vector3d p(rho * std::cos(th), rho * std::sin(th), -3e-3 + unit(rng) * (kH + 6e-3));
        const BaffleClosestPoint exact = baffle.closest_point(p);
        const double cutoff = 2e-3;
        const BaffleClosestPoint cut = baffle.closest_point(p, cutoff);
        BOOST_TEST_CONTEXT("p = (" << p.transpose() << ")") {
            check_consistent(baffle, p, cut);
            if (exact.distance <= cutoff) {
                // Same algorithm on a sub-window holding the same minimiser: identical result
                // up to the Newton stopping step (1e-15 m in z), hence 1e-13 m.
                BOOST_TEST(std::abs(cut.distance - exact.distance) <= 1e-13);
            } else {
                BOOST_TEST(cut.distance > cutoff);
            }
        }
    }
}

BOOST_AUTO_TEST_SUITE_END()

// ---------------------------------------------------------------------------------------------
BOOST_AUTO_TEST_SUITE(helicoid_analytic)

// (b) p = X(s0, z0) + delta N(s0, z0) with |delta| <= 1 mm (well inside the focal distance
// 1/|k| >= 4.8 mm and half the gap between turns) has X(s0, z0) as closest point, distance |delta|
// and normal sign(delta) N.
BOOST_AUTO_TEST_CASE(offset_along_face_normal) {
    std::mt19937_64 rng(12345);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (double twist_deg : {180.0, 270.0, 360.0, 450.0, 540.0, -360.0, -540.0}) {
        const HelicoidBaffle baffle(params_for(twist_deg, 0.7));
        for (int n = 0; n < 300; ++n) {
            const double s0 = (2.0 * unit(rng) - 1.0) * 0.9 * kR;
            const double z0 = 2e-3 + unit(rng) * (kH - 4e-3);
            const double delta = (2.0 * unit(rng) - 1.0) * 1e-3;
            const Vector3d N = baffle.face_normal(s0, z0);
            const Vector3d p = baffle.point(s0, z0) + delta * N;
            const BaffleClosestPoint q = baffle.closest_point(p);
            BOOST_TEST_CONTEXT("twist " << twist_deg << ", s0 " << s0 << ", z0 " << z0 << ", delta " << delta) {
                check_consistent(baffle, p, q);
                // Tolerance 1e-12 m on (s, z): Newton stops at steps below 1e-15 m and the
                // minimum is well conditioned here (f''/2 >= 1 - k^2 delta^2 > 0.95).
                BOOST_TEST(std::abs(q.s - s0) <= 1e-12);
                BOOST_TEST(std::abs(q.z - z0) <= 1e-12);
                // Tolerance 1e-15 m: distance of a point built at |delta| from the surface, rounding only.
                BOOST_TEST(std::abs(q.distance - std::abs(delta)) <= 1e-15);
                // The normal is (p - X) / |delta|: an error e in z moves X by e |X_z| (|X_z| < 3),
                // with e below the 1e-15 m stopping step, so the tolerance is 1e-14 m / |delta|.
                if (std::abs(delta) > 1e-9)
                    BOOST_TEST((q.normal - (delta > 0 ? 1.0 : -1.0) * N).norm() <= 1e-14 / std::abs(delta));
                BOOST_TEST(q.part == BafflePart::Face);
            }
        }
    }
}

// A point on the mid-surface: distance 0 (to rounding) and the +N face normal.
BOOST_AUTO_TEST_CASE(point_on_mid_surface) {
    const HelicoidBaffle baffle(params_for(360.0));
    const Vector3d p = baffle.point(3e-3, 20e-3);
    const BaffleClosestPoint q = baffle.closest_point(p);
    // Tolerance 1e-17 m: p is X itself, recomputed in double precision.
    BOOST_TEST(q.distance <= 1e-17);
    BOOST_TEST((q.normal - baffle.face_normal(3e-3, 20e-3)).norm() <= 1e-15);  // rounding only
}

// The frame (u, T, N) is orthonormal, right-handed (N x T = u), T is along X_z and N is normal to
// X_s and X_z (finite differences).
BOOST_AUTO_TEST_CASE(surface_frame) {
    const HelicoidBaffle baffle(params_for(450.0, 0.2));
    for (double s : {-kR, -3e-3, 0.0, 5e-3, kR})
        for (double z : {0.0, 11e-3, kH}) {
            const Vector3d u = baffle.strip_direction(z);
            const Vector3d T = baffle.rise_direction(s, z);
            const Vector3d N = baffle.face_normal(s, z);
            // Tolerance 1e-15: unit vectors from closed forms, rounding only.
            BOOST_TEST(std::abs(u.dot(T)) <= 1e-15);
            BOOST_TEST(std::abs(u.dot(N)) <= 1e-15);
            BOOST_TEST(std::abs(T.dot(N)) <= 1e-15);
            BOOST_TEST((N.cross(T) - u).norm() <= 1e-15);
            // Central differences with h = 1e-6 m: truncation ~ h^2 |X'''| ~ 1e-12 * k^3 R ~ 1e-7;
            // tolerance 1e-6.
            const double h = 1e-6;
            const Vector3d Xz = (baffle.point(s, z + h) - baffle.point(s, z - h)) / (2 * h);
            BOOST_TEST((Xz.normalized() - T).norm() <= 1e-6);
            BOOST_TEST(std::abs(Xz.dot(N)) <= 1e-6);
        }
}

BOOST_AUTO_TEST_SUITE_END()

// ---------------------------------------------------------------------------------------------
BOOST_AUTO_TEST_SUITE(helicoid_edges)

// (c) Above the top edge, below the bottom edge, beyond the side edges and at the corners: the
// closest point is the edge point and the distance is the distance to the edge line.
// Displacements h <= 0.8 mm along directions of the edge's normal cone, so no other part of
// the surface is closer (the next turn is >= 6 mm away).
BOOST_AUTO_TEST_CASE(edges_and_corners) {
    std::mt19937_64 rng(99);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    for (double twist_deg : kPaperTwistsDeg) {
        const HelicoidBaffle baffle(params_for(twist_deg, -0.4));
        for (int n = 0; n < 100; ++n) {
            const double s0 = (2.0 * unit(rng) - 1.0) * 0.95 * kR;
            const double z0 = 1e-3 + unit(rng) * (kH - 2e-3);
            const double h = 1e-5 + unit(rng) * 0.8e-3;
            const double gamma = (2.0 * unit(rng) - 1.0) * 0.45 * std::numbers::pi;  // tilt, |gamma| < 90 deg
            BOOST_TEST_CONTEXT("twist " << twist_deg << ", s0 " << s0 << ", z0 " << z0 << ", h " << h
                                        << ", gamma " << gamma) {
                // Straight above the top edge: z = H, s = s0, distance h, normal +z.
                {
                    const Vector3d p = baffle.point(s0, kH) + Vector3d(0, 0, h);
                    const BaffleClosestPoint q = baffle.closest_point(p);
                    check_consistent(baffle, p, q);
                    BOOST_TEST(q.z == kH);                          // clamped exactly
                    BOOST_TEST(std::abs(q.s - s0) <= 1e-15);         // projection, rounding only
                    BOOST_TEST(std::abs(q.distance - h) <= 1e-15);   // rounding only
                    // Normal = (p - X) / h: rounding ~1e-18 m over h >= 1e-5 m, so 1e-10 is ample.
                    BOOST_TEST((q.normal - Vector3d::UnitZ()).norm() <= 1e-10);
                    BOOST_TEST(q.part == BafflePart::TopEdge);
                }
                // Above the top edge, tilted in the edge's normal plane: cos(g) T + sin(g) N.
                {
                    const Vector3d dir = std::cos(gamma) * baffle.rise_direction(s0, kH) +
                                         std::sin(gamma) * baffle.face_normal(s0, kH);
                    const Vector3d p = baffle.point(s0, kH) + h * dir;
                    const BaffleClosestPoint q = baffle.closest_point(p);
                    check_consistent(baffle, p, q);
                    BOOST_TEST(q.z == kH);
                    BOOST_TEST(std::abs(q.s - s0) <= 1e-15);
                    BOOST_TEST(std::abs(q.distance - h) <= 1e-15);
                    BOOST_TEST((q.normal - dir).norm() <= 1e-10);
                    BOOST_TEST(q.part == BafflePart::TopEdge);
                }
                // Below the bottom edge, tilted: -cos(g) T + sin(g) N.
                {
                    const Vector3d dir = -std::cos(gamma) * baffle.rise_direction(s0, 0.0) +
                                         std::sin(gamma) * baffle.face_normal(s0, 0.0);
                    const Vector3d p = baffle.point(s0, 0.0) + h * dir;
                    const BaffleClosestPoint q = baffle.closest_point(p);
                    check_consistent(baffle, p, q);
                    BOOST_TEST(q.z == 0.0);
                    BOOST_TEST(std::abs(q.s - s0) <= 1e-15);
                    BOOST_TEST(std::abs(q.distance - h) <= 1e-15);
                    BOOST_TEST((q.normal - dir).norm() <= 1e-10);
                    BOOST_TEST(q.part == BafflePart::BottomEdge);
                }
                // Beyond a side edge (s = +-R), tilted in the helix's normal plane:
                // +-cos(g) u + sin(g) N. Tolerance 1e-12 m on z: Newton on a convex stretch.
                for (double side : {1.0, -1.0}) {
                    const Vector3d dir = side * std::cos(gamma) * baffle.strip_direction(z0) +
                                         std::sin(gamma) * baffle.face_normal(side * kR, z0);
                    const Vector3d p = baffle.point(side * kR, z0) + h * dir;
                    const BaffleClosestPoint q = baffle.closest_point(p);
                    check_consistent(baffle, p, q);
                    BOOST_TEST(q.s == side * kR);
                    BOOST_TEST(std::abs(q.z - z0) <= 1e-12);
                    BOOST_TEST(std::abs(q.distance - h) <= 1e-15);
                    // z is found iteratively (error < 1e-15 m, moving X by < 3e-15 m), over h >= 1e-5 m.
                    BOOST_TEST((q.normal - dir).norm() <= 1e-9);
                    BOOST_TEST(q.part == BafflePart::SideEdge);
                }
                // Corners: directions of the corner's normal cone, with components >= 0 along the
                // outward u (side) and T (top) or -T (bottom).
                for (double side : {1.0, -1.0})
                    for (double end : {0.0, kH}) {
                        const double up = end > 0.0 ? 1.0 : -1.0;
                        const double chi = unit(rng) * 0.5 * std::numbers::pi;
                        const Vector3d dir =
                            std::sin(gamma) * baffle.face_normal(side * kR, end) +
                            std::cos(gamma) * (std::cos(chi) * up * baffle.rise_direction(side * kR, end) +
                                               std::sin(chi) * side * baffle.strip_direction(end));
                        const Vector3d p = baffle.point(side * kR, end) + h * dir;
                        const BaffleClosestPoint q = baffle.closest_point(p);
                        check_consistent(baffle, p, q);
                        BOOST_TEST(q.s == side * kR);
                        BOOST_TEST(q.z == end);
                        BOOST_TEST(std::abs(q.distance - h) <= 1e-15);
                        BOOST_TEST(q.part == BafflePart::Corner);
                    }
            }
        }
    }
}

// Far above or below the baffle (beyond any window): the closest point is on the end edge.
BOOST_AUTO_TEST_CASE(far_outside_the_height) {
    const HelicoidBaffle baffle(params_for(270.0));
    const Vector3d above = baffle.point(-2e-3, kH) + Vector3d(0, 0, 0.1);
    const BaffleClosestPoint qa = baffle.closest_point(above);
    BOOST_TEST(qa.z == kH);
    BOOST_TEST(std::abs(qa.distance - 0.1) <= 1e-15);  // rounding only
    BOOST_TEST(qa.part == BafflePart::TopEdge);
    const Vector3d below = baffle.point(4e-3, 0.0) - Vector3d(0, 0, 0.1);
    const BaffleClosestPoint qb = baffle.closest_point(below);
    BOOST_TEST(qb.z == 0.0);
    BOOST_TEST(std::abs(qb.distance - 0.1) <= 1e-15);
    BOOST_TEST(qb.part == BafflePart::BottomEdge);
}

BOOST_AUTO_TEST_SUITE_END()

// ---------------------------------------------------------------------------------------------
BOOST_AUTO_TEST_SUITE(helicoid_inputs)

namespace {
// True when `call` throws std::invalid_argument whose message holds every word of `words`.
template <class F>
bool rejects(F call, const std::vector<std::string>& words) {
    try {
        call();
    } catch (const std::invalid_argument& e) {
        const std::string what = e.what();
        for (const auto& w : words)
            if (what.find(w) == std::string::npos) return false;
        return true;
    }
    return false;
}
}  // namespace

BOOST_AUTO_TEST_CASE(constructor_rejects_bad_parameters) {
    const auto make = [](HelicoidBaffleParams p) { return [p] { HelicoidBaffle b(p); }; };
    HelicoidBaffleParams p = params_for(360.0);
    HelicoidBaffleParams bad = p;
    bad.twist = 0.0;
    BOOST_TEST(rejects(make(bad), {"twist", "0"}));
    bad = p;
    bad.twist = std::numeric_limits<double>::infinity();
    BOOST_TEST(rejects(make(bad), {"twist", "inf"}));
    bad = p;
    bad.radius = -1e-3;
    BOOST_TEST(rejects(make(bad), {"radius", "-0.001"}));
    bad = p;
    bad.height = 0.0;
    BOOST_TEST(rejects(make(bad), {"height", "0"}));
    bad = p;
    bad.thickness = 0.0;
    BOOST_TEST(rejects(make(bad), {"thickness", "0"}));
    bad = p;
    bad.thickness = 0.02;
    BOOST_TEST(rejects(make(bad), {"thickness", "0.02", "radius"}));
    bad = p;
    bad.phi0 = std::nan("");
    BOOST_TEST(rejects(make(bad), {"phi0", "nan"}));
    BOOST_TEST(!rejects(make(p), {}));

    const HelicoidBaffle baffle(p);
    BOOST_TEST(rejects([&] { baffle.closest_point(Vector3d(std::nan(""), 0, 0)); }, {"finite"}));
    BOOST_TEST(rejects([&] { baffle.closest_point(Vector3d::Zero(), -1.0); }, {"max_distance"}));

    BOOST_TEST(rejects([] { Tube t(0.0, 0.0, 1.0); }, {"radius", "0"}));
    BOOST_TEST(rejects([] { Tube t(1.0, 2.0, 1.0); }, {"z_top", "1", "z_bottom"}));
    BOOST_TEST(rejects([] { Plane pl(Vector3d::Zero(), Vector3d::Zero()); }, {"normal"}));
    BOOST_TEST(rejects([] { Disc d(Vector3d::Zero(), Vector3d::UnitZ(), -2.0); }, {"radius", "-2"}));

    BaffleMeshOptions options;
    options.angle_step_deg = 0.0;
    BOOST_TEST(rejects([&] { mesh_baffle(baffle, options); }, {"angle_step_deg", "0"}));
    options = {};
    options.edge_step_deg = 200.0;
    BOOST_TEST(rejects([&] { mesh_baffle(baffle, options); }, {"edge_step_deg", "200"}));
}

BOOST_AUTO_TEST_SUITE_END()

// ---------------------------------------------------------------------------------------------
BOOST_AUTO_TEST_SUITE(tube_plane_disc)

// (d) Tube: q = R e_r + clamp(z) e_z, distance sqrt((R - rho)^2 + dz^2). Tolerances 1e-15 m:
// closed forms evaluated two ways, coordinates ~1e-2 m.
BOOST_AUTO_TEST_CASE(tube_closest_point) {
    const Tube tube(kR, -5e-3, 50e-3);
    const double th = 0.8;
    const Vector3d er(std::cos(th), std::sin(th), 0.0);
    {
        const Vector3d p = 4e-3 * er + Vector3d(0, 0, 20e-3);  // inside, within the height
        const TubeClosestPoint q = tube.closest_point(p);
        BOOST_TEST((q.point - (kR * er + Vector3d(0, 0, 20e-3))).norm() <= 1e-15);
        BOOST_TEST(std::abs(q.distance - (kR - 4e-3)) <= 1e-15);
        BOOST_TEST(std::abs(q.radial_gap - (kR - 4e-3)) <= 1e-15);
        BOOST_TEST((q.normal + er).norm() <= 1e-12);  // inward; rounding / distance
        BOOST_TEST(q.part == TubePart::Wall);
    }
    {
        const Vector3d p = 7e-3 * er + Vector3d(0, 0, -8e-3);  // below the bottom rim
        const TubeClosestPoint q = tube.closest_point(p);
        BOOST_TEST((q.point - (kR * er + Vector3d(0, 0, -5e-3))).norm() <= 1e-15);
        BOOST_TEST(std::abs(q.distance - std::hypot(kR - 7e-3, 3e-3)) <= 1e-15);
        BOOST_TEST(q.part == TubePart::BottomRim);
    }
    {
        const Vector3d p = 2e-3 * er + Vector3d(0, 0, 51e-3);  // above the top rim
        const TubeClosestPoint q = tube.closest_point(p);
        BOOST_TEST(std::abs(q.distance - std::hypot(kR - 2e-3, 1e-3)) <= 1e-15);
        BOOST_TEST(q.part == TubePart::TopRim);
    }
    {
        const Vector3d p = 11e-3 * er + Vector3d(0, 0, 1e-3);  // outside the wall
        const TubeClosestPoint q = tube.closest_point(p);
        BOOST_TEST(std::abs(q.distance - (11e-3 - kR)) <= 1e-15);
        BOOST_TEST(std::abs(q.radial_gap + (11e-3 - kR)) <= 1e-15);
        BOOST_TEST((q.normal - er).norm() <= 1e-12);
    }
    {
        const TubeClosestPoint q = tube.closest_point(Vector3d(0, 0, 3e-3));  // on the axis
        BOOST_TEST(std::abs(q.distance - kR) <= 1e-15);
        BOOST_TEST((q.normal + Vector3d::UnitX()).norm() <= 1e-15);
    }
    {
        const TubeClosestPoint q = tube.closest_point(kR * er);  // on the wall
        BOOST_TEST(q.distance <= 1e-17);  // rounding of cos, sin times R
        BOOST_TEST((q.normal + er).norm() <= 1e-15);
    }
}

// Plane: q = p - ((p - o) . n) n. Tolerance 1e-15 m (rounding).
BOOST_AUTO_TEST_CASE(plane_closest_point) {
    const Plane plane(Vector3d(0, 0, 1e-3), Vector3d(0, 0, 2.0));  // normal normalised to +z
    const PlaneClosestPoint q = plane.closest_point(Vector3d(3e-3, -2e-3, 4e-3));
    BOOST_TEST((plane.normal() - Vector3d::UnitZ()).norm() <= 1e-15);
    BOOST_TEST(std::abs(q.signed_distance - 3e-3) <= 1e-15);
    BOOST_TEST((q.point - Vector3d(3e-3, -2e-3, 1e-3)).norm() <= 1e-15);
    const Plane tilted(Vector3d(1, 2, 3), Vector3d(1, 1, 0));
    const Vector3d n = Vector3d(1, 1, 0).normalized();
    const Vector3d p = Vector3d(1, 2, 3) + 0.5 * n + Vector3d(-1, 1, 7);  // (-1, 1, 7) is in-plane
    BOOST_TEST(std::abs(tilted.signed_distance(p) - 0.5) <= 1e-15);
    BOOST_TEST((tilted.closest_point(p).point - (Vector3d(1, 2, 3) + Vector3d(-1, 1, 7))).norm() <= 1e-14);
}

// Disc: face when the projection is inside, rim otherwise. Tolerance 1e-15 m (rounding).
BOOST_AUTO_TEST_CASE(disc_closest_point) {
    const Disc disc(Vector3d(0, 0, -5e-3), Vector3d(0, 0, 1), kR);
    {
        const DiscClosestPoint q = disc.closest_point(Vector3d(2e-3, 1e-3, -4e-3));
        BOOST_TEST(q.part == DiscPart::Face);
        BOOST_TEST(std::abs(q.distance - 1e-3) <= 1e-15);
        BOOST_TEST(std::abs(q.height - 1e-3) <= 1e-15);
        BOOST_TEST((q.normal - Vector3d::UnitZ()).norm() <= 1e-12);
    }
    {
        const DiscClosestPoint q = disc.closest_point(Vector3d(12e-3, 0, -7e-3));
        BOOST_TEST(q.part == DiscPart::Rim);
        BOOST_TEST((q.point - Vector3d(kR, 0, -5e-3)).norm() <= 1e-15);
        BOOST_TEST(std::abs(q.distance - std::hypot(12e-3 - kR, 2e-3)) <= 1e-15);
    }
}

BOOST_AUTO_TEST_SUITE_END()

// ---------------------------------------------------------------------------------------------
BOOST_AUTO_TEST_SUITE(stl_output)

namespace {

struct StlFile {
    std::string name;
    std::vector<std::array<std::string, 3>> vertex_text;  // per facet, as printed
    std::vector<std::array<Vector3d, 3>> vertices;
    std::vector<Vector3d> normals;
    bool closed = false;  // "endsolid" seen
};

StlFile read_stl(const fs::path& path) {
    std::ifstream in(path);
    BOOST_REQUIRE(in.good());
    StlFile out;
    std::string line;
    std::array<std::string, 3> text;
    std::array<Vector3d, 3> corner;
    int k = 0;
    while (std::getline(in, line)) {
        std::istringstream ls(line);
        std::string word;
        ls >> word;
        if (word == "solid") {
            ls >> out.name;
        } else if (word == "facet") {
            std::string normal_word;
            double x, y, z;
            ls >> normal_word >> x >> y >> z;
            out.normals.emplace_back(x, y, z);
            k = 0;
        } else if (word == "vertex") {
            std::string xs, ys, zs;
            ls >> xs >> ys >> zs;
            BOOST_REQUIRE(k < 3);
            text[k] = xs + " " + ys + " " + zs;
            corner[k] = Vector3d(std::strtod(xs.c_str(), nullptr), std::strtod(ys.c_str(), nullptr),
                                 std::strtod(zs.c_str(), nullptr));
            if (++k == 3) {
                out.vertex_text.push_back(text);
                out.vertices.push_back(corner);
            }
        } else if (word == "endsolid") {
            out.closed = true;
        }
    }
    return out;
}

// Every directed edge appears once and its reverse once: closed, consistently oriented surface.
bool watertight(const StlFile& stl) {
    std::map<std::string, int> id;
    std::set<std::pair<int, int>> edges;
    for (const auto& facet : stl.vertex_text) {
        std::array<int, 3> v{};
        for (int i = 0; i < 3; ++i) v[i] = id.emplace(facet[i], static_cast<int>(id.size())).first->second;
        for (int i = 0; i < 3; ++i)
            if (!edges.insert({v[i], v[(i + 1) % 3]}).second) return false;
    }
    for (const auto& e : edges)
        if (!edges.count({e.second, e.first})) return false;
    return true;
}

fs::path scratch_dir(const std::string& tag) {
    const fs::path dir = fs::temp_directory_path() / ("tribo_test_geometry_" + tag + "_" +
                                                      std::to_string(std::random_device{}()));
    fs::create_directories(dir);
    return dir;
}

// Expected count for resolution (n_z, n_s, n_e, n_m), M = 2 n_s + 2 n_e loop points:
// n_z M side quads, per end (n_m - 1) M quads plus the last band of 2 n_s quads (face edges)
// and 2 n_e triangles (side edges collapse onto one ridge vertex); two triangles per quad.
std::size_t expected_baffle_triangles(int n_z, int n_s, int n_e, int n_m) {
    const std::size_t M = 2 * n_s + 2 * n_e;
    return 2 * n_z * M + 2 * (2 * M * (n_m - 1) + 4 * n_s + 2 * n_e);
}

// How far an STL vertex is from where it belongs: inside the bore, at distance t/2 from the
// mid-surface; on the bore (the STL cuts the rounded side edges to it, clip_to_bore), inside the
// solid. Vertices within 1e-12 R of the bore count as on it (the radial scaling's rounding).
double stl_vertex_error(const HelicoidBaffle& baffle, const Vector3d& v, double distance) {
    const double half_t = 0.5 * baffle.thickness();
    if (std::hypot(v.x(), v.y()) < baffle.radius() * (1.0 - 1e-12)) return std::abs(distance - half_t);
    return std::max(0.0, distance - half_t);
}

}  // namespace

// (e) The baffle's STL: expected triangle count, every vertex at distance t/2 from the
// mid-surface (or inside the solid where the STL is cut to the bore), closed and outward oriented.
BOOST_AUTO_TEST_CASE(baffle_stl) {
    const fs::path dir = scratch_dir("baffle");
    const HelicoidBaffleParams prm = params_for(360.0);
    const HelicoidBaffle baffle(prm);
    const fs::path path = dir / "baffle.stl";
    write_baffle_stl(path, baffle);
    // Resolution by hand for 360 deg, R = 9.5 mm, H = 45 mm and the default steps (3, 30 deg):
    // n_z = 360 / 3 = 120; R k = 9.5e-3 * 2 pi / 45e-3 = 1.3265, 2 atan(1.3265) = 105.96 deg,
    // n_s = ceil(105.96 / 3) = 36; n_e = 180 / 30 = 6; n_m = 90 / 30 = 3.
    // M = 2*36 + 2*6 = 84; triangles = 2*120*84 + 2*(2*84*2 + 4*36 + 2*6) = 20160 + 984 = 21144.
    const BaffleMeshResolution res = baffle_mesh_resolution(baffle, {});
    BOOST_TEST(res.z_slices == 120);
    BOOST_TEST(res.s_segments == 36);
    BOOST_TEST(res.edge_segments == 6);
    BOOST_TEST(res.cap_rings == 3);
    BOOST_TEST(expected_baffle_triangles(120, 36, 6, 3) == 21144u);

    const StlFile stl = read_stl(path);
    BOOST_TEST(stl.name == "baffle");
    BOOST_TEST(stl.closed);
    BOOST_TEST(stl.vertices.size() == 21144u);
    BOOST_TEST(stl.normals.size() == 21144u);
    BOOST_TEST(watertight(stl));

    double worst = 0.0;
    int outward = 0;
    for (std::size_t f = 0; f < stl.vertices.size(); ++f) {
        const auto& tri = stl.vertices[f];
        for (const Vector3d& v : tri)
            worst = std::max(worst, stl_vertex_error(baffle, v, baffle.closest_point(v).distance));
        // Facet normal as printed: unit and along (b - a) x (c - a). Tolerance 1e-12: shortest
        // round-trip printing is exact, so only the rounding of the cross product remains.
        const Vector3d n = (tri[1] - tri[0]).cross(tri[2] - tri[0]).normalized();
        BOOST_TEST((stl.normals[f] - n).norm() <= 1e-12);
        const Vector3d c = (tri[0] + tri[1] + tri[2]) / 3.0;
        // A facet cut to the bore faces out of the solid radially, any other one away from the
        // mid-surface.
        const bool on_bore = std::all_of(tri.begin(), tri.end(), [&](const Vector3d& v) {
            return std::hypot(v.x(), v.y()) >= baffle.radius() * (1.0 - 1e-12);
        });
        const Vector3d away = on_bore ? Vector3d(c.x(), c.y(), 0.0) : Vector3d(c - baffle.closest_point(c).point);
        if (n.dot(away) > 0.0) ++outward;
    }
    // Tolerance 1e-9 m (the requirement): vertices are built from the exact offset surface and
    // printed in round-trip form, so only ~1e-18 m rounding is expected.
    BOOST_TEST(worst <= 1e-9);
    BOOST_TEST_MESSAGE("baffle STL: worst | dist(vertex, mid-surface) - t/2 | = " << worst << " m");
    BOOST_TEST(outward == static_cast<int>(stl.vertices.size()));

    // Independent check of a sample of vertices with the brute-force search. Tolerance 1e-9 m as in (a).
    for (std::size_t f = 0; f < stl.vertices.size(); f += 211) {
        const Vector3d& v = stl.vertices[f][0];
        BOOST_TEST(stl_vertex_error(baffle, v, brute_force_closest(prm, v).distance) <= 1e-9);
    }

    // Exactly one file left in the directory: no temporary file behind.
    BOOST_TEST(std::distance(fs::directory_iterator(dir), fs::directory_iterator{}) == 1);
    fs::remove_all(dir);
}

// Flat side strips and a two-plane roof (edge_step 180 deg): n_e = n_m = 1; still closed.
BOOST_AUTO_TEST_CASE(baffle_stl_flat_edges) {
    const fs::path dir = scratch_dir("flat");
    const HelicoidBaffle baffle(params_for(-540.0));
    BaffleMeshOptions options;
    options.angle_step_deg = 6.0;
    options.edge_step_deg = 180.0;
    const fs::path path = dir / "flat.stl";
    write_baffle_stl(path, baffle, options);
    // n_z = 540 / 6 = 90; R |k| = 9.5e-3 * 3 pi / 45e-3 = 1.9897, 2 atan(1.9897) = 126.63 deg,
    // n_s = ceil(126.63 / 6) = 22; M = 2*22 + 2 = 46;
    // triangles = 2*90*46 + 2*(0 + 4*22 + 2) = 8280 + 180 = 8460.
    const BaffleMeshResolution res = baffle_mesh_resolution(baffle, options);
    BOOST_TEST(res.z_slices == 90);
    BOOST_TEST(res.s_segments == 22);
    BOOST_TEST(res.edge_segments == 1);
    BOOST_TEST(res.cap_rings == 1);
    const StlFile stl = read_stl(path);
    BOOST_TEST(stl.vertices.size() == 8460u);
    BOOST_TEST(expected_baffle_triangles(90, 22, 1, 1) == 8460u);
    BOOST_TEST(watertight(stl));
    double worst = 0.0;
    for (const auto& tri : stl.vertices)
        for (const Vector3d& v : tri)
            worst = std::max(worst, stl_vertex_error(baffle, v, baffle.closest_point(v).distance));
    BOOST_TEST(worst <= 1e-9);  // as in baffle_stl
    fs::remove_all(dir);
}

// The tube's STL: 2 n triangles, n = 360 / 3 = 120; vertices on the cylinder at the two end
// heights; facets face the axis.
BOOST_AUTO_TEST_CASE(tube_stl) {
    const fs::path dir = scratch_dir("tube");
    const Tube tube(kR, -2e-3, 47e-3);
    const fs::path path = dir / "tube.stl";
    write_tube_stl(path, tube);
    write_tube_stl(path, tube);  // overwriting an existing file works
    const StlFile stl = read_stl(path);
    BOOST_TEST(stl.name == "tube");
    BOOST_TEST(stl.vertices.size() == 240u);
    for (std::size_t f = 0; f < stl.vertices.size(); ++f) {
        Vector3d c = Vector3d::Zero();
        for (const Vector3d& v : stl.vertices[f]) {
            // Tolerance 1e-17 m: R (cos^2 + sin^2)^(1/2) in double precision.
            BOOST_TEST(std::abs(std::hypot(v.x(), v.y()) - kR) <= 1e-17);
            BOOST_TEST((v.z() == -2e-3 || v.z() == 47e-3));
            c += v / 3.0;
        }
        BOOST_TEST(stl.normals[f].dot(Vector3d(c.x(), c.y(), 0.0)) < 0.0);
    }
    BOOST_TEST(std::distance(fs::directory_iterator(dir), fs::directory_iterator{}) == 1);
    fs::remove_all(dir);
}

// A failed write throws std::runtime_error naming the file.
BOOST_AUTO_TEST_CASE(write_failure_names_the_file) {
    const fs::path path = fs::temp_directory_path() / "tribo_no_such_dir_83721" / "baffle.stl";
    const HelicoidBaffle baffle(params_for(180.0));
    bool named = false;
    try {
        write_baffle_stl(path, baffle);
    } catch (const std::runtime_error& e) {
        named = std::string(e.what()).find(path.string()) != std::string::npos;
    }
    BOOST_TEST(named);
}

BOOST_AUTO_TEST_SUITE_END()
