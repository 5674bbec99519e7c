// verify/: sweeps through the event-located quantities of CVODE's single contacts, against the
// DEM stepper and for continuity, so that a degenerate root (two roots at once, a root that
// vanishes only to round-off) cannot hide a wrong reference value at one parameter value.
#include <boost/test/data/test_case.hpp>
#include <boost/test/unit_test.hpp>

#include "verify/convergence.h"
#include "verify/normal_impact.h"
#include "verify/oblique_impact.h"

#include <cmath>
#include <vector>

using namespace tribo;
using namespace tribo::contact;
using namespace tribo::verify;
namespace bdata = boost::unit_test::data;

namespace {
// Aluminium spheres of 100 mm, 0.4 m/s, mu = 0.4, e = 0.5: at exactly 45 deg the contact passes
// from sliding to sticking, e_t = 0.684, and an event handling that misses the transition returns
// gross sliding, e_t = 0.400.
const model::Material aluminium{"Al", 7e10, 0.3, 2699.0};
constexpr double radius = 0.1, speed = 0.4, friction = 0.4, restitution = 0.5;

StepperCollisionInput aluminium_impact(bool wall, double angle_deg) {
    StepperCollisionInput c;
    c.pair = wall ? particle_wall(aluminium, radius, aluminium, friction, restitution)
                  : particle_pair(aluminium, radius, aluminium, radius, friction, restitution);
    c.radius_i = radius, c.mass_i = sphere_mass(radius, aluminium.density_kg_m3);
    c.wall = wall;
    c.radius_j = radius, c.mass_j = c.mass_i;
    const double th = angle_deg * M_PI / 180.0;
    c.normal_speed = speed * std::cos(th);
    c.tangential_speed = speed * std::sin(th);
    return c;
}

struct SweepPoint {
    double angle_deg;
    ObliqueImpactResult cvode;
    StepperCollisionResult stepper;
};

// 40..50 deg in steps of 0.25 deg; k = 20 is exactly 45 deg (0.25 is exact in binary).
std::vector<SweepPoint> sweep(bool wall) {
    std::vector<SweepPoint> points;
    for (int k = 0; k <= 40; ++k) {
        const double angle = 40.0 + 0.25 * k;
        StepperCollisionInput c = aluminium_impact(wall, angle);
        const ObliqueImpactResult r = cvode_oblique_impact(oblique_input(c));
        c.dt = r.contact_time_s / 2000.0;
        points.push_back({angle, r, verlet_collision(c)});
    }
    return points;
}
}  // namespace

BOOST_AUTO_TEST_SUITE(event_sweeps)

BOOST_DATA_TEST_CASE(oblique_angle_sweep_through_45_degrees, bdata::make({true, false}), wall) {
    const std::vector<SweepPoint> points = sweep(wall);
    BOOST_REQUIRE_EQUAL(points[20].angle_deg, 45.0);
    for (std::size_t k = 0; k < points.size(); ++k) {
        const SweepPoint& p = points[k];
        BOOST_TEST_CONTEXT((wall ? "wall" : "pair") << " at " << p.angle_deg << " deg") {
            BOOST_TEST(p.cvode.solver_warnings.empty());
            // The stepper at 2000 steps per contact: its errors are of first order in dt (the
            // Coulomb switches and the dashpot's onset, see verlet_order), about C / 2000 with C
            // of order one or less; measured up to 5e-5 in e_t, 1.5e-4 relative in the spin and
            // 0.021 deg in the rebound angle. The bounds 1e-3, 1e-3 relative and 0.1 deg leave a
            // margin of 5 or more, and lie far below what the 45 deg bug gave (0.29 in e_t,
            // a spin 90% off, 54 deg).
            BOOST_TEST(std::abs(p.stepper.tangential_restitution - p.cvode.tangential_restitution) < 1e-3);
            BOOST_TEST(std::abs(p.stepper.rebound_spin_i - p.cvode.rebound_spin_i) < 1e-3 * std::abs(p.cvode.rebound_spin_i));
            BOOST_TEST(std::abs(p.stepper.rebound_angle_contact_deg - p.cvode.rebound_angle_contact_deg) < 0.1);
            if (k == 0) continue;
            const ObliqueImpactResult& a = points[k - 1].cvode;
            const ObliqueImpactResult& b = p.cvode;
            // Continuity between neighbours 0.25 deg apart: no mode boundary lies in 40..50 deg
            // (the contact slides at first touch for 4 G* tan(theta) / (mu Y*) > 1, i.e. above
            // 25.9 deg, and sticks later in every case), so the outputs vary smoothly; measured
            // steps: e_t 9.3e-4, spin 1.6e-2 rad/s (pair: 8e-3), rebound angle 0.36 deg. Bounds
            // 5e-3, 0.05 rad/s and 2 deg leave a margin of 3 or more.
            BOOST_TEST(std::abs(b.tangential_restitution - a.tangential_restitution) < 5e-3);
            BOOST_TEST(std::abs(b.rebound_spin_i - a.rebound_spin_i) < 0.05);
            BOOST_TEST(std::abs(b.rebound_angle_contact_deg - a.rebound_angle_contact_deg) < 2.0);
        }
    }
}

BOOST_AUTO_TEST_CASE(frictionless_oblique_impact_keeps_its_tangential_motion) {
    // mu = 0: no tangential force at all (the shear dashpot acts only while sticking, and a
    // frictionless contact never sticks), so e_t = 1 and no spin, exactly up to CVODE's
    // tolerance (1e-12, bound 1e-9); and CVODE has no root function stuck at zero to warn about.
    StepperCollisionInput c = aluminium_impact(true, 30.0);
    c.pair = particle_wall(aluminium, radius, aluminium, 0.0, restitution);
    const ObliqueImpactResult r = cvode_oblique_impact(oblique_input(c));
    BOOST_TEST(r.solver_warnings.empty());
    BOOST_TEST(std::abs(r.tangential_restitution - 1.0) < 1e-9);
    BOOST_TEST(std::abs(r.rebound_spin_i) < 1e-9);
    BOOST_TEST(r.stick_slip_transitions == 0);
}

BOOST_AUTO_TEST_CASE(normal_impact_restitution_sweep) {
    // The normal impact's events (maximum compression, largest force, separation) over e in
    // 0.05..1 in steps of 0.05; e = 1 puts the largest force exactly on maximum compression (two
    // roots at once). Closed form e_n = e (Antypov & Elliott 2011, CVODE at 1e-12: bound 1e-6).
    // t_c and F_max are smooth in e: measured steps up to 15% of t_c (0.05 -> 0.1, where t_c
    // grows fastest as e -> 0) and 7% of F_max; bounds 20% and 10%. No CVODE warnings.
    NormalImpactInput in;
    in.speed = speed;
    NormalImpactResult before{};
    for (int k = 1; k <= 20; ++k) {
        const double e = 0.05 * k;
        in.pair = particle_wall(aluminium, radius, aluminium, friction, e);
        const NormalImpactResult r = cvode_normal_impact(in);
        BOOST_TEST_CONTEXT("e = " << e) {
            BOOST_TEST(r.solver_warnings.empty());
            BOOST_TEST(std::abs(r.restitution - e) < 1e-6);
            if (k > 1) {
                BOOST_TEST(std::abs(r.contact_time_s - before.contact_time_s) < 0.2 * before.contact_time_s);
                BOOST_TEST(std::abs(r.max_force_N - before.max_force_N) < 0.1 * before.max_force_N);
            }
        }
        before = r;
    }
    // e = 1: the largest force is the Hertz force at delta_max (Eq. 2), both roots located to
    // CVODE's tolerance (1e-12; bound 1e-8 as in undamped_hertz).
    const PairParameters& p = in.pair;
    const double f_hertz = 4.0 / 3.0 * p.Y_eff * std::sqrt(p.r_eff) * std::pow(before.max_overlap_m, 1.5);
    BOOST_TEST(std::abs(before.max_force_N - f_hertz) < 1e-8 * f_hertz);
}

BOOST_AUTO_TEST_SUITE_END()
