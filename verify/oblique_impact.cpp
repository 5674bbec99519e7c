#include "verify/oblique_impact.h"

#include "verify/cvode_solver.h"
#include "verify/normal_impact.h"

#include <cmath>
#include <numbers>
#include <limits>
#include <stdexcept>

namespace tribo::verify {

using namespace tribo::contact;

namespace {

enum State { X, Z, U, W, SPIN_I, SPIN_J, SPRING, N_STATE };
enum Root { MAX_COMPRESSION, SEPARATION, NO_TENSION_END, STICK_TO_SLIP, SLIP_TO_STICK, N_ROOT };

struct Frame {
    double nx, nz, tx, tz;  // normal (j -> i) and tangent t = y x n, in (x, z) components
    double overlap, lever_i, lever_j;
    double v_n, v_s;        // normal relative velocity (V.n) and slip velocity of the contact point
};

struct Model {
    const ObliqueImpactInput& in;
    double inertia_i, inertia_j;  // inertia_j = inf for a wall
    int mode = 0;                 // 0 stick, +1 / -1 slip with F_s = mode * mu F_n^h

    Frame frame(const double* y) const {
        Frame f{};
        if (in.wall) {
            f.nx = 0.0, f.nz = 1.0;
            f.overlap = in.radius_i - y[Z];
        } else {
            const double d = std::hypot(y[X], y[Z]);
            f.nx = y[X] / d, f.nz = y[Z] / d;
            f.overlap = in.radius_i + in.radius_j - d;
        }
        f.tx = f.nz, f.tz = -f.nx;  // t = y x n
        const double d = std::max(f.overlap, 0.0);
        f.lever_i = in.radius_i - 0.5 * d;
        f.lever_j = in.wall ? 0.0 : in.radius_j - 0.5 * d;
        f.v_n = y[U] * f.nx + y[W] * f.nz;
        f.v_s = y[U] * f.tx + y[W] * f.tz - (y[SPIN_I] * f.lever_i + y[SPIN_J] * f.lever_j);
        return f;
    }
    bool shear_dashpot_on() const {
        switch (in.options.shear_dashpot) {
            case ShearDashpot::while_sticking: return mode == 0;
            case ShearDashpot::while_slipping: return mode != 0;
            case ShearDashpot::always: return true;
            case ShearDashpot::never: return false;
        }
        return false;
    }
    // Shear spring force: the state while sticking, the Coulomb limit (Eq. 5) while slipping.
    double spring(const double* y, const Frame& f) const {
        const double d = std::max(f.overlap, 0.0);
        return mode == 0 ? y[SPRING] : mode * in.pair.friction * hertz_normal_force(in.pair.Y_eff, in.pair.r_eff, d);
    }
    double tangential_force(const double* y, const Frame& f) const {
        const PairParameters& p = in.pair;
        const double d = std::max(f.overlap, 0.0);
        const double c_t = shear_dashpot_on() ? dashpot_coefficient(p.beta, p.m_eff, mindlin_shear_stiffness(p.G_eff, p.r_eff, d)) : 0.0;
        return spring(y, f) - c_t * f.v_s;  // Eq. 9
    }
    double total_normal_force(const Frame& f) const { return normal_force(in.pair, f.overlap, -f.v_n); }

    void rhs(const double* y, double* ydot) const {
        const PairParameters& p = in.pair;
        const Frame f = frame(y);
        const double d = std::max(f.overlap, 0.0);
        const double fn = total_normal_force(f);
        const double ft = tangential_force(y, f);
        ydot[X] = y[U];
        ydot[Z] = y[W];
        ydot[U] = (fn * f.nx + ft * f.tx) / p.m_eff;
        ydot[W] = (fn * f.nz + ft * f.tz) / p.m_eff;
        ydot[SPIN_I] = -f.lever_i * ft / inertia_i;
        ydot[SPIN_J] = in.wall ? 0.0 : -f.lever_j * ft / inertia_j;
        const double st = mindlin_shear_stiffness(p.G_eff, p.r_eff, d);
        const double hertz_rate = hertz_normal_stiffness(p.Y_eff, p.r_eff, d) * (-f.v_n);
        ydot[SPRING] = mode == 0 ? -st * f.v_s : mode * p.friction * hertz_rate;  // Eq. 6 as dt -> 0
    }
    void roots(const double* y, double* g) const {
        const PairParameters& p = in.pair;
        const Frame f = frame(y);
        const double d = std::max(f.overlap, 0.0);
        g[MAX_COMPRESSION] = -f.v_n;
        g[SEPARATION] = f.overlap;
        g[NO_TENSION_END] = total_normal_force(f);
        const double limit = p.friction * hertz_normal_force(p.Y_eff, p.r_eff, d);
        g[STICK_TO_SLIP] = mode == 0 ? std::abs(y[SPRING]) - limit : -1.0;
        const double spring_rate = -mindlin_shear_stiffness(p.G_eff, p.r_eff, d) * f.v_s;
        const double limit_rate = p.friction * hertz_normal_stiffness(p.Y_eff, p.r_eff, d) * (-f.v_n);
        g[SLIP_TO_STICK] = mode != 0 ? mode * spring_rate - limit_rate : 1.0;
    }
};

double degrees(double rad) { return rad * 180.0 / std::numbers::pi; }

}  // namespace

ObliqueImpactResult cvode_oblique_impact(const ObliqueImpactInput& in) {
    const PairParameters& p = in.pair;
    if (!(in.normal_speed > 0.0)) throw std::invalid_argument("oblique impact: the normal speed must be positive");
    Model model{in, sphere_inertia(in.mass_i, in.radius_i),
                in.wall ? std::numeric_limits<double>::infinity() : sphere_inertia(in.mass_j, in.radius_j)};

    const double delta_scale = hertz_max_overlap(p.m_eff, p.Y_eff, p.r_eff, in.normal_speed);
    const double t_scale = delta_scale / in.normal_speed;
    const double v_scale = std::hypot(in.normal_speed, in.tangential_speed);
    const double f_scale = hertz_normal_force(p.Y_eff, p.r_eff, delta_scale);
    const double spin_scale = v_scale / in.radius_i;
    const double a = 1e-3 * in.rtol;
    CvodeSolver solver(
        N_STATE, [&model](double, const double* y, double* yd) { model.rhs(y, yd); },
        [&model](double, const double* y, double* g) { model.roots(y, g); }, {-1, -1, -1, +1, -1}, in.rtol,
        {a * delta_scale, a * delta_scale, a * v_scale, a * v_scale, a * spin_scale, a * spin_scale, a * f_scale});

    // First touch: i sits on j (or the wall) along z, moving down with the tangential speed along x.
    const double touch = in.wall ? in.radius_i : in.radius_i + in.radius_j;
    std::vector<double> y{0.0, touch, in.tangential_speed, -in.normal_speed, in.spin_i, in.spin_j, 0.0};
    const Frame f0 = model.frame(y.data());

    // Mode at first touch: the spring outgrows the Coulomb limit from the start when
    // 4 G* |v_s| / (mu Y* v_n) > 1 (both grow as delta^(3/2)).
    const double onset_ratio = p.friction > 0.0 ? 4.0 * p.G_eff * std::abs(f0.v_s) / (p.friction * p.Y_eff * in.normal_speed)
                                                : (f0.v_s != 0.0 ? INFINITY : 0.0);
    model.mode = onset_ratio > 1.0 ? (f0.v_s > 0.0 ? -1 : +1) : 0;

    ObliqueImpactResult r;
    r.starts_sliding = model.mode != 0;
    r.incidence_angle_deg = degrees(std::atan2(in.tangential_speed, in.normal_speed));
    solver.start(0.0, y);
    solver.set_max_step(0.05 * t_scale);
    bool compressed = false;
    for (;;) {
        const CvodeSolver::Step s = solver.step(100.0 * t_scale, y);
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
            r.rebound_spin_i = y[SPIN_I];
            r.rebound_spin_j = y[SPIN_J];
            r.rebound_angle_contact_deg = degrees(std::atan2(f.v_s, f.v_n));
            break;
        }
        int new_mode = model.mode;
        if (model.mode == 0 && s.roots_found[STICK_TO_SLIP]) new_mode = y[SPRING] > 0.0 ? +1 : -1;
        if (model.mode != 0 && s.roots_found[SLIP_TO_STICK]) new_mode = 0;
        if (new_mode != model.mode) {
            if (new_mode == 0) y[SPRING] = model.spring(y.data(), f);  // the spring starts from the limit
            model.mode = new_mode;
            ++r.stick_slip_transitions;
            solver.start(s.t, y);
        }
    }
    r.delta_area_m2 = contact_area(p.r_eff, r.max_overlap_m);
    return r;
}

}  // namespace tribo::verify
