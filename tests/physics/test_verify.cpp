// verify/: CVODE single contacts against closed forms, and the DEM's velocity Verlet against CVODE.
#define BOOST_TEST_MODULE verify
#include <boost/test/data/test_case.hpp>
#include <boost/test/unit_test.hpp>

#include "dem/contact/hertz_normal.h"
#include "input/material_library.h"
#include "verify/apparatus.h"
#include "verify/convergence.h"
#include "verify/normal_impact.h"
#include "verify/oblique_impact.h"

#include <gsl/gsl_sf_gamma.h>

#include <cmath>

using namespace tribo;
using namespace tribo::contact;
using namespace tribo::verify;
namespace tt = boost::test_tools;
namespace bdata = boost::unit_test::data;

namespace {
const model::Material ptfe{"PTFE", 0.5e9, 0.46, 2200.0};
const model::Material pa66{"PA66", 2.8e9, 0.40, 1140.0};
const model::Material alu{"Aluminium", 70e9, 0.33, 2700.0};

struct Pairing {
    PairParameters pair;
    double radius, mass;
};
Pairing ptfe_on_aluminium(double r, double e) {
    return {particle_wall(ptfe, r, alu, 0.1, e), r, sphere_mass(r, ptfe.density_kg_m3)};
}
StepperCollisionInput wall_collision(double r, double e, double v) {
    StepperCollisionInput c;
    const Pairing p = ptfe_on_aluminium(r, e);
    c.pair = p.pair, c.radius_i = r, c.mass_i = p.mass, c.wall = true, c.normal_speed = v;
    return c;
}
}  // namespace

BOOST_AUTO_TEST_SUITE(undamped_hertz)

// Three pairings: soft on stiff wall, two equal stiff spheres, a sphere on an ideally rigid wall.
const std::vector<PairParameters> pairs = {
    particle_wall(ptfe, 0.794e-3, alu, 0.1, 1.0),
    particle_pair(pa66, 1.59e-3, pa66, 1.59e-3, 0.35, 1.0),
    particle_wall(pa66, 4.76e-3, model::rigid_material(), 0.35, 1.0),
};

BOOST_DATA_TEST_CASE(closed_forms, bdata::xrange(3) * bdata::make({0.01, 0.3, 1.0, 10.0}), which, v) {
    const PairParameters& p = pairs[which];
    NormalImpactInput in;
    in.pair = p;
    in.speed = v;
    const NormalImpactResult r = cvode_normal_impact(in);
    const double dmax = std::pow(15.0 * p.m_eff * v * v / (16.0 * p.Y_eff * std::sqrt(p.r_eff)), 0.4);
    const double fmax = 4.0 / 3.0 * p.Y_eff * std::sqrt(p.r_eff) * std::pow(dmax, 1.5);
    const double tc = 0.8 * gsl_sf_beta(0.4, 0.5) * dmax / v;  // (4/5) B(2/5, 1/2) delta_max / v
    // CVODE at rtol 1e-12 with roots located to round-off: 1e-8 relative is the bound
    // and leaves three decades of margin.
    BOOST_TEST(r.max_overlap_m == dmax, tt::tolerance(1e-8));
    BOOST_TEST(r.max_force_N == fmax, tt::tolerance(1e-8));
    BOOST_TEST(r.contact_time_s == tc, tt::tolerance(1e-8));
    BOOST_TEST(r.restitution == 1.0, tt::tolerance(1e-8));
    // A single hump: the summed area increments equal pi r* delta_max.
    BOOST_TEST(r.area_increment_sum_m2 == M_PI * p.r_eff * dmax, tt::tolerance(1e-8));
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(damped_restitution)

BOOST_DATA_TEST_CASE(restitution_in_equals_restitution_out,
                     bdata::make({0.1, 0.3, 0.5, 0.7, 0.9}) * bdata::make({0.01, 0.1, 1.0, 10.0}), e, v) {
    NormalImpactInput in;
    in.pair = ptfe_on_aluminium(1.59e-3, e).pair;
    in.speed = v;
    const NormalImpactResult r = cvode_normal_impact(in);
    // Ending at zero overlap, e_n = e exactly for every speed (Antypov & Elliott 2011); 1e-6 is the
    // issue's bound, far above CVODE's 1e-12 tolerance.
    BOOST_TEST(r.restitution == e, tt::tolerance(1e-6));
}

BOOST_DATA_TEST_CASE(no_tension_rebounds_harder, bdata::make({0.1, 0.5, 0.9}), e) {
    NormalImpactInput in;
    in.pair = ptfe_on_aluminium(1.59e-3, e).pair;
    in.speed = 1.0;
    in.contact_end = ContactEnd::no_tension;
    const NormalImpactResult r = cvode_normal_impact(in);
    BOOST_TEST_MESSAGE("no tension: input e = " << e << ", e_n = " << r.restitution);
    // The attractive tail of the force is cut, so less momentum is taken back: e_n > e.
    BOOST_TEST(r.restitution > e);
    BOOST_TEST(r.restitution < 1.0);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(energy)

BOOST_AUTO_TEST_CASE(elastic_impact_conserves_kinetic_plus_elastic_energy) {
    NormalImpactInput in;
    in.pair = ptfe_on_aluminium(1.59e-3, 1.0).pair;
    in.speed = 0.8;
    in.keep_trajectory = true;
    const NormalImpactResult r = cvode_normal_impact(in);
    const PairParameters& p = in.pair;
    const double e0 = 0.5 * p.m_eff * in.speed * in.speed;
    double worst = 0.0;
    for (const TrajectoryPoint& s : r.trajectory) {
        const double e = 0.5 * p.m_eff * s.overlap_rate_m_s * s.overlap_rate_m_s +
                         hertz_elastic_energy(p.Y_eff, p.r_eff, std::max(s.overlap_m, 0.0));
        worst = std::max(worst, std::abs(e - e0) / e0);
    }
    BOOST_TEST(r.trajectory.size() > 50u);
    // Conservation law; the integration tolerance (1e-12) bounds the drift well below 1e-9.
    BOOST_TEST(worst < 1e-9);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(verlet_order)

BOOST_AUTO_TEST_CASE(undamped_contact_is_second_order) {
    StepperCollisionInput c = wall_collision(0.794e-3, 1.0, 2.0);
    const double tc = cvode_reference(c).contact_time_s;
    const ConvergenceStudy s = convergence_study(c, tc / 10.0, 7, 3);
    // Velocity Verlet is second order for position-dependent forces; the band is 2 +- 0.2.
    BOOST_TEST(s.order_max_overlap == 2.0, tt::tolerance(0.1));
    BOOST_TEST(s.order_contact_time == 2.0, tt::tolerance(0.1));
    BOOST_TEST(s.order_delta_area_sum == 2.0, tt::tolerance(0.1));
}

BOOST_DATA_TEST_CASE(half_step_dashpot_is_first_order, bdata::make({0.3, 0.5, 0.9}), e) {
    StepperCollisionInput c = wall_collision(1.59e-3, e, 1.0);
    c.dashpot_velocity = DashpotVelocity::half_step;
    const double tc = cvode_reference(c).contact_time_s;
    const ConvergenceStudy s = convergence_study(c, tc / 10.0, 9, 3);
    // The dashpot sees v(t+dt/2) = v(t+dt) - a dt/2 + O(dt^2): an O(dt) force error, so order 1.
    // The band 0.15 covers the slow approach of e_n's order to 1 seen at 2500-5000 steps per contact.
    BOOST_TEST(s.order_max_overlap == 1.0, tt::tolerance(0.15));
    BOOST_TEST(s.order_contact_time == 1.0, tt::tolerance(0.15));
    BOOST_TEST(s.order_restitution == 1.0, tt::tolerance(0.15));
    BOOST_TEST(s.order_delta_area_sum == 1.0, tt::tolerance(0.15));
}

BOOST_DATA_TEST_CASE(full_step_dashpot_is_limited_by_the_onset, bdata::make({0.3, 0.5, 0.9}), e) {
    StepperCollisionInput c = wall_collision(1.59e-3, e, 1.0);
    const double tc = cvode_reference(c).contact_time_s;
    c.dashpot_velocity = DashpotVelocity::full_step_estimate;
    const ConvergenceStudy full = convergence_study(c, tc / 10.0, 11, 3);
    c.dashpot_velocity = DashpotVelocity::half_step;
    const ConvergenceStudy half = convergence_study(c, tc / 10.0, 11, 3);
    // v(t) + a(t) dt removes the O(dt) velocity lag, but the dashpot coefficient grows as
    // delta^(1/4): the force rises as (t - t0)^(1/4) at first touch, so the step that contains the
    // touch carries an O(dt^(5/4)) impulse error. Asymptotically the order is 5/4 (seen: 1.22-1.27
    // at 2500-10000 steps per contact); 0.1 covers that approach.
    BOOST_TEST(full.order_max_overlap == 1.25, tt::tolerance(0.1));
    BOOST_TEST(full.order_restitution == 1.25, tt::tolerance(0.1));
    BOOST_TEST(full.order_delta_area_sum == 1.25, tt::tolerance(0.1));
    // It is the more accurate of the two for delta_max and the summed dA at every dt from 20 steps
    // per contact on; for e_n at weak damping (e = 0.9) only from about 80 steps on, so from 160.
    for (std::size_t k = 1; k < full.levels.size(); ++k) {
        BOOST_TEST(full.levels[k].err_max_overlap < half.levels[k].err_max_overlap);
        BOOST_TEST(full.levels[k].err_delta_area_sum < half.levels[k].err_delta_area_sum);
        if (full.levels[k].steps_per_contact >= 160.0)
            BOOST_TEST(full.levels[k].err_restitution < half.levels[k].err_restitution);
    }
}

BOOST_AUTO_TEST_CASE(safe_time_step_meets_its_tolerance) {
    StepperCollisionInput c = wall_collision(0.794e-3, 0.5, 2.0);
    const SafeTimeStep safe = largest_safe_dt(c, 0.01, 24);
    const double ref = cvode_reference(c).delta_area_m2;
    // By construction every phase at the safe dt is within 1%; an independent, finer phase grid
    // can find a slightly worse phase between the 24 searched: allow 10% of the tolerance for it.
    c.dt = safe.dt_s;
    BOOST_TEST(worst_delta_area_error(c, ref, 97) <= 0.011);
    // ... and twice that dt breaks it (the error grows at least linearly with dt).
    c.dt = 2.0 * safe.dt_s;
    BOOST_TEST(worst_delta_area_error(c, ref, 24) > 0.01);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(oblique_sliding)

BOOST_DATA_TEST_CASE(gross_sliding_closed_forms,
                     bdata::make({0.1, 0.3}) * bdata::make({0.5, 0.9}) * bdata::make({70.0, 80.0}), mu, e, angle_deg) {
    const double r = 1.59e-3, m = sphere_mass(r, pa66.density_kg_m3);
    ObliqueImpactInput o;
    o.pair = particle_wall(pa66, r, alu, mu, e);
    o.radius_i = r, o.mass_i = m;
    const double v = 1.0, th = angle_deg * M_PI / 180.0;
    o.normal_speed = v * std::cos(th);
    o.tangential_speed = v * std::sin(th);
    const ObliqueImpactResult res = cvode_oblique_impact(o);
    BOOST_REQUIRE(res.starts_sliding);
    BOOST_TEST(res.stick_slip_transitions == 0);  // gross sliding throughout
    // Impulse balance with |F_t| = mu F_n^h and int F_n^h dt = m (1 + e) v_n (the dashpot's
    // impulse integrates to zero over a contact ending at zero overlap): e_t = 1 - mu (1+e)/tan th,
    // w' = (5/2) mu (1 + e) v_n / R. 1% is the bound; the lever arm r - delta/2 instead of
    // R changes the spin by about delta_max / (4 R) < 0.2%.
    BOOST_TEST(res.tangential_restitution == 1.0 - mu * (1.0 + e) / std::tan(th), tt::tolerance(0.01));
    BOOST_TEST(res.rebound_spin_i == 2.5 * mu * (1.0 + e) * o.normal_speed / r, tt::tolerance(0.01));
    BOOST_TEST(res.normal_restitution == e, tt::tolerance(1e-6));  // normal motion is unaffected
}

BOOST_AUTO_TEST_CASE(stepper_agrees_with_cvode_in_gross_sliding) {
    const double r = 1.59e-3;
    StepperCollisionInput c;
    c.pair = particle_wall(pa66, r, alu, 0.1, 0.7);
    c.radius_i = r, c.mass_i = sphere_mass(r, pa66.density_kg_m3);
    c.normal_speed = 0.5, c.tangential_speed = 2.0;
    const CollisionReference ref = cvode_reference(c);
    c.dt = ref.contact_time_s / 400.0;
    const StepperCollisionResult s = verlet_collision(c);
    // At 400 steps per contact the first-order terms are ~1/400 of O(1): 1% bounds them.
    BOOST_TEST(s.tangential_restitution == ref.tangential_restitution, tt::tolerance(0.01));
    BOOST_TEST(s.rebound_spin_i == ref.rebound_spin_i, tt::tolerance(0.01));
}

BOOST_AUTO_TEST_CASE(sticking_impact_has_transitions) {
    // A steep impact with high friction sticks for part of the contact (Maw, Barber & Fawcett 1976).
    const double r = 1.59e-3;
    ObliqueImpactInput o;
    o.pair = particle_wall(pa66, r, alu, 0.5, 0.7);
    o.radius_i = r, o.mass_i = sphere_mass(r, pa66.density_kg_m3);
    o.normal_speed = 1.0, o.tangential_speed = 0.2;
    const ObliqueImpactResult res = cvode_oblique_impact(o);
    BOOST_TEST(res.stick_slip_transitions >= 1);
    // Sticking takes less tangential momentum than mu (1 + e) v_n would.
    BOOST_TEST(res.tangential_restitution > 1.0 - 0.5 * 1.7 / 0.2);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(apparatus)

BOOST_AUTO_TEST_CASE(wall_drop_area_scales_with_radius_squared) {
    const auto lib = input::MaterialLibrary::load(std::string(TRIBO_TEST_CASES_DIR) + "/materials.toml");
    ApparatusSettings s;
    const auto rows = apparatus_table(lib, {"PTFE"}, s);
    BOOST_REQUIRE_EQUAL(rows.size(), 3u);
    // Hertz at fixed speed on a wall: delta_max ~ (m/sqrt(r))^(2/5) ~ r, so dA = pi r delta_max ~ r^2.
    // The normal motion does not depend on friction, so this holds to CVODE's tolerance (1e-8).
    const double ratio = rows[1].delta_area_cvode_m2 / rows[0].delta_area_cvode_m2;
    BOOST_TEST(ratio == std::pow(rows[1].radius_m / rows[0].radius_m, 2), tt::tolerance(1e-8));
    for (const ApparatusRow& row : rows) {
        // At the largest safe dt the stepper's dA is within 1% of CVODE's (that is what the dt means).
        BOOST_TEST(std::abs(row.kappa_ratio_stepper_over_cvode - 1.0) <= 0.0101);
    }
}

BOOST_AUTO_TEST_SUITE_END()
