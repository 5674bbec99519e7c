// Unit tests of the pure contact kernels (dem/contact) against closed forms and identities.
#define BOOST_TEST_MODULE contact_kernels
#include <boost/test/unit_test.hpp>

#include "dem/contact/options.h"
#include "dem/contact/pair_parameters.h"
#include "dem/contact/kinematics.h"
#include "bench/contact_samples.h"
#include "dem/engine/contact_step.h"
#include "dem/engine/pair_batch.h"
#include "dem/engine/tube_batch.h"
#include "dem/engine/walls.h"
#include "dem/engine/wall_batch.h"

#include <cmath>
#include <cstring>
#include <numbers>
#include <utility>
#include <random>
#include <vector>

using namespace tribo::contact;
namespace tt = boost::test_tools;

namespace {
const tribo::model::Material ptfe{"PTFE", 0.5e9, 0.46, 2200.0};
const tribo::model::Material alu{"Aluminium", 70e9, 0.33, 2700.0};
}  // namespace

BOOST_AUTO_TEST_SUITE(effective_properties)

BOOST_AUTO_TEST_CASE(equal_spheres_halve_radius_and_mass) {
    // Eqs. 3 and 8 for two equal bodies give exactly half; 1e-15 is round-off of one division.
    BOOST_TEST(effective_radius(2e-3, 2e-3) == 1e-3, tt::tolerance(1e-15));
    BOOST_TEST(effective_mass(4e-6, 4e-6) == 2e-6, tt::tolerance(1e-15));
}

BOOST_AUTO_TEST_CASE(a_huge_sphere_acts_as_a_wall) {
    // r* -> r_i as r_j -> infinity: r_i r_j/(r_i + r_j) = r_i (1 - r_i/r_j + ...), so the relative
    // difference is r_i/r_j = 1e-9 here.
    BOOST_TEST(effective_radius(1e-3, 1e6) == effective_radius_wall(1e-3), tt::tolerance(2e-9));
}

BOOST_AUTO_TEST_CASE(curved_walls_follow_hertz_with_the_wall_radius) {
    // Hertz with a second body of radius R (1/r* = 1/r + 1/R): inside the 9.5 mm tube a 1.59 mm
    // sphere has r* = r R/(R - r) (concave, R < 0 in the formula); on the baffle's rounded edge of
    // radius t/2 = 0.5 mm, r* = r (t/2)/(r + t/2); a wall of huge radius is flat to r/R. Tolerances:
    // round-off of two divisions, and r/R = 1.6e-9 for the flat limit.
    const double r = 1.59e-3, R = 9.5e-3, e = 0.5e-3;
    BOOST_TEST(effective_radius_curved_wall(r, -R) == r * R / (R - r), tt::tolerance(1e-15));
    BOOST_TEST(effective_radius_curved_wall(r, e) == r * e / (r + e), tt::tolerance(1e-15));
    BOOST_TEST(effective_radius_curved_wall(r, 1e6) == effective_radius_wall(r), tt::tolerance(2e-9));
    // The parameters carry it into the Hertz coefficient (Eq. 2: k proportional to sqrt(r*)).
    const auto flat = tribo::contact::particle_wall(ptfe, r, alu, 0.1, 0.5);
    const auto tube = tribo::contact::particle_curved_wall(ptfe, r, alu, 0.1, 0.5, -R);
    BOOST_TEST(tube.hertz_k / flat.hertz_k == std::sqrt(R / (R - r)), tt::tolerance(1e-14));
    BOOST_TEST(tube.m_eff == flat.m_eff);  // the wall's mass is infinite either way (Eq. 8)
}

BOOST_AUTO_TEST_CASE(moduli_of_identical_materials) {
    // Eq. 4 with (1-nu)/(2G) = (1-nu^2)/Y: Y* = Y / (2 (1 - nu^2)); Eq. 10: G* = G / (2 (2 - nu)).
    BOOST_TEST(effective_youngs_modulus(ptfe, ptfe) == ptfe.youngs_modulus_Pa / (2 * (1 - 0.46 * 0.46)), tt::tolerance(1e-14));
    BOOST_TEST(effective_shear_modulus(ptfe, ptfe) == ptfe.shear_modulus_Pa() / (2 * (2 - 0.46)), tt::tolerance(1e-14));
}

BOOST_AUTO_TEST_CASE(rigid_wall_contributes_no_compliance) {
    const tribo::model::Material rigid = tribo::model::rigid_material();
    BOOST_TEST(effective_youngs_modulus(ptfe, rigid) == ptfe.youngs_modulus_Pa / (1 - 0.46 * 0.46), tt::tolerance(1e-14));
    // Aluminium is 140x stiffer than PTFE: Y* lies between the rigid-wall value and 1% below it.
    const double y_al = effective_youngs_modulus(ptfe, alu), y_rigid = effective_youngs_modulus(ptfe, rigid);
    BOOST_TEST(y_al < y_rigid);
    BOOST_TEST(y_al > 0.99 * y_rigid);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(hertz_kernels)

BOOST_AUTO_TEST_CASE(stiffness_is_the_derivative_of_the_force) {
    // Central difference with step h has truncation error ~ h^2 F'''/6; at delta = 1e-5, h = 1e-9
    // that is ~1e-9 relative, round-off ~1e-16 F/h ~ 1e-12: 1e-7 is a safe bound.
    const double Y = 3e8, r = 1e-3, d = 1e-5, h = 1e-9;
    const double fd = (hertz_normal_force(Y, r, d + h) - hertz_normal_force(Y, r, d - h)) / (2 * h);
    BOOST_TEST(hertz_normal_stiffness(Y, r, d) == fd, tt::tolerance(1e-7));
}

BOOST_AUTO_TEST_CASE(force_is_the_derivative_of_the_energy) {
    const double Y = 3e8, r = 1e-3, d = 1e-5, h = 1e-9;
    const double fd = (hertz_elastic_energy(Y, r, d + h) - hertz_elastic_energy(Y, r, d - h)) / (2 * h);
    BOOST_TEST(hertz_normal_force(Y, r, d) == fd, tt::tolerance(1e-7));  // same bound as above
}

BOOST_AUTO_TEST_CASE(no_overlap_no_force_no_area) {
    BOOST_TEST(hertz_normal_force(3e8, 1e-3, -1e-6) == 0.0);
    BOOST_TEST(contact_area(1e-3, -1e-6) == 0.0);
    BOOST_TEST(contact_area_increase(2e-9, 1e-9) == 0.0);  // a shrinking area moves no charge
    BOOST_TEST(contact_area_increase(1e-9, 3e-9) == 2e-9, tt::tolerance(1e-15));
}

BOOST_AUTO_TEST_CASE(contact_area_is_pi_r_delta) {
    BOOST_TEST(contact_area(2e-3, 1e-5) == M_PI * 2e-3 * 1e-5, tt::tolerance(1e-15));
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(damping_kernels)

BOOST_AUTO_TEST_CASE(beta_and_restitution_are_inverse) {
    // Both directions are closed forms; 1e-13 allows for log/exp round-off.
    for (double e : {0.05, 0.1, 0.3, 0.5, 0.7, 0.9, 0.99}) {
        const double beta = damping_ratio_from_restitution(e);
        BOOST_TEST(beta > 0.0);
        BOOST_TEST(restitution_from_damping_ratio(beta) == e, tt::tolerance(1e-13));
    }
    BOOST_TEST(damping_ratio_from_restitution(1.0) == 0.0);
}

BOOST_AUTO_TEST_CASE(beta_decreases_with_restitution) {
    double previous = 1.0;
    for (double e = 0.05; e < 1.0; e += 0.05) {
        const double beta = damping_ratio_from_restitution(e);
        BOOST_TEST(beta < previous);
        previous = beta;
    }
}

BOOST_AUTO_TEST_CASE(restitution_outside_0_1_is_rejected) {
    BOOST_CHECK_THROW(damping_ratio_from_restitution(0.0), std::domain_error);
    BOOST_CHECK_THROW(damping_ratio_from_restitution(1.2), std::domain_error);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(tangential_kernels)

BOOST_AUTO_TEST_CASE(rotation_keeps_magnitude_and_lies_in_plane) {
    const Vec3 f(3.0, -1.0, 2.0);
    const Vec3 n = Vec3(1.0, 2.0, 0.5).normalized();
    const Vec3 r = rotate_into_plane(to_v3(f), to_v3(n));
    BOOST_TEST(r.norm() == f.norm(), tt::tolerance(1e-14));      // magnitude kept, round-off only
    BOOST_TEST(std::abs(r.dot(n)) < 1e-14 * f.norm());           // in the contact plane
}

BOOST_AUTO_TEST_CASE(sticking_spring_is_the_trial_force) {
    const Vec3 du(1e-8, 0.0, 0.0);
    const ShearSpring<double> u = mindlin_spring(V3<double>{}, 1e5, to_v3(du), coulomb_limit(0.5, 1.0));
    BOOST_TEST(!u.sliding);
    BOOST_TEST(u.force.x == -1e-3, tt::tolerance(1e-14));  // Eq. 6: -S_t du
}

BOOST_AUTO_TEST_CASE(sliding_spring_sits_on_the_coulomb_limit) {
    const Vec3 du(1e-4, 2e-4, 0.0);
    const ShearSpring<double> s = mindlin_spring(V3<double>{}, 1e5, to_v3(du), coulomb_limit(0.3, 2.0));
    const Vec3 force = s.force;
    BOOST_TEST(s.sliding);
    BOOST_TEST(force.norm() == 0.3 * 2.0, tt::tolerance(1e-14));  // Eq. 5: |F_s| = mu F_n
    BOOST_TEST(force.normalized().dot(-du.normalized()) == 1.0, tt::tolerance(1e-14));  // opposes the slip
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(contact_law)

BOOST_AUTO_TEST_CASE(normal_force_pushes_i_away_and_dashpot_resists_approach) {
    const PairParameters p = particle_wall(ptfe, 1e-3, alu, 0.1, 0.5);
    ContactGeometry<double> k{};
    k.normal = {0, 0, 1};
    k.overlap = 1e-6;
    k.slip_displacement = {0, 0, 0};
    k.relative_velocity = {0, 0, -0.5};  // approaching
    ContactHistory h;
    h.overlap = 0.5e-6;  // the overlap before the step
    const ContactForces f = tribo::contact::contact_law(p, k, h, ContactOptions{}).forces;
    BOOST_TEST(f.normal_hertz == hertz_normal_force(p.Y_eff, p.r_eff, 1e-6), tt::tolerance(1e-15));
    BOOST_TEST(f.normal_damping > 0.0);           // opposes approach
    BOOST_TEST(f.on_i.z == f.normal_hertz + f.normal_damping, tt::tolerance(1e-15));
    // Eq. 7 power: c v_n^2 >= 0 taken out of the motion.
    BOOST_TEST(f.damping_power == f.normal_damping * 0.5, tt::tolerance(1e-14));
}

BOOST_AUTO_TEST_CASE(no_tension_rule_clips_attraction) {
    const PairParameters p = particle_wall(ptfe, 1e-3, alu, 0.1, 0.2);
    ContactGeometry<double> k{};
    k.normal = {0, 0, 1};
    k.overlap = 1e-9;  // nearly separated, moving apart fast: the dashpot would pull
    k.slip_displacement = {0, 0, 0};
    k.relative_velocity = {0, 0, 1.0};
    ContactHistory h;
    h.overlap = 2e-9;
    ContactOptions attract, no_tension;
    no_tension.contact_end = ContactEnd::no_tension;
    ContactHistory h2 = h;
    BOOST_TEST(tribo::contact::contact_law(p, k, h, attract).forces.on_i.z < 0.0);
    BOOST_TEST(tribo::contact::contact_law(p, k, h2, no_tension).forces.on_i.z == 0.0);
}

BOOST_AUTO_TEST_CASE(shear_dashpot_readings) {
    const PairParameters p = particle_wall(ptfe, 1e-3, alu, 0.1, 0.5);
    ContactGeometry<double> k{};
    k.normal = {0, 0, 1};
    k.overlap = 1e-6;
    k.relative_velocity = {0.01, 0, 0};
    ContactOptions sticking, slipping;
    slipping.shear_dashpot = ShearDashpot::while_slipping;
    // A small slip sticks: default adds the dashpot, the printed reading does not.
    k.slip_displacement = {1e-12, 0, 0};
    ContactHistory h1, h2;
    h1.overlap = h2.overlap = 1e-6;  // the overlap before the step
    const ContactForces a = tribo::contact::contact_law(p, k, h1, sticking).forces;
    const ContactForces b = tribo::contact::contact_law(p, k, h2, slipping).forces;
    BOOST_TEST(!a.sliding);
    BOOST_TEST(std::abs(a.tangential.x) > std::abs(b.tangential.x));
    // A large slip slides: the default keeps |F_t| = mu F_n^h exactly.
    k.slip_displacement = {1e-5, 0, 0};
    ContactHistory h3;
    h3.overlap = 1e-6;
    const ContactForces c = tribo::contact::contact_law(p, k, h3, sticking).forces;
    BOOST_TEST(c.sliding);
    BOOST_TEST(std::sqrt(squared_norm(c.tangential)) == 0.1 * c.normal_hertz, tt::tolerance(1e-14));
}

BOOST_AUTO_TEST_CASE(sphere_sphere_and_wall_share_the_law) {
    // A sphere on a sphere of (practically) infinite radius and mass gives the wall's force.
    const double r = 1e-3;
    const Vec3 xi(0, 0, r - 1e-6), vi(0, 0, -0.1), zero = Vec3::Zero();
    const double big = 1e3;
    const Vec3 xj(0, 0, -big);
    const BodyKinematics i{to_v3(xi), to_v3(vi), to_v3(zero), to_v3(zero), to_v3(zero), r};
    const BodyKinematics j{to_v3(xj), to_v3(zero), to_v3(zero), to_v3(zero), to_v3(zero), big};
    const PairParameters pw = particle_wall(ptfe, r, alu, 0.1, 0.5);
    PairParameters pp = pw;
    pp.r_eff = effective_radius(r, big);
    pp = with_coefficients(pp);
    ContactHistory h1, h2;
    const auto gw = sphere_wall_geometry(i, V3<double>{0, 0, 0}, V3<double>{0, 0, 1}, 1e-7, DashpotVelocity::half_step);
    const auto gs = sphere_sphere_geometry(i, j, 1e-7, DashpotVelocity::half_step);
    const double fw = tribo::contact::contact_law(pw, gw, h1, {}).forces.on_i.z;
    const double fs = tribo::contact::contact_law(pp, gs, h2, {}).forces.on_i.z;
    // r*/r = 1 - 1e-6 here: force ~ sqrt(r*) and dashpot ~ r*^(1/4) differ by < 1e-6 relative.
    BOOST_TEST(fs == fw, tt::tolerance(1e-6));
}

BOOST_AUTO_TEST_SUITE_END()

// The engine evaluates sphere-sphere contacts in SIMD lanes (engine/pair_batch.h); every lane must
// give exactly, bit for bit, what sphere_sphere_contact() gives for that contact alone.
BOOST_AUTO_TEST_SUITE(lane_kernels)

namespace {
bool same(double a, double b) { return std::memcmp(&a, &b, sizeof a) == 0; }
bool same(const Vec3& a, const Vec3& b) { return same(a.x(), b.x()) && same(a.y(), b.y()) && same(a.z(), b.z()); }
}  // namespace

BOOST_AUTO_TEST_CASE(lanes_equal_one_contact_bit_for_bit) {
    using namespace tribo::engine;
    const double r = 1.59e-3;
    const PairParameters pp[2] = {particle_pair(ptfe, r, ptfe, r, 0.3, 0.5), particle_pair(ptfe, r, alu, 0.8 * r, 0.1, 0.9)};
    constexpr int n = 61;  // not a multiple of the lane width: the last lanes repeat a contact
    const PairSamples samples = pair_samples(n, r, 0.8 * r, 11);
    const std::vector<SphereMotion>& motion = samples.motion;
    const std::vector<double>& radius = samples.radius;
    const std::vector<ContactHistory>& history = samples.history;
    ContactOptions slipping, no_tension;
    slipping.shear_dashpot = ShearDashpot::while_slipping;
    no_tension.contact_end = ContactEnd::no_tension;
    for (const ContactOptions& options : {ContactOptions{}, slipping, no_tension})
        for (const DashpotVelocity mode : {DashpotVelocity::full_step_estimate, DashpotVelocity::half_step})
            for (const LanePath path : all_lane_paths) {
                if (!lane_path_supported(path)) continue;
                BOOST_TEST_INFO_SCOPE("SIMD path " << lane_path_name(path));
                std::vector<ContactHistory> h_block = history, h_one = history;
                PairBlock b;
                b.n = n;
                for (int c = 0; c < n; ++c) {
                    b.i[c] = 2 * c;
                    b.j[c] = 2 * c + 1;
                    b.params[c] = &pp[c % 2];
                    b.history[c] = &h_block[c];
                }
                const double dt = 3.76e-6;
                evaluate_pair_block(b, path, motion.data(), radius.data(), options, dt, mode);
                int mismatches = 0, sliding = 0;
                for (int c = 0; c < n; ++c) {
                    const ContactStepResult one = sphere_sphere_contact(body_kinematics(motion[2 * c], radius[2 * c]),
                                                                        body_kinematics(motion[2 * c + 1], radius[2 * c + 1]),
                                                                        pp[c % 2], h_one[c], options, dt, mode);
                    sliding += one.forces.sliding;
                    const bool ok = same(b.force_on_i(c), one.forces.on_i) && same(b.torque_i(c), one.torque_i) &&
                                    same(b.torque_j(c), one.torque_j) && same(b.normal(c), one.normal) &&
                                    same(Vec3(b.vx[c], b.vy[c], b.vz[c]), one.relative_velocity) &&
                                    same(b.overlap[c], one.overlap) && same(b.area[c], one.area) &&
                                    same(b.area_increase[c], one.area_increase) &&
                                    same(b.approach_speed[c], one.approach_speed) &&
                                    same(b.damping_power[c], one.forces.damping_power) &&
                                    same(b.friction_work[c], one.forces.friction_work) &&
                                    same(b.stiffness_work[c], one.forces.stiffness_work) &&
                                    same(h_block[c].shear_spring, h_one[c].shear_spring) &&
                                    same(h_block[c].overlap, h_one[c].overlap) &&
                                    same(h_block[c].shear_compliance, h_one[c].shear_compliance);
                    mismatches += !ok;
                }
                BOOST_TEST(mismatches == 0);
                BOOST_TEST(sliding > 0);      // both branches of Eq. 5 were exercised
                BOOST_TEST(sliding < n);
            }
}

// The same for sphere-wall contacts (engine/wall_batch.h) against sphere_wall_contact().
BOOST_AUTO_TEST_CASE(wall_lanes_equal_one_contact_bit_for_bit) {
    using namespace tribo::engine;
    const double r = 1.59e-3;
    const PairParameters pw[2] = {particle_wall(ptfe, r, alu, 0.3, 0.5), particle_wall(ptfe, 0.8 * r, alu, 0.1, 0.9)};
    constexpr int n = 61;  // not a multiple of the lane width
    const WallSamples samples = wall_samples(n, r, 0.8 * r, 12);
    const std::vector<SphereMotion>& motion = samples.motion;
    const std::vector<double>& radius = samples.radius;
    const std::vector<ContactHistory>& history = samples.history;
    const std::vector<Vec3>& point = samples.point;
    const std::vector<Vec3>& normal = samples.normal;
    ContactOptions slipping, no_tension;
    slipping.shear_dashpot = ShearDashpot::while_slipping;
    no_tension.contact_end = ContactEnd::no_tension;
    for (const ContactOptions& options : {ContactOptions{}, slipping, no_tension})
        for (const DashpotVelocity mode : {DashpotVelocity::full_step_estimate, DashpotVelocity::half_step})
            for (const LanePath path : all_lane_paths) {
                if (!lane_path_supported(path)) continue;
                BOOST_TEST_INFO_SCOPE("SIMD path " << lane_path_name(path));
                std::vector<ContactHistory> h_block = history, h_one = history;
                WallBlock b;
                b.n = n;
                for (int c = 0; c < n; ++c) {
                    b.slot[c] = c;
                    b.px[c] = point[c].x();
                    b.py[c] = point[c].y();
                    b.pz[c] = point[c].z();
                    b.nx[c] = normal[c].x();
                    b.ny[c] = normal[c].y();
                    b.nz[c] = normal[c].z();
                    b.params[c] = &pw[c % 2];
                    b.history[c] = &h_block[c];
                }
                const double dt = 3.76e-6;
                evaluate_wall_block(b, path, motion.data(), radius.data(), options, dt, mode);
                int mismatches = 0, sliding = 0;
                for (int c = 0; c < n; ++c) {
                    const ContactStepResult one = sphere_wall_contact(body_kinematics(motion[c], radius[c]), point[c],
                                                                      normal[c], pw[c % 2], h_one[c], options, dt, mode);
                    sliding += one.forces.sliding;
                    const bool ok = same(b.force(c), one.forces.on_i) && same(b.torque(c), one.torque_i) &&
                                    same(Vec3(b.vx[c], b.vy[c], b.vz[c]), one.relative_velocity) &&
                                    same(b.overlap[c], one.overlap) && same(b.area[c], one.area) &&
                                    same(b.area_increase[c], one.area_increase) &&
                                    same(b.approach_speed[c], one.approach_speed) &&
                                    same(b.damping_power[c], one.forces.damping_power) &&
                                    same(b.friction_work[c], one.forces.friction_work) &&
                                    same(b.stiffness_work[c], one.forces.stiffness_work) &&
                                    same(h_block[c].shear_spring, h_one[c].shear_spring) &&
                                    same(h_block[c].overlap, h_one[c].overlap) &&
                                    same(h_block[c].shear_compliance, h_one[c].shear_compliance);
                    mismatches += !ok;
                }
                BOOST_TEST(mismatches == 0);
                BOOST_TEST(sliding > 0);
                BOOST_TEST(sliding < n);
            }
}

// numerics::hypot_common repeats libm's hypot (glibc 2.35+, no FMA) operation by operation, so in its
// range it must give std::hypot's result bit for bit, over magnitudes from 1e-160 to 1e160 and
// ratios up to 1e20; outside that range (one side 2^54 times the other, tiny or huge values) it
// must say so. A libm with another algorithm fails here rather than in the engine's results.
BOOST_AUTO_TEST_CASE(lane_hypot_equals_libm_bit_for_bit) {
    std::mt19937_64 rng(7);
    std::uniform_real_distribution<double> exponent(-160.0, 160.0), ratio(-20.0, 0.0), sign(-1.0, 1.0);
    int in_range = 0, mismatches = 0, wrong_range = 0, tiny = 0, huge = 0;
    for (int k = 0; k < 200000; ++k) {
        const double a = std::pow(10.0, exponent(rng)), b = a * std::pow(10.0, ratio(rng));
        const double x = sign(rng) < 0 ? -a : a, y = sign(rng) < 0 ? -b : b;
        for (const auto& [p, q] : {std::pair{x, y}, std::pair{y, x}}) {
            bool ok = false;
            const double h = tribo::numerics::hypot_common(p, q, ok);
            const double ax = std::max(std::fabs(p), std::fabs(q)), ay = std::min(std::fabs(p), std::fabs(q));
            const bool expected_ok = ay >= 0x1p-511 && ax <= 0x1p+511 && ay > 0x1p-54 * ax;
            wrong_range += ok != expected_ok;
            tiny += ay < 0x1p-511;
            huge += ax > 0x1p+511;
            if (!ok) continue;
            ++in_range;
            mismatches += !same(h, std::hypot(p, q));
        }
    }
    bool ok_zero = true, ok_equal = false;
    tribo::numerics::hypot_common(3e-3, 0.0, ok_zero);
    const double h_equal = tribo::numerics::hypot_common(2e-3, -2e-3, ok_equal);
    BOOST_TEST(!ok_zero);  // y = 0 is below 2^-511: libm's tiny branch
    BOOST_TEST(ok_equal);
    BOOST_TEST(same(h_equal, std::hypot(2e-3, -2e-3)));
    BOOST_TEST(wrong_range == 0);
    BOOST_TEST(tiny > 0);  // libm's scaled branches are among the cases the flag must catch
    BOOST_TEST(huge > 0);
    BOOST_TEST(in_range > 200000);  // about 3/4 of the 400000 calls have ratios above 2^-54
    BOOST_TEST(mismatches == 0);
}

// The tube's batched queries (engine/tube_batch.h) against query_tube, one centre at a time, for
// centres inside the tube near its wall, on its axis, and below and above its ends (the rims),
// with every lane width: bit for bit, since the engine's results must not depend on the path.
BOOST_AUTO_TEST_CASE(tube_batch_equals_one_query_bit_for_bit) {
    using namespace tribo::engine;
    const tribo::geometry::Tube tube(9.4e-3, 0.0, 0.145);
    std::mt19937_64 rng(21);
    std::uniform_real_distribution<double> u(0.0, 1.0);
    constexpr int n = 61;  // not a multiple of the lane width
    std::vector<Vec3> centre(n);
    for (int c = 0; c < n; ++c) {
        const double phi = 2.0 * std::numbers::pi * u(rng), rho = c % 7 == 0 ? 0.0 : 9.4e-3 - 3e-3 * u(rng);
        const double z = c % 11 == 3 ? -2e-3 * u(rng) : c % 11 == 5 ? 0.145 + 2e-3 * u(rng) : 0.145 * u(rng);
        centre[c] = Vec3(rho * std::cos(phi), rho * std::sin(phi), z);
    }
    centre[1] = Vec3(9.4e-3, 0.0, 0.05);  // on the wall: distance 0, the normal is -e
    for (const LanePath path : all_lane_paths) {
        if (!lane_path_supported(path)) continue;
        BOOST_TEST_INFO_SCOPE("SIMD path " << lane_path_name(path));
        TubeBatch b;
        b.n = n;
        for (int c = 0; c < n; ++c) {
            b.x[c] = centre[c].x();
            b.y[c] = centre[c].y();
            b.z[c] = centre[c].z();
        }
        query_tube_batch(tube, b, path);
        int mismatches = 0, rims = 0;
        for (int c = 0; c < n; ++c) {
            const WallQuery q = query_tube(tube, centre[c]);
            rims += q.part != static_cast<int>(tribo::geometry::TubePart::Wall);
            mismatches += !(same(b.distance[c], q.surface_distance) && same(Vec3(b.px[c], b.py[c], b.pz[c]), q.point) &&
                            same(Vec3(b.nx[c], b.ny[c], b.nz[c]), q.normal) && b.part[c] == q.part);
        }
        BOOST_TEST(mismatches == 0);
        BOOST_TEST(rims > 0);
    }
}

BOOST_AUTO_TEST_SUITE_END()
