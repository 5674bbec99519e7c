#include "separator/free_fall.h"

#include <gsl/gsl_errno.h>
#include <gsl/gsl_odeiv2.h>

#include <algorithm>
#include <cmath>
#include <functional>
#include <limits>
#include <numbers>
#include <stdexcept>

namespace tribo::separator {

namespace {

using Where = Landing::Where;

// Half the gap the particle's centre can use: its surface touches a plate at |x| = gap/2 - d/2.
double centre_limit(const Plates& p, const Particle& q) { return 0.5 * (p.gap_m - q.diameter_m); }

// Time to fall a height h >= 0 from vertical speed vz <= 0 under gravity alone: the positive root
// of g t^2 / 2 - vz t - h = 0, written without cancellation for vz < 0.
double fall_time(double vz, double h) {
    const double g = gravity_m_s2;
    return 2.0 * h / (-vz + std::sqrt(vz * vz + 2.0 * g * h));
}

// The smallest root t in (0, t_max] of A t^2 + B t + C = 0, or +inf (Numerical Recipes' stable
// form of the quadratic formula, 3rd ed., Eq. 5.6.4).
double first_root(double A, double B, double C, double t_max) {
    const double inf = std::numeric_limits<double>::infinity();
    double r1 = inf, r2 = inf;
    if (A == 0.0) {
        if (B != 0.0) r1 = -C / B;
    } else {
        const double disc = B * B - 4.0 * A * C;
        if (disc < 0.0) return inf;
        const double qq = -0.5 * (B + std::copysign(std::sqrt(disc), B));
        r1 = qq / A;
        if (qq != 0.0) r2 = C / qq;
    }
    double best = inf;
    for (const double r : {r1, r2})
        if (r > 0.0 && r <= t_max) best = std::min(best, r);
    return best;
}

void check(const Plates& p, const Particle& q, const Entry& e) {
    if (!(p.gap_m > q.diameter_m) || !(p.length_m > 0.0) || !(p.drop_to_bins_m >= 0.0) || !(q.mass_kg > 0.0) ||
        !(q.diameter_m > 0.0) || !(e.vz_m_s <= 0.0) || !(std::abs(e.x_m) < centre_limit(p, q)))
        throw std::invalid_argument("separator: a particle must enter falling (vz <= 0) between plates wider than it");
}

// First t in [lo, hi] with f(t) <= 0, given f(lo) > 0 >= f(hi) and one sign change: bisection to
// the last representable halving.
double bisect(const std::function<double(double)>& f, double lo, double hi) {
    for (int i = 0; i < 200; ++i) {
        const double mid = 0.5 * (lo + hi);
        if (mid <= lo || mid >= hi) break;
        (f(mid) > 0.0 ? lo : hi) = mid;
    }
    return hi;
}

Landing in_bins(const Plates& p, double x, double z, double t, double vx, double vz) {
    Landing l;
    l.x_m = x, l.z_m = z, l.t_s = t, l.vx_m_s = vx, l.vz_m_s = vz;
    l.bin = bin_of(p.bin_edges_m, x);
    l.where = l.bin >= 0 ? Where::bin : Where::outside_bins;
    return l;
}

Landing on_plate(double x, double z, double t, double vx, double vz) {
    Landing l;
    l.where = x > 0.0 ? Where::positive_plate : Where::negative_plate;
    l.x_m = x, l.z_m = z, l.t_s = t, l.vx_m_s = vx, l.vz_m_s = vz;
    return l;
}

// Stokes: one axis of v(t) = v_t + (v0 - v_t) e^(-t/tau), x(t) = x0 + v_t t + (v0 - v_t) tau (1 - e^(-t/tau)).
struct StokesAxis {
    double x0, v0, vt, tau;
    double x(double t) const { return x0 + vt * t - (v0 - vt) * tau * std::expm1(-t / tau); }
    double v(double t) const { return vt + (v0 - vt) * std::exp(-t / tau); }
};

// First time the falling axis z reaches z_end (z decreases monotonically when v0 <= 0 < -vt).
double stokes_fall_time(const StokesAxis& z, double z_end) {
    double hi = 1e-3;
    while (z.x(hi) > z_end) hi *= 2.0;
    return bisect([&](double t) { return z.x(t) - z_end; }, 0.0, hi);
}

}  // namespace

double field_acceleration(const Plates& p, const Particle& q) { return -q.charge_C * p.voltage_V / (p.gap_m * q.mass_kg); }

int bin_of(const std::vector<double>& edges_m, double x_m) {
    if (edges_m.size() < 2 || x_m < edges_m.front() || x_m > edges_m.back()) return -1;
    const auto it = std::upper_bound(edges_m.begin(), edges_m.end(), x_m);
    return std::min(static_cast<int>(it - edges_m.begin()) - 1, static_cast<int>(edges_m.size()) - 2);
}

Landing land_without_drag(const Plates& p, const Particle& q, const Entry& e) {
    check(p, q, e);
    const double a = field_acceleration(p, q), g = gravity_m_s2, lim = centre_limit(p, q);
    const double t1 = fall_time(e.vz_m_s, p.length_m);
    // x(t) = +-lim: a t^2 / 2 + vx t + (x0 -+ lim) = 0.
    const double t_pos = first_root(0.5 * a, e.vx_m_s, e.x_m - lim, t1);
    const double t_neg = first_root(0.5 * a, e.vx_m_s, e.x_m + lim, t1);
    const double t_hit = std::min(t_pos, t_neg);
    auto z_at = [&](double t) { return e.vz_m_s * t - 0.5 * g * t * t; };
    if (std::isfinite(t_hit))
        return on_plate(t_pos <= t_neg ? lim : -lim, z_at(t_hit), t_hit, e.vx_m_s + a * t_hit, e.vz_m_s - g * t_hit);
    const double x1 = e.x_m + e.vx_m_s * t1 + 0.5 * a * t1 * t1, vx1 = e.vx_m_s + a * t1, vz1 = e.vz_m_s - g * t1;
    const double t2 = fall_time(vz1, p.drop_to_bins_m);
    return in_bins(p, x1 + vx1 * t2, -(p.length_m + p.drop_to_bins_m), t1 + t2, vx1, vz1 - g * t2);
}

Landing land_stokes_closed_form(const Plates& p, const Particle& q, const Entry& e, const Air& air) {
    check(p, q, e);
    const double tau = q.mass_kg / (3.0 * std::numbers::pi * air.viscosity_Pa_s * q.diameter_m);
    const double a = field_acceleration(p, q), lim = centre_limit(p, q);
    const StokesAxis x{e.x_m, e.vx_m_s, tau * a, tau}, z{0.0, e.vz_m_s, -tau * gravity_m_s2, tau};
    const double t1 = stokes_fall_time(z, -p.length_m);
    // x(t) has at most one extremum, where v_x = 0: x is monotone on [0, t_ext] and on [t_ext, t1].
    double t_ext = t1;
    if (x.v0 != x.vt) {
        const double r = -x.vt / (x.v0 - x.vt);  // e^(-t/tau) at v_x = 0
        if (r > 0.0 && r < 1.0) t_ext = std::min(t1, -tau * std::log(r));
    }
    double t_hit = std::numeric_limits<double>::infinity(), x_hit = 0.0;
    for (const double side : {lim, -lim}) {
        auto inside = [&](double t) { return side > 0.0 ? side - x.x(t) : x.x(t) - side; };
        for (const auto& [lo, hi] : {std::pair{0.0, t_ext}, std::pair{t_ext, t1}}) {
            if (hi <= lo || inside(hi) > 0.0 || inside(lo) <= 0.0) continue;
            const double t = bisect(inside, lo, hi);
            if (t < t_hit) t_hit = t, x_hit = side;
            break;
        }
    }
    if (std::isfinite(t_hit)) return on_plate(x_hit, z.x(t_hit), t_hit, x.v(t_hit), z.v(t_hit));
    const StokesAxis x2{x.x(t1), x.v(t1), 0.0, tau}, z2{-p.length_m, z.v(t1), -tau * gravity_m_s2, tau};
    const double t2 = p.drop_to_bins_m > 0.0 ? stokes_fall_time(z2, -(p.length_m + p.drop_to_bins_m)) : 0.0;
    return in_bins(p, x2.x(t2), -(p.length_m + p.drop_to_bins_m), t1 + t2, x2.v(t2), z2.v(t2));
}

namespace {

struct Motion {
    const Plates* plates;
    const Particle* particle;
    const Air* air;
    bool in_field;
};

// dy/dt for y = (x, z, vx, vz): Newton's second law with the field (between the plates), gravity
// and the drag law of the header.
int rhs(double, const double y[], double dydt[], void* params) {
    const auto& m = *static_cast<const Motion*>(params);
    const Particle& q = *m.particle;
    const double speed = std::hypot(y[2], y[3]);
    double drag_per_speed = 0.0;  // |F_drag| / (m |v|) [1/s]
    if (m.air->drag != Drag::none) {
        const double stokes = 3.0 * std::numbers::pi * m.air->viscosity_Pa_s * q.diameter_m / q.mass_kg;
        double f = 1.0;
        if (m.air->drag == Drag::schiller_naumann)
            f += 0.15 * std::pow(m.air->density_kg_m3 * speed * q.diameter_m / m.air->viscosity_Pa_s, 0.687);
        drag_per_speed = stokes * f;
    }
    dydt[0] = y[2];
    dydt[1] = y[3];
    dydt[2] = (m.in_field ? field_acceleration(*m.plates, q) : 0.0) - drag_per_speed * y[2];
    dydt[3] = -gravity_m_s2 - drag_per_speed * y[3];
    return GSL_SUCCESS;
}

struct Integrator {
    Motion motion;
    gsl_odeiv2_system sys;
    gsl_odeiv2_step* step;
    gsl_odeiv2_control* control;
    gsl_odeiv2_evolve* evolve;
    gsl_odeiv2_driver* driver;
    Integrator(const Motion& m, double tol)
        : motion(m), sys{rhs, nullptr, 4, &motion}, step(gsl_odeiv2_step_alloc(gsl_odeiv2_step_rk8pd, 4)),
          control(gsl_odeiv2_control_y_new(tol, tol)), evolve(gsl_odeiv2_evolve_alloc(4)),
          driver(gsl_odeiv2_driver_alloc_y_new(&sys, gsl_odeiv2_step_rk8pd, 1e-6, tol, tol)) {}
    ~Integrator() {
        gsl_odeiv2_driver_free(driver);
        gsl_odeiv2_evolve_free(evolve);
        gsl_odeiv2_control_free(control);
        gsl_odeiv2_step_free(step);
    }
    Integrator(const Integrator&) = delete;
    Integrator& operator=(const Integrator&) = delete;

    // Steps y from t until event(y) <= 0, then bisects the last step for the first such time: t
    // and y at the event on return.
    void until(double& t, double y[4], const std::function<double(const double*)>& event) {
        gsl_odeiv2_evolve_reset(evolve);
        double h = 1e-6;
        for (int n = 0; n < 10000000; ++n) {
            const double t0 = t;
            double y0[4];
            std::copy(y, y + 4, y0);
            if (gsl_odeiv2_evolve_apply(evolve, control, step, &sys, &t, t + 1e3, &h, y) != GSL_SUCCESS)
                throw std::runtime_error("separator: the trajectory's integration failed");
            if (event(y) > 0.0) continue;
            auto state_at = [&](double tt, double out[4]) {
                std::copy(y0, y0 + 4, out);
                double from = t0;
                gsl_odeiv2_driver_reset(driver);
                if (tt > from && gsl_odeiv2_driver_apply(driver, &from, tt, out) != GSL_SUCCESS)
                    throw std::runtime_error("separator: the trajectory's integration failed");
            };
            double tmp[4];
            t = bisect([&](double tt) { state_at(tt, tmp); return event(tmp); }, t0, t);
            state_at(t, y);
            return;
        }
        throw std::runtime_error("separator: the particle did not reach the bins");
    }
};

}  // namespace

Landing land_integrated(const Plates& p, const Particle& q, const Entry& e, const Air& air, double tolerance) {
    check(p, q, e);
    const double lim = centre_limit(p, q);
    double t = 0.0, y[4] = {e.x_m, 0.0, e.vx_m_s, e.vz_m_s};
    {
        Integrator between(Motion{&p, &q, &air, true}, tolerance);
        between.until(t, y, [&](const double* s) { return std::min({s[1] + p.length_m, lim - s[0], s[0] + lim}); });
    }
    if (std::min(lim - y[0], y[0] + lim) <= y[1] + p.length_m) return on_plate(y[0] > 0.0 ? lim : -lim, y[1], t, y[2], y[3]);
    if (p.drop_to_bins_m > 0.0) {
        Integrator below(Motion{&p, &q, &air, false}, tolerance);
        const double z_bins = -(p.length_m + p.drop_to_bins_m);
        below.until(t, y, [&](const double* s) { return s[1] - z_bins; });
    }
    return in_bins(p, y[0], -(p.length_m + p.drop_to_bins_m), t, y[2], y[3]);
}

Landing land(const Plates& p, const Particle& q, const Entry& e, const Air& air) {
    return air.drag == Drag::none ? land_without_drag(p, q, e) : land_integrated(p, q, e, air);
}

}  // namespace tribo::separator
