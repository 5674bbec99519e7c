// Tribocharging (Eqs. 12-18) integrated exactly per step, in kernels and through the DEM.
#define BOOST_TEST_MODULE charging
#include <boost/test/unit_test.hpp>

#include "dem/charging/charge_tracker.h"
#include "dem/charging/transfer.h"
#include "dem/engine/engine.h"

#include <cmath>
#include <limits>

using namespace tribo;
using namespace tribo::charging;
using engine::Vec3;
namespace tt = boost::test_tools;

namespace {
const model::Material ptfe{"PTFE", 0.5e9, 0.46, 2200.0};
const model::Material alu{"Aluminium", 70e9, 0.33, 2700.0};
const double eps = std::numeric_limits<double>::epsilon();

model::Species species_of(double r) {
    model::Species s;
    s.name = "PTFE";
    s.radius_m = r;
    s.mass_kg = contact::sphere_mass(r, ptfe.density_kg_m3);
    s.inertia_kg_m2 = contact::sphere_inertia(s.mass_kg, r);
    return s;
}
model::ChargeChannel channel(double kappa_pw, double gamma_pw, double kappa_pp, double q0, const char* name = "avg") {
    model::ChargeChannel c;
    c.name = name;
    c.species = {model::SpeciesCharging{kappa_pw, 8.8541878128e-12 * gamma_pw, kappa_pp, q0}};
    c.pairs = {model::PairCharging{}};
    return c;
}
}  // namespace

BOOST_AUTO_TEST_SUITE(transfer_kernels)

BOOST_AUTO_TEST_CASE(two_equal_spheres_relax_twice_as_fast_and_conserve) {
    // Reading notes: D = sigma_a - sigma_b decays by exp(-kappa dA (1/S + 1/S)), the sum is kept.
    const double S = sphere_surface(1.59e-3), qa = 3e-12, qb = -1e-12, kappa = 2700.0, dA = 2e-9;
    const double dq = pair_transfer(qa, S, qb, S, 0.0, 0.0, kappa, dA);
    const double a = qa + dq, b = qb - dq;
    BOOST_TEST((a - b) == (qa - qb) * std::exp(-2.0 * kappa * dA / S), tt::tolerance(1e-13));  // closed form
    BOOST_TEST(a + b == qa + qb, tt::tolerance(1e-15));
    BOOST_TEST(dq < 0.0);  // charge leaves the more charged sphere
}

BOOST_AUTO_TEST_CASE(small_increments_match_the_linear_law) {
    // For x = kappa dA / S << 1 the exact step reduces to Eq. 17 / Eq. 16, the linear law: the two
    // differ by the next term of 1 - e^(-x) = x (1 - x/2 + ...), a relative x/2.
    const double Si = sphere_surface(1e-3), Sj = sphere_surface(2e-3), qi = 1e-12, qj = -2e-12, kappa = 3.0, dA = 1e-14;
    const double e0g = 8.8541878128e-12 * 2e6;
    const double linear = -kappa * dA * (qi / Si - qj / Sj - e0g);
    const double x_pair = kappa * dA * (1 / Si + 1 / Sj), x_wall = kappa * dA / Si;
    BOOST_TEST(pair_transfer(qi, Si, qj, Sj, e0g, 0.0, kappa, dA) == linear, tt::tolerance(x_pair));
    const double sigma_sat = -1.5e-5;
    BOOST_TEST(wall_transfer(qi, Si, sigma_sat, 0.0, kappa, dA) == kappa * dA * (sigma_sat - qi / Si), tt::tolerance(x_wall));
}

BOOST_AUTO_TEST_CASE(large_increments_do_not_overshoot) {
    // kappa dA / S = 50: the exact step lands on saturation, where a linear step would overshoot.
    const double S = sphere_surface(1e-3), sigma_sat = -2e-5;
    const double q = 0.0, dq = wall_transfer(q, S, sigma_sat, 0.0, 5000.0, 50.0 * S / 5000.0);
    BOOST_TEST(q + dq == S * sigma_sat, tt::tolerance(1e-15));
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(charging_in_the_dem)

BOOST_AUTO_TEST_CASE(bouncing_particle_follows_the_closed_form) {
    // q_n = q_sat - (q_sat - q0) prod_k exp(-kappa dA_k / (4 pi r^2)) over all its increments.
    const double r = 1.59e-3, kappa = 14.265, gamma = -1.88e6, q0 = -2e-12;
    engine::WallSet walls;
    walls.planes.emplace_back(Vec3::Zero(), Vec3::UnitZ());
    engine::EngineSettings s;
    s.dt_s = 1e-6;
    engine::Engine e({species_of(r)}, {contact::particle_pair(ptfe, r, ptfe, r, 0.1, 0.9)},
                     {contact::particle_wall(ptfe, r, alu, 0.1, 0.9)}, walls, s);
    ChargeTracker q({channel(kappa, gamma, 2700.0, q0)});
    e.set_observer(&q);
    const int slot = e.insert(0, 0, Vec3(0, 0, r + 5e-3), Vec3(0.05, 0, 0));
    for (int k = 0; k < 300000; ++k) e.step();
    const auto& st = e.particles().stats[slot];
    BOOST_REQUIRE(st.n_wall_contacts >= 5);  // several bounces
    const double S = sphere_surface(r), q_sat = S * 8.8541878128e-12 * gamma;
    const double expected = q_sat - (q_sat - q0) * std::exp(-kappa * st.area_wall / S);
    // Each step's update is exact; the product of the step factors equals the exponential of the
    // summed area to round-off (~1e-16 per step over ~1e4 growing steps).
    BOOST_TEST(q.charge(0, slot) == expected, tt::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(particle_exchanges_conserve_charge) {
    // Particles in a closed box whose walls take no charge: only exchanges move charge, and each
    // adds to one particle exactly what it takes from the other. The total can change only by the
    // rounding of the additions: a random walk of N steps of at most eps max|q| each, bounded here
    // at 5 sqrt(N) eps max|q| (five standard deviations).
    const double r = 1.59e-3;
    engine::WallSet walls;
    walls.tube.emplace(9.5e-3, 0.0, 0.03);
    walls.planes.emplace_back(Vec3::Zero(), Vec3::UnitZ());
    walls.planes.emplace_back(Vec3(0, 0, 0.03), -Vec3::UnitZ());
    engine::EngineSettings s;
    s.dt_s = 1e-6;
    engine::Engine e({species_of(r)}, {contact::particle_pair(ptfe, r, ptfe, r, 0.1, 0.9)},
                     {contact::particle_wall(ptfe, r, alu, 0.1, 0.9)}, walls, s);
    ChargeTracker q({channel(14.0, -1.9e6, 2737.0, 0.0)}, /*walls_charge=*/false);
    e.set_observer(&q);
    double max_q = 0.0;
    for (int k = 0; k < 30; ++k) {
        const double a = 2.4 * k;
        const int slot = e.insert(0, k, Vec3(5e-3 * std::cos(a), 5e-3 * std::sin(a), 0.004 + 0.0008 * k),
                                  Vec3(0.2 * std::sin(a), 0.2 * std::cos(a), -0.3));
        // Give them charges of both signs (the initial charge of the channel is 0).
        q.set_charge(0, slot, (k % 3 - 1) * 1e-12 * (1 + 0.1 * k));
        max_q = std::max(max_q, std::abs(q.charge(0, slot)));
    }
    const double total0 = q.charge_inside(0);
    for (int k = 0; k < 100000; ++k) e.step();
    BOOST_REQUIRE(q.transfers() > 1000);
    BOOST_TEST(std::abs(q.charge_inside(0) - total0) <= 5.0 * std::sqrt(double(q.transfers())) * eps * max_q);
    // And the exchanges did move charge: the spread has shrunk.
    double spread = 0.0;
    for (int s2 : e.particles().active_slots) spread = std::max(spread, std::abs(q.charge(0, s2) - total0 / 30));
    BOOST_TEST(spread < max_q);
}

BOOST_AUTO_TEST_CASE(three_channels_in_one_run_equal_three_runs) {
    // Charges do not act on the mechanics (no electrostatic forces), so each channel of a
    // three-channel run equals a one-channel run, bit for bit.
    const double r = 1.59e-3;
    auto run = [&](std::vector<model::ChargeChannel> chans) {
        engine::WallSet walls;
        walls.tube.emplace(9.5e-3, 0.0, 0.03);
        walls.planes.emplace_back(Vec3::Zero(), Vec3::UnitZ());
        engine::EngineSettings s;
        s.dt_s = 1e-6;
        engine::Engine e({species_of(r)}, {contact::particle_pair(ptfe, r, ptfe, r, 0.1, 0.7)},
                         {contact::particle_wall(ptfe, r, alu, 0.1, 0.7)}, walls, s);
        ChargeTracker q(chans);
        e.set_observer(&q);
        for (int k = 0; k < 12; ++k)
            e.insert(0, k, Vec3(4e-3 * std::cos(k), 4e-3 * std::sin(k), 0.004 + 0.002 * k), Vec3(0, 0, -0.2));
        for (int k = 0; k < 60000; ++k) e.step();
        std::vector<std::vector<double>> out(chans.size());
        for (std::size_t c = 0; c < chans.size(); ++c)
            for (int s2 : e.particles().active_slots) out[c].push_back(q.charge(int(c), s2));
        return out;
    };
    const model::ChargeChannel lo = channel(9.805, -1.26e6, 2665.37, -1.98e-12, "min");
    const model::ChargeChannel av = channel(14.265, -1.88e6, 2736.93, -1.98e-12, "avg");
    const model::ChargeChannel hi = channel(19.656, -2.51e6, 2815.34, -1.98e-12, "max");
    const auto all = run({lo, av, hi});
    const auto a = run({lo}), b = run({av}), c = run({hi});
    BOOST_TEST(all[0] == a[0], tt::per_element());
    BOOST_TEST(all[1] == b[0], tt::per_element());
    BOOST_TEST(all[2] == c[0], tt::per_element());
    BOOST_TEST(all[0][0] != all[2][0]);  // the channels differ
}

BOOST_AUTO_TEST_SUITE_END()

#include "dem/charging/near_field.h"

BOOST_AUTO_TEST_SUITE(near_field_suite)

BOOST_AUTO_TEST_CASE(a_charge_behind_the_baffle_contributes_nothing) {
    geometry::HelicoidBaffleParams bp;
    bp.twist = 270.0 * M_PI / 180.0;
    const geometry::HelicoidBaffle baffle(bp);
    const geometry::BaffleStack stack(bp);
    // Two points 2 mm either side of the strip's face at mid-height, 4 mm from the axis.
    const double z = 0.02, phi = baffle.angle(z);
    const Vec3 u(std::cos(phi), std::sin(phi), 0.0), n = baffle.face_normal(4e-3, z);
    const Vec3 on = 4e-3 * u + Vec3(0, 0, z);
    const Vec3 a = on + 2e-3 * n, b = on - 2e-3 * n;
    NearFieldSettings s;
    s.baffle_images = false;
    const Vec3 screened = near_field(a, {b}, {1e-12}, -1, -1, &stack, s);
    BOOST_TEST(screened.norm() == 0.0);  // the grounded strip hides it completely (Fig. 3)
    s.baffle_screening = false;
    const Vec3 open = near_field(a, {b}, {1e-12}, -1, -1, &stack, s);
    BOOST_TEST(open.norm() == 1e-12 / (4 * M_PI * 8.8541878128e-12 * 16e-6), tt::tolerance(1e-12));  // Coulomb, 4 mm
    BOOST_TEST(!segment_crosses_baffle(baffle, a, a + 1e-3 * u));  // a segment on one side does not cross
}

BOOST_AUTO_TEST_CASE(point_charge_near_a_grounded_plane_has_the_image_field) {
    // A nearly flat strip (1 degree of twist): a charge q at height d above its face at the axis
    // sees its image -q at depth d; on the face below it the field is -2 q / (4 pi eps0 d^2) n,
    // the analytic grounded-plane result. The face's curvature at the axis is of order k d with
    // k = 0.39 rad/m, d = 1 mm: a relative 4e-4, so 1e-3 bounds it.
    geometry::HelicoidBaffleParams bp;
    bp.twist = 1.0 * M_PI / 180.0;
    const geometry::HelicoidBaffle baffle(bp);
    const geometry::BaffleStack stack(bp);
    const double z = 0.02, d = 1e-3, q = 2e-12;
    const Vec3 n = baffle.face_normal(0.0, z);
    const Vec3 face = Vec3(0, 0, z) + 0.5 * baffle.thickness() * n;
    const Vec3 source = face + d * n;
    NearFieldSettings s;
    s.baffle_screening = false;
    // The source and its image together, at the face point below the source.
    const Vec3 e = near_field(face + 1e-12 * n, {source}, {q}, -1, -1, &stack, s);
    const double expected = -2.0 * q / (4 * M_PI * 8.8541878128e-12 * d * d);
    BOOST_TEST(e.dot(n) == expected, tt::tolerance(1e-3));
    BOOST_TEST(std::abs(e.cross(n).norm()) < 1e-3 * std::abs(expected));  // no tangential field
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(electrostatic_forces)

BOOST_AUTO_TEST_CASE(two_like_charges_repel_with_coulombs_law) {
    // Two equal charges q at distance d in free space (no gravity, no walls): each accelerates at
    // a = q^2 / (4 pi eps0 d^2 m) away from the other. Over a time t with a t^2 << d the gap grows
    // by 2 (a t^2 / 2); the change of d during t alters a by 2 (a t^2)/d < 1e-4, so 1e-3 bounds it.
    const double r = 1.59e-3, q = 5e-11, d = 6e-3, dt = 1e-5;
    engine::EngineSettings s;
    s.dt_s = dt;
    s.gravity = Vec3::Zero();
    const model::Species sp = species_of(r);
    engine::Engine e({sp}, {contact::particle_pair(ptfe, r, ptfe, r, 0.1, 0.9)},
                     {contact::particle_wall(ptfe, r, alu, 0.1, 0.9)}, engine::WallSet{}, s);
    NearFieldSettings nf;
    nf.cutoff_m = 0.05;
    ChargeTracker tracker({channel(10.0, -1e6, 2700.0, q)}, true, nf);
    tracker.enable_forces(1);
    e.set_observer(&tracker);
    e.set_body_forces(&tracker);
    e.insert(0, 0, Vec3(-d / 2, 0, 0), Vec3::Zero());
    e.insert(0, 1, Vec3(d / 2, 0, 0), Vec3::Zero());
    const int steps = 200;
    for (int k = 0; k < steps; ++k) e.step();
    const double t = steps * dt;
    const double a = q * q / (4 * M_PI * 8.8541878128e-12 * d * d * sp.mass_kg);
    const double gap = e.particles().motion[1].position.x() - e.particles().motion[0].position.x();
    BOOST_TEST(a * t * t < 1e-4 * d);  // the premise of the tolerance
    // Velocity Verlet from a(0) = 0 (a particle's first force is evaluated in its first step)
    // moves each particle by (1/2) a dt^2 n (n - 1) after n steps of constant a.
    BOOST_TEST(gap - d == a * dt * dt * steps * (steps - 1), tt::tolerance(1e-3));
    // With one channel only: forces need the charges of the motion's own parameter set.
    ChargeTracker three({channel(1, 1, 1, 0, "min"), channel(1, 1, 1, 0, "avg"), channel(1, 1, 1, 0, "max")});
    BOOST_CHECK_THROW(three.enable_forces(1), std::invalid_argument);
}

BOOST_AUTO_TEST_SUITE_END()
