#include "verify/oblique_impact.h"

#include "dem/contact/contact_area.h"
#include "dem/contact/hertz_normal.h"

#include "numerics/cvode_solver.h"
#include "verify/oblique_model.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <limits>
#include <vector>
#include <stdexcept>

namespace tribo::verify {

using namespace tribo::contact;

namespace {

using namespace oblique;

double degrees(double rad) { return rad * 180.0 / std::numbers::pi; }

// The Coulomb mode after a step that ended on roots (Eqs. 5, 6). The root that fired only says
// where to look; the new mode is chosen from the state by the rate condition R_s, so that a
// root reached only to round-off cannot flip it:
//  - stick, |F_s| has reached the limit (plus the margin): slip in the spring's direction s if
//    a sticking spring would outgrow the limit (R_s > 0). Otherwise the margin was reached only
//    by a tangency met to round-off (D' = R_s there): stick on; the event fires again when
//    |F_s| next rises through the limit, whenever that is.
//  - slip, R_s has fallen through zero: the spring no longer outgrows the limit, so it sticks,
//    starting on the limit.
int next_mode(const Model& model, const std::vector<double>& y, const std::vector<int>& found) {
    if (model.mode == 0 && found[STICK_TO_SLIP]) {
        const int s = y[SPRING] > 0.0 ? +1 : -1;
        return model.excess_rate(y.data(), s) > 0.0 ? s : 0;
    }
    if (model.mode != 0 && found[SLIP_TO_STICK]) return 0;
    return model.mode;
}

// Mode at first touch, where F_s and mu F_n^h both vanish, so the Coulomb condition is decided
// by the limit of their ratio as delta -> 0, i.e. by the ratio of the incremental stiffnesses:
// sticking, the spring grows as dF_s = S_t |v_s| dt = 8 G* sqrt(r* delta) (|v_s| / v_n) d delta
// (Eq. 6 with d delta = v_n dt), the limit as mu dF_n^h = mu 2 Y* sqrt(r* delta) d delta (Eqs. 2,
// 5), so |F_s| / (mu F_n^h) -> 4 G* |v_s| / (mu Y* v_n) (constant velocities to leading order in
// delta). Above one, a sticking spring would exceed the limit at once: the contact slides from
// the start, against the slip velocity. Below one it sticks, with the margin
// D = |F_s| - mu F_n^h < 0 from the first instant; the stick -> slip event then watches it.
int first_touch_mode(const Model& model, const Frame& f0, double normal_speed) {
    const PairParameters& p = model.in.pair;
    const int against_slip = f0.v_s > 0.0 ? -1 : +1;
    if (model.frictionless()) return against_slip;
    const double onset_ratio = 4.0 * p.G_eff * std::abs(f0.v_s) / (p.friction * p.Y_eff * normal_speed);
    return onset_ratio > 1.0 ? against_slip : 0;
}

// Where a shear dashpot acts in one mode only (Eq. 9 while sticking or while slipping), the
// contact can reach a state on the limit where neither mode is consistent: R_s rises under
// stick and falls under slip. It then chatters along the limit, each cycle a stick until the
// spring exceeds the limit by the margin and a slip until R_s falls back through zero: the
// Filippov sliding motion to within the margin, which the stepper's step-by-step chatter also
// approaches (a PTFE-PA66 pair at V_t = 1 m/s: 18395 transitions in about a second, e_t equal
// to the stepper's to first order in dt). A sequence of transitions longer than this bound
// means the mode chatters without end instead.
constexpr int max_transitions = 1000000;

}  // namespace

ObliqueImpactResult cvode_oblique_impact(const ObliqueImpactInput& in) {
    const PairParameters& p = in.pair;
    if (!(in.normal_speed > 0.0)) throw std::invalid_argument("oblique impact: the normal speed must be positive");
    Model model{in, sphere_inertia(in.mass_i, in.radius_i),
                in.wall ? std::numeric_limits<double>::infinity() : sphere_inertia(in.mass_j, in.radius_j)};

    const double delta_scale = hertz_max_overlap(p.m_eff, p.Y_eff, p.r_eff, in.normal_speed);
    const double t_scale = delta_scale / in.normal_speed;
    const double v_scale = std::max(std::hypot(in.normal_speed, in.tangential_speed),
                                    std::abs(in.spin_i) * in.radius_i + std::abs(in.spin_j) * in.radius_j);
    const double f_scale = hertz_normal_force(p.Y_eff, p.r_eff, delta_scale);
    const double spin_scale = v_scale / in.radius_i;
    const double a = 1e-3 * in.rtol;
    numerics::CvodeSolver solver(
        N_STATE, [&model](double, const double* y, double* yd) { model.rhs(y, yd); },
        [&model](double, const double* y, double* g) { model.roots(y, g); }, {-1, -1, -1, +1, -1}, in.rtol,
        {a * delta_scale, a * delta_scale, a * v_scale, a * v_scale, a * spin_scale, a * spin_scale, a * f_scale});

    // First touch: i sits on j (or the wall) along z, moving down with the tangential speed along x.
    std::vector<double> y{0.0, 0.0, in.tangential_speed, -in.normal_speed, in.spin_i, in.spin_j, 0.0};
    const Frame f0 = model.frame(y.data());

    model.mode = first_touch_mode(model, f0, in.normal_speed);
    // 100 times the relative tolerance of the largest limit, mu F_n^h(delta_max): far above the
    // spring's integration error (atol 1e-3 rtol f_scale, rtol |F_s|), so round-off cannot end a
    // stick; a slip starts when the spring exceeds the limit by this little.
    model.slip_margin = 1e2 * in.rtol * p.friction * f_scale;

    ObliqueImpactResult r;
    r.starts_sliding = model.mode != 0 && (f0.v_s != 0.0 || !model.frictionless());
    r.incidence_angle_deg = degrees(std::atan2(in.tangential_speed, in.normal_speed));
    solver.start(0.0, y);
    solver.set_max_step(0.05 * t_scale);
    bool compressed = false;
    for (;;) {
        const numerics::CvodeSolver::Step s = solver.step(100.0 * t_scale, y);
        if (!s.root) {
            if (s.t > 50.0 * t_scale) throw std::runtime_error("oblique impact: no separation found");
            continue;
        }
        const Frame f = model.frame(y.data());
        if (s.roots_found[MAX_COMPRESSION]) {
            r.max_overlap_m = f.overlap;
            compressed = true;
        }
        const bool ends = compressed && (s.roots_found[SEPARATION] || (in.options.contact_end == ContactEnd::no_tension &&
                                                                        s.roots_found[NO_TENSION_END]));
        if (ends) {
            r.contact_time_s = s.t;
            r.normal_restitution = -f.v_n / (-in.normal_speed);
            const double vt = y[U] * f.tx + y[W] * f.tz;
            r.tangential_restitution = in.tangential_speed != 0.0 ? vt / in.tangential_speed : 0.0;
            r.rebound_normal_velocity_m_s = f.v_n;
            r.rebound_tangential_velocity_m_s = vt;
            r.rebound_spin_i = y[SPIN_I];
            r.rebound_spin_j = y[SPIN_J];
            r.rebound_angle_contact_deg = degrees(std::atan2(f.v_s, f.v_n));
            break;
        }
        const int mode = next_mode(model, y, s.roots_found);
        if (mode != model.mode) {
            if (mode == 0) y[SPRING] = model.spring(y.data(), f);  // the spring starts from the limit
            if (++r.stick_slip_transitions > max_transitions)
                throw std::runtime_error("oblique impact: the stick/slip mode chatters (more than 1000000 transitions)");
            model.mode = mode;
            solver.start(s.t, y);  // the right-hand side and the event functions changed
        }
    }
    r.delta_area_m2 = contact_area(p.r_eff, r.max_overlap_m);
    r.solver_warnings = solver.warnings();
    return r;
}

}  // namespace tribo::verify
