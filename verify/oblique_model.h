#pragma once
// The right-hand side, the event functions and the Coulomb mode rules of the CVODE oblique
// impact (oblique_impact.h has the mathematics). Internal to verify/; written from the paper's
// equations with the scalar helpers of dem/contact (hertz_normal.h, damping.h), not from the
// DEM's contact kernels, so that it stays an independent oracle of them: on purpose, the DEM's
// law (dem/contact/law.h) and this right-hand side are two implementations of Eqs. 2, 5-7 and 9,
// and the cross-check between them is what proves the DEM's.
#include "verify/oblique_impact.h"

namespace tribo::verify::oblique {

// X, Z: displacement of i's centre relative to j's from first touch; U, W: relative velocity.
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
    // While sticking, the stick -> slip event watches g = |F_s| - mu F_n^h - slip_margin rising
    // through zero. D = |F_s| - mu F_n^h alone starts at zero with D' = 0, both at first touch
    // (F_s = F_n^h = 0) and on entering stick from slip (the spring starts on the limit, where
    // R_s = 0): an event on D would fire on the spring's round-off (at first touch the spring lies
    // far below its absolute tolerance) or sit on a double root. slip_margin lies far above the
    // error with which CVODE resolves the spring and far below any force that matters. Whether
    // the contact then slips is decided by the rate condition R_s > 0 (next_mode() in
    // oblique_impact.cpp), every time the event fires.
    double slip_margin = 0.0;     // [N]

    // Without friction there is no Coulomb limit to reach or leave: the contact slides
    // throughout with F_s = 0 and the two stick/slip events are switched off.
    bool frictionless() const { return in.pair.friction == 0.0; }

    Frame frame(const double* y) const;
    bool shear_dashpot_on() const;
    // Shear spring force: the state while sticking, the Coulomb limit (Eq. 5) while slipping.
    double spring(const double* y, const Frame& f) const;
    double tangential_force(const double* y, const Frame& f) const;  // spring + Eq. 9
    double total_normal_force(const Frame& f) const;                 // Eqs. 2, 7
    void rhs(const double* y, double* ydot) const;
    void roots(const double* y, double* g) const;

    // Excess rate of the Coulomb condition for slip direction s (F_s = s mu F_n^h):
    //     R_s = s dF_s/dt|stick - mu dF_n^h/dt = -s S_t v_s - mu S_n (-v_n)    [N/s]
    // R_s > 0: a sticking spring at the limit would outgrow it (slip s is consistent);
    // R_s <= 0: it stays within it (stick is consistent). Eqs. 2, 5, 6.
    double excess_rate(const double* y, int s) const;
};

}  // namespace tribo::verify::oblique
