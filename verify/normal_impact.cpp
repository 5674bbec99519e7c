#include "verify/normal_impact.h"

#include "dem/contact/contact_area.h"
#include "dem/contact/damping.h"
#include "dem/contact/hertz_normal.h"

#include "numerics/cvode_solver.h"

#include <algorithm>
#include <cmath>

namespace tribo::verify {

using namespace tribo::contact;

double normal_force(const PairParameters& p, double overlap, double overlap_rate) {
    const double d = std::max(overlap, 0.0);  // the solver probes slightly negative overlaps
    const double c = dashpot_coefficient(p.beta, p.m_eff, hertz_normal_stiffness(p.Y_eff, p.r_eff, d));  // Eq. 7
    return hertz_normal_force(p.Y_eff, p.r_eff, d) + c * overlap_rate;                                 // Eqs. 1, 2
}

namespace {
// d/dt of the total normal force along the trajectory:
// dF/dt = S_n ddelta + c'(delta) ddelta^2 + c(delta) d2delta, with c ~ delta^(1/4) so c' = c / (4 delta).
double normal_force_rate(const PairParameters& p, double overlap, double rate) {
    const double d = std::max(overlap, 0.0);
    if (d == 0.0) return 0.0;
    const double sn = hertz_normal_stiffness(p.Y_eff, p.r_eff, d);
    const double c = dashpot_coefficient(p.beta, p.m_eff, sn);
    const double accel = -normal_force(p, d, rate) / p.m_eff;
    return sn * rate + c / (4.0 * d) * rate * rate + c * accel;
}
}  // namespace

NormalImpactResult cvode_normal_impact(const NormalImpactInput& in) {
    const PairParameters& p = in.pair;
    const double delta_scale = hertz_max_overlap(p.m_eff, p.Y_eff, p.r_eff, in.speed);
    const double t_scale = delta_scale / in.speed;

    auto rhs = [&p](double, const double* y, double* ydot) {
        ydot[0] = y[1];
        ydot[1] = -normal_force(p, y[0], y[1]) / p.m_eff;
    };
    enum { MAX_COMPRESSION, MAX_FORCE, SEPARATION, NO_TENSION_END };
    auto roots = [&p](double, const double* y, double* g) {
        g[MAX_COMPRESSION] = y[1];
        g[MAX_FORCE] = normal_force_rate(p, y[0], y[1]);
        g[SEPARATION] = y[0];
        g[NO_TENSION_END] = normal_force(p, y[0], y[1]);
    };
    const double atol_factor = 1e-3 * in.rtol;
    numerics::CvodeSolver solver(2, rhs, roots, {-1, -1, -1, -1}, in.rtol, {atol_factor * delta_scale, atol_factor * in.speed});
    std::vector<double> y{0.0, in.speed};
    solver.start(0.0, y);
    solver.set_max_step(0.05 * t_scale);

    NormalImpactResult r;
    double area_before = 0.0;
    bool compressed = false;
    auto record = [&](double t) {
        const double area = contact_area(p.r_eff, y[0]);
        r.area_increment_sum_m2 += contact_area_increase(area_before, area);
        area_before = area;
        if (in.keep_trajectory) r.trajectory.push_back({t, y[0], y[1], normal_force(p, y[0], y[1])});
    };
    if (in.keep_trajectory) r.trajectory.push_back({0.0, 0.0, in.speed, 0.0});
    for (;;) {
        const numerics::CvodeSolver::Step s = solver.step(100.0 * t_scale, y);
        record(s.t);
        if (!s.root) {
            if (s.t > 50.0 * t_scale) throw std::runtime_error("normal impact: no separation found");
            continue;
        }
        if (s.roots_found[MAX_COMPRESSION]) {
            r.max_overlap_m = y[0];
            r.time_of_max_overlap_s = s.t;
            compressed = true;
        }
        if (s.roots_found[MAX_FORCE]) r.max_force_N = std::max(r.max_force_N, normal_force(p, y[0], y[1]));
        const bool ends = compressed && (s.roots_found[SEPARATION] ||
                                         (in.contact_end == ContactEnd::no_tension && s.roots_found[NO_TENSION_END]));
        if (ends) {
            r.contact_time_s = s.t;
            r.restitution = -y[1] / in.speed;
            break;
        }
    }
    // An undamped contact reaches its largest force at maximum compression.
    r.max_force_N = std::max(r.max_force_N, hertz_normal_force(p.Y_eff, p.r_eff, r.max_overlap_m));
    r.delta_area_m2 = contact_area(p.r_eff, r.max_overlap_m);
    r.solver_steps = solver.steps_taken();
    r.solver_warnings = solver.warnings();
    return r;
}

}  // namespace tribo::verify
