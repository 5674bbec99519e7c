#include "verify/oblique_model.h"

#include "dem/contact/damping.h"
#include "dem/contact/hertz_normal.h"
#include "dem/contact/tangential.h"

#include "verify/normal_impact.h"

#include <algorithm>
#include <cmath>

namespace tribo::verify::oblique {

using namespace tribo::contact;

Frame Model::frame(const double* y) const {
    // The state holds i's displacement from its position at first touch (x, z) = (0, touch), so
    // that the overlap keeps its relative precision: touch - |x| would resolve it only to the
    // round-off of the radius, and vanish for the first steps after touch.
    Frame f{};
    if (in.wall) {
        f.nx = 0.0, f.nz = 1.0;
        f.overlap = -y[Z];
    } else {
        const double touch = in.radius_i + in.radius_j;
        const double zc = touch + y[Z];
        const double d = std::hypot(y[X], zc);
        f.nx = y[X] / d, f.nz = zc / d;
        // touch - d = (touch^2 - d^2) / (touch + d), without the cancellation
        f.overlap = -(y[X] * y[X] + y[Z] * (2.0 * touch + y[Z])) / (touch + d);
    }
    f.tx = f.nz, f.tz = -f.nx;  // t = y x n
    const double d = std::max(f.overlap, 0.0);
    f.lever_i = in.radius_i - 0.5 * d;  // centre to contact point
    f.lever_j = in.wall ? 0.0 : in.radius_j - 0.5 * d;
    f.v_n = y[U] * f.nx + y[W] * f.nz;
    // Contact point of i moves by -w_i l_i t, that of j by +w_j l_j t (spins about y).
    f.v_s = y[U] * f.tx + y[W] * f.tz - (y[SPIN_I] * f.lever_i + y[SPIN_J] * f.lever_j);
    return f;
}

bool Model::shear_dashpot_on() const {
    switch (in.options.shear_dashpot) {
        case ShearDashpot::while_sticking: return mode == 0;
        case ShearDashpot::while_slipping: return mode != 0;
        case ShearDashpot::always: return true;
        case ShearDashpot::never: return false;
    }
    return false;
}

double Model::spring(const double* y, const Frame& f) const {
    const double d = std::max(f.overlap, 0.0);
    return mode == 0 ? y[SPRING] : mode * in.pair.friction * hertz_normal_force(in.pair.Y_eff, in.pair.r_eff, d);  // Eq. 5
}

double Model::tangential_force(const double* y, const Frame& f) const {
    const PairParameters& p = in.pair;
    const double d = std::max(f.overlap, 0.0);
    const double c_t =
        shear_dashpot_on() ? dashpot_coefficient(p.beta, p.m_eff, mindlin_shear_stiffness(p.G_eff, p.r_eff, d)) : 0.0;
    return spring(y, f) - c_t * f.v_s;  // Eq. 9
}

double Model::total_normal_force(const Frame& f) const { return normal_force(in.pair, f.overlap, -f.v_n); }

void Model::rhs(const double* y, double* ydot) const {
    const PairParameters& p = in.pair;
    const Frame f = frame(y);
    const double d = std::max(f.overlap, 0.0);
    const double fn = total_normal_force(f);
    const double ft = tangential_force(y, f);
    ydot[X] = y[U];
    ydot[Z] = y[W];
    ydot[U] = (fn * f.nx + ft * f.tx) / p.m_eff;  // m* dV/dt = F (Eq. 8)
    ydot[W] = (fn * f.nz + ft * f.tz) / p.m_eff;
    ydot[SPIN_I] = -f.lever_i * ft / inertia_i;
    ydot[SPIN_J] = in.wall ? 0.0 : -f.lever_j * ft / inertia_j;
    const double st = mindlin_shear_stiffness(p.G_eff, p.r_eff, d);
    const double hertz_rate = hertz_normal_stiffness(p.Y_eff, p.r_eff, d) * (-f.v_n);
    ydot[SPRING] = mode == 0 ? -st * f.v_s : mode * p.friction * hertz_rate;  // Eq. 6 as dt -> 0; Eq. 5
}

double Model::excess_rate(const double* y, int s) const {
    const PairParameters& p = in.pair;
    const Frame f = frame(y);
    const double d = std::max(f.overlap, 0.0);
    const double spring_rate = -mindlin_shear_stiffness(p.G_eff, p.r_eff, d) * f.v_s;                 // Eq. 6
    const double limit_rate = p.friction * hertz_normal_stiffness(p.Y_eff, p.r_eff, d) * (-f.v_n);   // Eqs. 2, 5
    return s * spring_rate - limit_rate;
}

void Model::roots(const double* y, double* g) const {
    const PairParameters& p = in.pair;
    const Frame f = frame(y);
    const double d = std::max(f.overlap, 0.0);
    g[MAX_COMPRESSION] = -f.v_n;
    g[SEPARATION] = f.overlap;
    g[NO_TENSION_END] = total_normal_force(f);
    const double limit = p.friction * hertz_normal_force(p.Y_eff, p.r_eff, d);  // Eq. 5
    // Constant, nonzero values switch an event off (CVODE then never sees it vanish).
    const bool sticks = mode == 0 && !frictionless();
    g[STICK_TO_SLIP] = sticks ? std::abs(y[SPRING]) - limit - slip_margin : -1.0;  // Eq. 5 reached
    g[SLIP_TO_STICK] = mode != 0 && !frictionless() ? excess_rate(y, mode) : 1.0;
}

}  // namespace tribo::verify::oblique
