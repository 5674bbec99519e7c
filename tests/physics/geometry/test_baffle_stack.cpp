// Tests of the baffle stack (dem/geometry/baffle_stack.h): the closest point over several
// segments against a brute-force search of every segment's surface written out independently,
// the continuity of a stack with no angle and no gap (one longer helicoid), one segment equal to
// the helicoid bit for bit, and the STL of the stack inside the tube's bore.
#include <boost/test/unit_test.hpp>

#include "dem/geometry/angles.h"
#include "dem/geometry/baffle_mesh.h"
#include "dem/geometry/baffle_stack.h"
#include "dem/geometry/stl_writer.h"

#include <algorithm>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <limits>
#include <numbers>
#include <random>
#include <sstream>
#include <stdexcept>
#include <string>
#include <vector>

using namespace tribo::geometry;
using Eigen::Vector3d;

namespace {

constexpr double kR = 9.5e-3;  // tube radius [m]
constexpr double kH = 45e-3;   // segment height [m]

BaffleStackParams stack_params(int n, double twist_deg, double angle_deg, double gap_m, double phi0 = 0.0) {
    BaffleStackParams p;
    p.segment.twist = deg_to_rad(twist_deg);
    p.segment.phi0 = phi0;
    p.segments = n;
    p.segment_angle = deg_to_rad(angle_deg);
    p.gap = gap_m;
    return p;
}

// Segment k's mid-surface written out from the header's definition, not from BaffleStack:
// bottom edge at z_k = -k (H + g), angle phi0 + k (alpha - twist) + twist (z - z_k) / H.
Vector3d segment_point(const BaffleStackParams& p, int k, double s, double z_local) {
    const double phi = p.segment.phi0 + k * (p.segment_angle - p.segment.twist) + p.segment.twist * z_local / p.segment.height;
    return {s * std::cos(phi), s * std::sin(phi), z_local - k * (p.segment.height + p.gap)};
}

// Squared distance from p to the segment's straight ruling at local height z: the nearest s of
// a straight line clamped to [-R, R] (exact for a line), so only z is searched.
double ruling_sq(const BaffleStackParams& prm, int k, const Vector3d& p, double z) {
    const Vector3d c = segment_point(prm, k, 0.0, z), u = segment_point(prm, k, 1.0, z) - c;
    const double s = std::clamp((p - c).dot(u), -prm.segment.radius, prm.segment.radius);
    return (p - segment_point(prm, k, s, z)).squaredNorm();
}

// Brute force over all segments: 6000 heights per segment, every discrete local minimum zoomed
// (13-point grids, spacing halved 40 times, to below 1e-14 m in z). Returns the distance.
double brute_force(const BaffleStackParams& prm, const Vector3d& p) {
    constexpr int nz = 6000;
    const double H = prm.segment.height;
    double best = std::numeric_limits<double>::infinity();
    for (int k = 0; k < prm.segments; ++k) {
        std::vector<double> f(nz + 1);
        for (int j = 0; j <= nz; ++j) f[j] = ruling_sq(prm, k, p, H * j / nz);
        for (int j = 0; j <= nz; ++j) {
            if ((j > 0 && f[j - 1] < f[j]) || (j < nz && f[j + 1] < f[j])) continue;
            double z = H * j / nz, v = f[j], h = H / nz;
            for (int level = 0; level < 40; ++level, h *= 0.5) {
                double bz = z;
                for (int a = -6; a <= 6; ++a) {
                    const double t = std::clamp(z + a * h, 0.0, H), w = ruling_sq(prm, k, p, t);
                    if (w < v) v = w, bz = t;
                }
                z = bz;
            }
            best = std::min(best, v);
        }
    }
    return std::sqrt(best);
}

std::vector<Vector3d> stl_vertices(const std::filesystem::path& file) {
    std::ifstream in(file);
    std::vector<Vector3d> v;
    std::string word;
    while (in >> word)
        if (word == "vertex") {
            Vector3d x;
            in >> x.x() >> x.y() >> x.z();
            v.push_back(x);
        }
    return v;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(baffle_stack)

// Random points in the tube over the whole stack (and 3 mm beyond its ends), in stacks with and
// without gaps and angles: the nearest segment's closest point is the brute-force minimum, and a
// query with a horizon is exact within it and beyond it says so.
BOOST_AUTO_TEST_CASE(closest_point_matches_brute_force_over_all_segments) {
    const std::vector<BaffleStackParams> stacks = {stack_params(3, 270.0, 47.0, 4e-3, 0.3),
                                                   stack_params(2, -450.0, 0.0, 0.0), stack_params(4, 540.0, 180.0, 10e-3, -1.0)};
    std::mt19937_64 rng(29);
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    double worst = 0.0;
    for (const BaffleStackParams& prm : stacks) {
        const BaffleStack stack(prm);
        const double z_lo = stack.z_bottom() - 3e-3, z_hi = stack.z_top() + 3e-3;
        for (int n = 0; n < 150; ++n) {
            const double rho = kR * std::sqrt(unit(rng)), th = 2.0 * std::numbers::pi * unit(rng);
            const Vector3d p(rho * std::cos(th), rho * std::sin(th), z_lo + unit(rng) * (z_hi - z_lo));
            const StackClosestPoint q = stack.closest_point(p);
            const double bf = brute_force(prm, p);
            BOOST_TEST_CONTEXT("segments " << prm.segments << ", p = (" << p.transpose() << ")") {
                // 1e-9 m, the single helicoid's requirement: the brute force resolves the distance
                // to ~1e-12 m (quadratic in its z error at a minimum); the query may never be worse
                // than a real surface point (1e-13 m: rounding of both).
                BOOST_TEST(std::abs(q.distance - bf) <= 1e-9);
                BOOST_TEST(q.distance <= bf + 1e-13);
                // The point lies on the segment it names, and p - point = distance * normal
                // (1e-15 m: the same formulas, coordinates ~1e-2 m).
                BOOST_TEST((q.point - segment_point(prm, q.segment, q.s, q.z - stack.z_offset(q.segment))).norm() <= 1e-15);
                BOOST_TEST((p - q.point - q.distance * q.normal).norm() <= 1e-15);
                // With a horizon: exact when within it, else a distance beyond it.
                const double horizon = 4e-3 * unit(rng);
                const StackClosestPoint h = stack.closest_point(p, horizon);
                if (bf <= horizon - 1e-12) BOOST_TEST(std::abs(h.distance - q.distance) <= 1e-15);
                if (bf > horizon + 1e-12) BOOST_TEST(h.distance > horizon);
            }
            worst = std::max(worst, std::abs(q.distance - bf));
        }
    }
    BOOST_TEST_MESSAGE("stack against brute force: worst |d - d_bf| = " << worst << " m");
}

// With no angle and no gap the stack is one helicoid of N times the twist over N H (its
// bottom at -(N - 1) H, phi0 = -(N - 1) twist): the surfaces meet without a step at the joins,
// so the distances agree everywhere, near the joins most of all.
BOOST_AUTO_TEST_CASE(joins_are_continuous_without_angle_or_gap) {
    for (const double twist_deg : {270.0, -360.0}) {
        const int N = 3;
        const BaffleStack stack(stack_params(N, twist_deg, 0.0, 0.0));
        HelicoidBaffleParams lp;
        lp.twist = N * deg_to_rad(twist_deg);
        lp.height = N * kH;
        lp.phi0 = -(N - 1) * deg_to_rad(twist_deg);
        const HelicoidBaffle longer(lp);
        const Vector3d shift(0.0, 0.0, (N - 1) * kH);
        std::mt19937_64 rng(290);
        std::uniform_real_distribution<double> unit(0.0, 1.0);
        double worst = 0.0;
        for (int n = 0; n < 2000; ++n) {
            const double rho = kR * std::sqrt(unit(rng)), th = 2.0 * std::numbers::pi * unit(rng);
            // Half the points within 2 mm of a join (z = 0, -H), half anywhere over the stack.
            const double z = n % 2 ? -(n % 4 == 1 ? 0.0 : kH) + 4e-3 * (unit(rng) - 0.5)
                                   : -(N - 1) * kH + unit(rng) * N * kH;
            const Vector3d p(rho * std::cos(th), rho * std::sin(th), z);
            const StackClosestPoint a = stack.closest_point(p);
            const BaffleClosestPoint b = longer.closest_point(p + shift);
            // 1e-12 m: both are exact minimisers (rounding ~1e-17 m in coordinates of 1e-2 m,
            // the root-finding to its last bits), computed on frames 90 mm apart in z.
            BOOST_TEST(std::abs(a.distance - b.distance) <= 1e-12);
            worst = std::max(worst, std::abs(a.distance - b.distance));
        }
        BOOST_TEST_MESSAGE("stack against one helicoid, twist " << twist_deg << ": worst |d - d| = " << worst << " m");
    }
}

// One segment is the helicoid itself: the same answer to the last bit.
BOOST_AUTO_TEST_CASE(one_segment_is_the_helicoid_bit_for_bit) {
    const BaffleStackParams prm = stack_params(1, 270.0, 30.0, 5e-3, 0.4);
    const BaffleStack stack(prm);
    const HelicoidBaffle single(prm.segment);
    std::mt19937_64 rng(2900);
    std::uniform_real_distribution<double> unit(-1.0, 1.0);
    for (int n = 0; n < 500; ++n) {
        const Vector3d p(kR * unit(rng), kR * unit(rng), kH * (0.5 + 0.6 * unit(rng)));
        const double horizon = n % 2 ? 2e-3 : std::numeric_limits<double>::infinity();
        const StackClosestPoint a = stack.closest_point(p, horizon);
        const BaffleClosestPoint b = single.closest_point(p, horizon);
        BOOST_TEST(a.distance == b.distance);
        BOOST_TEST((a.point.array() == b.point.array()).all());
        BOOST_TEST((a.normal.array() == b.normal.array()).all());
        BOOST_TEST(a.segment == 0);
    }
}

// The STL of the stack: every segment present (vertices over the whole stack's height) and no
// vertex beyond the tube's bore (the rounded side edges around s = R reach R + t/2 unclipped).
BOOST_AUTO_TEST_CASE(stl_lies_inside_the_bore) {
    const std::filesystem::path dir = std::filesystem::temp_directory_path() / "tribo_test_baffle_stack";
    std::filesystem::create_directories(dir);
    for (const int n : {1, 3}) {
        const BaffleStack stack(stack_params(n, 270.0, 60.0, 2e-3));
        const std::filesystem::path file = dir / ("baffle-" + std::to_string(n) + ".stl");
        write_baffle_stl(file, stack);
        const std::vector<Vector3d> v = stl_vertices(file);
        BOOST_REQUIRE(!v.empty());
        double rho_max = 0.0, z_min = 1.0, z_max = -1.0;
        for (const Vector3d& x : v) {
            rho_max = std::max(rho_max, std::hypot(x.x(), x.y()));
            z_min = std::min(z_min, x.z());
            z_max = std::max(z_max, x.z());
        }
        // 1e-12 relative: the STL prints coordinates that read back exactly; the radial scaling
        // rounds to a few ulp of R.
        BOOST_TEST(rho_max <= kR * (1.0 + 1e-12));
        // The rounded ends reach t/2 beyond the stack's extreme edges (1e-12 m: rounding).
        const double half_t = 0.5 * stack.thickness();
        BOOST_TEST(std::abs(z_min - (stack.z_bottom() - half_t)) <= 1e-12);
        BOOST_TEST(std::abs(z_max - (stack.z_top() + half_t)) <= 1e-12);
        // The mesh has every segment's triangles.
        BOOST_TEST(mesh_baffle_stack(stack).triangles.size() == n * mesh_baffle(stack.segment(0)).triangles.size());
    }
    std::filesystem::remove_all(dir);
}

BOOST_AUTO_TEST_CASE(bad_stack_parameters_are_refused_by_name) {
    const auto refuses = [](const BaffleStackParams& p, const std::string& name) {
        try {
            BaffleStack s(p);
        } catch (const std::invalid_argument& e) {
            return std::string(e.what()).find(name) != std::string::npos;
        }
        return false;
    };
    BOOST_TEST(refuses(stack_params(0, 270.0, 0.0, 0.0), "segments"));
    BOOST_TEST(refuses(stack_params(2, 270.0, 0.0, -1e-3), "gap"));
    BOOST_TEST(refuses(stack_params(2, 270.0, std::numeric_limits<double>::infinity(), 0.0), "segment_angle"));
}

BOOST_AUTO_TEST_SUITE_END()
