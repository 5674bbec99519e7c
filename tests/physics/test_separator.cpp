// The free-fall separator (separator/): trajectories against closed forms, the numerical
// integrator against them, a terminal velocity, and grade/recovery against hand counts.
#define BOOST_TEST_MODULE separator
#include <boost/test/unit_test.hpp>

#include "separator/free_fall.h"
#include "separator/grade_recovery.h"

#include <cmath>
#include <numbers>

using namespace tribo::separator;

namespace {

// A bench-scale separator: 30 kV over 10 cm, 0.5 m plates, bins 0.2 m below them.
Plates plates() {
    Plates p;
    p.voltage_V = 30e3;
    p.gap_m = 0.10;
    p.length_m = 0.5;
    p.drop_to_bins_m = 0.2;
    for (int k = 0; k <= 10; ++k) p.bin_edges_m.push_back(-0.15 + 0.03 * k);
    return p;
}

// A 1.59 mm PTFE sphere (2150 kg/m^3) with charge q.
Particle ptfe(double q) {
    const double d = 1.59e-3;
    return {q, 2150.0 * std::numbers::pi * d * d * d / 6.0, d};
}

}  // namespace

BOOST_AUTO_TEST_SUITE(free_fall)

// Released at rest on the centre line: t1 = sqrt(2L/g) between the plates and T = sqrt(2(L+D)/g)
// to the bins, so x = a t1^2/2 + a t1 (T - t1) = a t1 (T - t1/2) with a = -qV/(gap m). Written
// independently of the implementation's stable root forms: agreement to rounding (1e-12).
BOOST_AUTO_TEST_CASE(release_at_rest_closed_form) {
    const Plates p = plates();
    for (const double q : {-1e-11, -5e-12, 0.0, 7e-12}) {
        const Particle s = ptfe(q);
        const Landing l = land_without_drag(p, s, Entry{});
        const double a = -q * p.voltage_V / (p.gap_m * s.mass_kg), g = gravity_m_s2;
        const double t1 = std::sqrt(2.0 * p.length_m / g), T = std::sqrt(2.0 * (p.length_m + p.drop_to_bins_m) / g);
        BOOST_REQUIRE(l.where == Landing::Where::bin);
        BOOST_TEST(l.x_m == a * t1 * (T - 0.5 * t1), boost::test_tools::tolerance(1e-12));
        BOOST_TEST(l.t_s == T, boost::test_tools::tolerance(1e-12));
        BOOST_TEST(l.vz_m_s == -g * T, boost::test_tools::tolerance(1e-12));
        if (q < 0.0) BOOST_TEST(l.x_m > 0.0);  // a negative particle is pushed to the positive electrode
    }
}

// A charge strong enough to reach the positive plate: from rest on the centre line the surface
// touches it when a t^2/2 = gap/2 - d/2, at t = sqrt((gap - d)/a), z = -g t^2/2.
BOOST_AUTO_TEST_CASE(plate_contact_closed_form) {
    const Plates p = plates();
    const Particle s = ptfe(-2e-10);
    const double a = -s.charge_C * p.voltage_V / (p.gap_m * s.mass_kg), t = std::sqrt((p.gap_m - s.diameter_m) / a);
    const Landing l = land_without_drag(p, s, Entry{});
    BOOST_REQUIRE(l.where == Landing::Where::positive_plate);
    BOOST_TEST(l.t_s == t, boost::test_tools::tolerance(1e-12));
    BOOST_TEST(l.z_m == -0.5 * gravity_m_s2 * t * t, boost::test_tools::tolerance(1e-12));
    const Landing m = land_without_drag(p, ptfe(2e-10), Entry{});
    BOOST_TEST((m.where == Landing::Where::negative_plate));
}

// The numerical integrator (GSL rk8pd, tolerance 1e-12) against the ballistic closed form without
// drag: the deflection at the bins and the flight time to 1e-9 relative, over entries with lateral
// and downward speed and charges of both signs (1e-9: three orders above the integrator's
// tolerance, which the bisected crossing and the error's growth over ~1e3 steps stay well within).
BOOST_AUTO_TEST_CASE(integrator_matches_ballistic_solution) {
    const Plates p = plates();
    const Air still{};
    for (const double q : {-1.5e-11, -4e-12, 3e-12, 1.2e-11})
        for (const Entry e : {Entry{0.0, 0.0, 0.0}, Entry{0.01, -0.05, -0.8}, Entry{-0.02, 0.1, -1.5}}) {
            const Particle s = ptfe(q);
            const Landing exact = land_without_drag(p, s, e), num = land_integrated(p, s, e, still);
            BOOST_REQUIRE((exact.where == num.where));
            const double deflection = exact.x_m - e.x_m;
            BOOST_TEST(std::abs(num.x_m - exact.x_m) <= 1e-9 * std::abs(deflection));
            BOOST_TEST(num.t_s == exact.t_s, boost::test_tools::tolerance(1e-9));
        }
}

// With Stokes' drag the motion also has a closed form (linear ODE): the integrator agrees with it
// to 1e-9 relative on the deflection and the time, for a particle small enough for drag to matter
// (100 um PTFE: tau = m / (3 pi mu d) = 66 ms against a flight of ~0.4 s).
BOOST_AUTO_TEST_CASE(integrator_matches_stokes_closed_form) {
    const Plates p = plates();
    Air air;
    air.drag = Drag::stokes;
    const double d = 100e-6;
    for (const double q : {-2e-14, 5e-14}) {
        const Particle s{q, 2150.0 * std::numbers::pi * d * d * d / 6.0, d};
        for (const Entry e : {Entry{0.0, 0.0, 0.0}, Entry{0.01, 0.05, -1.0}}) {
            const Landing exact = land_stokes_closed_form(p, s, e, air), num = land_integrated(p, s, e, air);
            BOOST_REQUIRE((exact.where == num.where));
            BOOST_TEST(std::abs(num.x_m - exact.x_m) <= 1e-9 * std::abs(exact.x_m - e.x_m));
            BOOST_TEST(num.t_s == exact.t_s, boost::test_tools::tolerance(1e-9));
        }
    }
}

// Schiller-Naumann drag: after a long drop a sphere falls at its terminal speed, where
// m g = 3 pi mu d v (1 + 0.15 Re^0.687); that root (by bisection here) and the integrated speed agree
// to 1e-6 (the approach to terminal speed is exponential; 20 m is ~60 relaxation lengths).
BOOST_AUTO_TEST_CASE(schiller_naumann_terminal_speed) {
    Plates p = plates();
    p.drop_to_bins_m = 20.0;
    p.bin_edges_m = {-1.0, 1.0};
    Air air;
    air.drag = Drag::schiller_naumann;
    const double d = 200e-6;
    const Particle s{0.0, 2150.0 * std::numbers::pi * d * d * d / 6.0, d};
    auto excess = [&](double v) {
        const double re = air.density_kg_m3 * v * d / air.viscosity_Pa_s;
        return s.mass_kg * gravity_m_s2 - 3.0 * std::numbers::pi * air.viscosity_Pa_s * d * v * (1.0 + 0.15 * std::pow(re, 0.687));
    };
    double lo = 0.0, hi = 10.0;
    for (int i = 0; i < 200; ++i) (excess(0.5 * (lo + hi)) > 0.0 ? lo : hi) = 0.5 * (lo + hi);
    const Landing l = land_integrated(p, s, Entry{}, air);
    BOOST_TEST(-l.vz_m_s == lo, boost::test_tools::tolerance(1e-6));
}

BOOST_AUTO_TEST_CASE(bins) {
    const std::vector<double> e{-0.1, 0.0, 0.1};
    BOOST_TEST(bin_of(e, -0.05) == 0);
    BOOST_TEST(bin_of(e, 0.05) == 1);
    BOOST_TEST(bin_of(e, 0.1) == 1);  // the outer edge belongs to the last bin
    BOOST_TEST(bin_of(e, 0.11) == -1);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(grade_recovery)

// Hand count: species 0 (1 kg in the + bin, 3 kg in the - bin, 1 kg on the + plate), species 1
// (2 kg in the - bin); recovery and grade by their definitions, and the mass balance exact.
BOOST_AUTO_TEST_CASE(hand_count) {
    const std::vector<double> edges{-0.1, 0.0, 0.1};
    auto in_bin = [](int b) { Landing l; l.where = Landing::Where::bin; l.bin = b; return l; };
    Landing plate;
    plate.where = Landing::Where::positive_plate;
    const std::vector<SpeciesSplit> s =
        split_by_species(2, {0, 0, 0, 1}, {1.0, 3.0, 1.0, 2.0}, {in_bin(1), in_bin(0), plate, in_bin(0)}, edges);
    BOOST_TEST(recovery(s, 0, Side::positive_electrode, edges) == 1.0 / 5.0);
    BOOST_TEST(recovery(s, 0, Side::negative_electrode, edges) == 3.0 / 5.0);
    BOOST_TEST(grade(s, 0, Side::negative_electrode, edges) == 3.0 / 5.0);
    BOOST_TEST(grade(s, 1, Side::negative_electrode, edges) == 2.0 / 5.0);
    BOOST_TEST(grade(s, 0, Side::positive_electrode, edges) == 1.0);
    BOOST_TEST(s[0].positive_plate_kg == 1.0);
    for (const auto& x : s)
        BOOST_TEST(x.product_kg(Side::positive_electrode, edges) + x.product_kg(Side::negative_electrode, edges) +
                       x.positive_plate_kg + x.negative_plate_kg + x.outside_kg == x.fed_kg);
}

BOOST_AUTO_TEST_SUITE_END()
