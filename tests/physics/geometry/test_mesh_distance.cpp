// dem/geometry/mesh_distance.h: the closest point of a triangle by its definition (no point of
// the triangle is nearer), and the grid query equal to the brute-force minimum over every
// triangle of the baffle's mesh.
#include <boost/test/unit_test.hpp>

#include "dem/geometry/baffle_mesh.h"
#include "dem/geometry/helicoid_baffle.h"
#include "dem/geometry/mesh_distance.h"

#include <Eigen/Geometry>

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

using Eigen::Vector3d;
using namespace tribo::geometry;

BOOST_AUTO_TEST_SUITE(mesh_distance)

BOOST_AUTO_TEST_CASE(no_point_of_the_triangle_is_nearer_than_its_closest_point) {
    std::mt19937_64 gen(11);  // a fixed seed: the same 300 cases every run
    std::uniform_real_distribution<double> u(-1.0, 1.0);
    const auto random_point = [&] { return Vector3d(u(gen), u(gen), u(gen)); };
    const int n = 100;  // barycentric grid: every triangle point lies within diameter / n of a node
    for (int k = 0; k < 300; ++k) {
        const Vector3d a = random_point(), b = random_point(), c = random_point(), p = 2.0 * random_point();
        const Vector3d q = closest_point_on_triangle(p, a, b, c);
        // q lies in the triangle: its barycentric coordinates are >= 0 (to rounding).
        const Vector3d n_abc = (b - a).cross(c - a);
        const double area2 = n_abc.squaredNorm();
        const double wa = (c - b).cross(q - b).dot(n_abc) / area2, wb = (a - c).cross(q - c).dot(n_abc) / area2;
        BOOST_TEST(wa >= -1e-9);
        BOOST_TEST(wb >= -1e-9);
        BOOST_TEST(1.0 - wa - wb >= -1e-9);
        BOOST_TEST(std::abs((q - a).dot(n_abc)) <= 1e-9 * std::sqrt(area2));  // in the triangle's plane
        const double dq = (p - q).norm();
        double best = std::numeric_limits<double>::infinity();
        for (int i = 0; i <= n; ++i)
            for (int j = 0; i + j <= n; ++j) best = std::min(best, (p - (a + (b - a) * i / n + (c - a) * j / n)).norm());
        // The grid's nearest node is never nearer than q, and q is within one grid step of it.
        const double diameter = std::max({(b - a).norm(), (c - a).norm(), (c - b).norm()});
        BOOST_TEST(best >= dq - 1e-12);
        BOOST_TEST(best <= dq + diameter / n);
    }
}

BOOST_AUTO_TEST_CASE(the_grid_query_equals_the_minimum_over_every_triangle) {
    HelicoidBaffleParams bp;
    bp.twist = 270.0 * std::numbers::pi / 180.0;
    const HelicoidBaffle baffle(bp);
    BaffleMeshOptions mo;
    mo.angle_step_deg = 6.0;  // a coarse mesh keeps the brute force short; the grid does not care
    const TriangleMesh mesh = mesh_baffle(baffle, mo);
    const double horizon = 3.2e-3;
    const MeshDistance md(mesh, horizon);
    std::mt19937_64 gen(5);
    std::uniform_real_distribution<double> ux(-0.012, 0.012), uz(-0.004, 0.049);
    int within = 0;
    for (int k = 0; k < 2000; ++k) {
        const Vector3d p(ux(gen), ux(gen), uz(gen));
        double brute = std::numeric_limits<double>::infinity();
        for (const auto& t : mesh.triangles)
            brute = std::min(brute, (p - closest_point_on_triangle(p, mesh.vertices[t[0]], mesh.vertices[t[1]],
                                                                   mesh.vertices[t[2]])).norm());
        const MeshPoint q = md.nearest(p);
        if (brute <= horizon) {
            ++within;
            BOOST_TEST(q.distance == brute);  // the same triangle's same computation
            BOOST_TEST((q.point - p).norm() == q.distance, boost::test_tools::tolerance(1e-14));
        } else {
            BOOST_TEST(!std::isfinite(q.distance));
        }
    }
    BOOST_TEST(within > 200);  // the points sample both sides of the horizon
}

BOOST_AUTO_TEST_SUITE_END()
