// verify/oblique_impact.h: the Coulomb stick/slip events of CVODE's oblique impact over a dense
// sweep of the tangential speed, from sticking (V_t << mu V_n) through the onset of sliding at
// first touch to gross sliding (V_t = 5 mu V_n), against the DEM stepper at a fine step and for
// continuity. Steel and polyethylene spheres of 10 um on a rigid wall at 5 m/s, mu = 0.3, e = 1.
#include <boost/test/data/test_case.hpp>
#include <boost/test/unit_test.hpp>

#include "model/material.h"
#include "verify/convergence.h"
#include "verify/oblique_impact.h"

#include <algorithm>
#include <cmath>
#include <vector>

using namespace tribo;
using namespace tribo::contact;
using namespace tribo::verify;
namespace bdata = boost::unit_test::data;

namespace {
const model::Material steel{"steel", 208e9, 0.3, 7850.0};
const model::Material polyethylene{"PE", 1e9, 0.4, 1400.0};
constexpr double radius = 10e-6, normal_speed = 5.0, friction = 0.3;
constexpr int intervals = 80;  // V_t / (mu V_n) = 5 k / 80, steps of 1/16 (exact in binary)

struct Point {
    double q;                       // V_t / (mu V_n)
    double cvode[2];                // rebound tangential velocity V'.t [m/s], spin [rad/s]
    double coarse[2], fine[2];      // the stepper at t_c / 2000 and t_c / 4000
    int transitions;
    bool starts_sliding;
};

std::vector<Point> sweep(const model::Material& m) {
    std::vector<Point> points;
    for (int k = 0; k <= intervals; ++k) {
        Point p{};
        p.q = 5.0 * k / intervals;
        StepperCollisionInput c;
        c.pair = particle_wall(m, radius, model::rigid_material(), friction, 1.0);
        c.radius_i = radius, c.mass_i = sphere_mass(radius, m.density_kg_m3), c.wall = true;
        c.normal_speed = normal_speed, c.tangential_speed = p.q * friction * normal_speed;
        const ObliqueImpactResult r = cvode_oblique_impact(oblique_input(c));
        BOOST_TEST_REQUIRE(r.solver_warnings.empty());
        p.cvode[0] = r.rebound_tangential_velocity_m_s, p.cvode[1] = r.rebound_spin_i;
        p.transitions = r.stick_slip_transitions, p.starts_sliding = r.starts_sliding;
        for (int level = 0; level < 2; ++level) {
            c.dt = r.contact_time_s / (level == 0 ? 2000.0 : 4000.0);
            const StepperCollisionResult s = verlet_collision(c);
            double* out = level == 0 ? p.coarse : p.fine;
            out[0] = s.relative_velocity_after[0], out[1] = s.rebound_spin_i;
        }
        points.push_back(p);
    }
    return points;
}
}  // namespace

BOOST_AUTO_TEST_SUITE(coulomb_sweeps)

BOOST_DATA_TEST_CASE(stick_slip_sweep_against_the_stepper, bdata::make({0, 1}), which) {
    const model::Material& m = which == 0 ? steel : polyethylene;
    const PairParameters pair = particle_wall(m, radius, model::rigid_material(), friction, 1.0);
    const std::vector<Point> points = sweep(m);
    // Units of the two outputs: mu V_n for the tangential velocity, mu V_n / r for the spin.
    // CVODE resolves them to about rtol = 1e-12 of these; 1e-9 of them is the floor of both
    // bounds below (it matters only at V_t = 0, where every value is zero).
    const double unit[2] = {friction * normal_speed, friction * normal_speed / radius};
    const char* name[2] = {"V'.t", "spin"};
    for (std::size_t k = 0; k < points.size(); ++k) {
        const Point& p = points[k];
        BOOST_TEST_CONTEXT(m.name << " at V_t / (mu V_n) = " << p.q) {
            // First touch (oblique_impact.cpp): slides from the start iff the ratio of the
            // incremental stiffnesses 4 G* V_t / (mu Y* V_n) exceeds one, i.e. above
            // V_t / (mu V_n) = Y* / (4 G*): 1.214 for steel, 1.333 for polyethylene (no sweep
            // point lies on either). Every stick, from first touch or after sliding, ends in a
            // slip before separation, since the limit mu F_n^h falls to zero there and the spring
            // in general does not: one transition when sticking first (V_t > 0), two (slide,
            // stick, slide) when sliding first.
            BOOST_TEST(p.starts_sliding == (p.q > pair.Y_eff / (4.0 * pair.G_eff)));
            BOOST_TEST(p.transitions == (p.q == 0.0 ? 0 : p.starts_sliding ? 2 : 1));
            for (int o = 0; o < 2; ++o) {
                BOOST_TEST_CONTEXT(name[o]) {
                    // (a) CVODE equals the stepper at t_c / 4000 within the stepper's error. The
                    // stepper's error here falls by 2 to 2.6 per halving of dt (order 1 to 1.4,
                    // measured at t_c / 2000, 4000, 8000: the Coulomb switches fall between
                    // steps), so the error of the finer step is at most about |fine - coarse|
                    // (Richardson with order 1). That difference samples an error that also
                    // oscillates with the switches' phase on the step grid and can vanish by
                    // coincidence at one point, so its envelope is taken over the point and its
                    // neighbours. Measured: CVODE within 1.47 of that envelope (at most 1.1e-5 of
                    // the unit), so the bound of 3 leaves a margin of 2; the missed slip this
                    // guards against (an uncapped spring for 0.82 < V_t / (mu V_n) < 1.21 on
                    // steel) was off by 0.9 of the value, over 1e4 times the envelope.
                    double envelope = 0.0;
                    for (std::size_t j = k == 0 ? 0 : k - 1; j <= std::min(k + 1, points.size() - 1); ++j)
                        envelope = std::max(envelope, std::abs(points[j].fine[o] - points[j].coarse[o]));
                    BOOST_TEST(std::abs(p.cvode[o] - p.fine[o]) <= 3.0 * envelope + 1e-9 * unit[o]);
                    // (b) Continuity: the step from this point to the next is no larger than twice
                    // the larger of the steps on either side, i.e. than the local slope times the
                    // spacing, with a factor for the slope's change. Measured up to 1.017 (the
                    // onset of sliding at first touch is a kink, not a jump); a jump of the outputs,
                    // as at both ends of the band where the slip was missed, fails it.
                    if (k == 0 || k + 1 == points.size()) continue;
                    const double step = std::abs(points[k + 1].cvode[o] - p.cvode[o]);
                    const double before = std::abs(p.cvode[o] - points[k - 1].cvode[o]);
                    const double after =
                        k + 2 < points.size() ? std::abs(points[k + 2].cvode[o] - points[k + 1].cvode[o]) : before;
                    BOOST_TEST(step <= 2.0 * std::max(before, after) + 1e-9 * unit[o]);
                }
            }
        }
    }
}

BOOST_DATA_TEST_CASE(chatter_along_the_limit_with_a_dashpot_in_one_mode, bdata::make({0.95, 1.0, 1.05}), vt) {
    // A PTFE sphere (1.59 mm) on a PA66 sphere (3.18 mm), e = 0.5, mu = 0.3, V_n = 0.8 m/s,
    // spins 100 and -50 rad/s, the shear dashpot (Eq. 9) acting only while sticking. After the
    // first slip the contact reaches a state on the limit where R_s rises under stick and falls
    // under slip, so that neither mode holds; it chatters along the limit (oblique_impact.cpp).
    const model::Material ptfe{"PTFE", 0.5e9, 0.46, 2200.0}, pa66{"PA66", 2.8e9, 0.40, 1140.0};
    StepperCollisionInput c;
    c.pair = particle_pair(ptfe, 1.59e-3, pa66, 3.18e-3, 0.3, 0.5);
    c.radius_i = 1.59e-3, c.mass_i = sphere_mass(1.59e-3, ptfe.density_kg_m3);
    c.wall = false, c.radius_j = 3.18e-3, c.mass_j = sphere_mass(3.18e-3, pa66.density_kg_m3);
    c.normal_speed = 0.8, c.tangential_speed = vt, c.spin_i = 100.0, c.spin_j = -50.0;
    const ObliqueImpactResult r = cvode_oblique_impact(oblique_input(c));
    BOOST_TEST(r.solver_warnings.empty());
    // The stepper at t_c / 4000, 8000, 16000: its outputs (e_t, spin_i, spin_j) per level.
    double level[3][3];
    for (int l = 0; l < 3; ++l) {
        c.dt = r.contact_time_s / (4000.0 * (1 << l));
        const StepperCollisionResult st = verlet_collision(c);
        level[l][0] = st.tangential_restitution, level[l][1] = st.rebound_spin_i, level[l][2] = st.rebound_spin_j;
    }
    // CVODE equals the stepper at t_c / 16000 within the stepper's error. That error is of first
    // order but irregular along the limit (it falls by 1.4 to 2.2 per halving, measured down to
    // t_c / 32000), so the error of the finest level is taken as the larger of the two successive
    // differences (Richardson with order 1 on each pair). Measured: CVODE within 0.9 to 1.25 of
    // that estimate, so the bound of 3 leaves a margin of 2; ignoring the chatter (CVODE stuck on
    // one mode) was off by up to 1.3% in e_t and 2% in the spins, over 300 times the estimate.
    const double cv[3] = {r.tangential_restitution, r.rebound_spin_i, r.rebound_spin_j};
    const char* name[3] = {"e_t", "spin_i", "spin_j"};
    for (int o = 0; o < 3; ++o)
        BOOST_TEST_CONTEXT(name[o]) {
            const double estimate = std::max(std::abs(level[1][o] - level[0][o]), std::abs(level[2][o] - level[1][o]));
            BOOST_TEST(std::abs(cv[o] - level[2][o]) <= 3.0 * estimate);
        }
}

BOOST_AUTO_TEST_SUITE_END()
