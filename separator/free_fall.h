#pragma once
// A free-fall electrostatic separator (the use of a tribocharger's product: Trigwell et al., Quinn
// et al., the paper's introduction): two vertical parallel plates at x = +gap/2 (the positive
// electrode, potential +V relative to the other) and x = -gap/2, between which charged particles
// fall; below the plates' lower edge they fall field-free to a row of collection bins across x.
// Uniform field between the plates, E = -(V / gap) x_hat (the fringe field at the plates' ends is
// left out: a declared simplification), gravity -g z_hat; z = 0 at the plates' upper edge, z < 0
// below. A negatively charged particle is pushed towards the positive electrode (+x).
// Newton's second law for a sphere of mass m, charge q and diameter d:
//   m dv/dt = q E + m g_vec + F_drag(v),   dx/dt = v
// with F_drag = 0, Stokes' drag -3 pi mu d v, or Schiller and Naumann's correction of it
// -3 pi mu d v (1 + 0.15 Re^0.687), Re = rho_air |v| d / mu (valid to Re ~ 800; Clift, Grace and
// Weber, Bubbles, Drops and Particles, 1978, Table 5.2), air at rest. SI units.
#include <vector>

namespace tribo::separator {

inline constexpr double gravity_m_s2 = 9.81;  // as the DEM's gravity (dem/engine/engine.h)

struct Plates {
    double voltage_V = 0.0;         // potential of the positive electrode minus the negative one
    double gap_m = 0.0;             // between the plates' faces
    double length_m = 0.0;          // fall length between the plates
    double drop_to_bins_m = 0.0;    // field-free fall from the plates' lower edge to the bins
    std::vector<double> bin_edges_m;  // x of the bin edges at the bins, increasing (bins = edges - 1)
};

enum class Drag { none, stokes, schiller_naumann };

struct Air {
    Drag drag = Drag::none;
    double viscosity_Pa_s = 1.81e-5;  // dry air at 20 C (CRC Handbook)
    double density_kg_m3 = 1.204;     // dry air at 20 C, 101.325 kPa
};

struct Particle {
    double charge_C = 0.0, mass_kg = 0.0, diameter_m = 0.0;
};

// Where and how a particle enters between the plates (at z = 0).
struct Entry {
    double x_m = 0.0;     // across the gap, |x| < gap/2 - d/2
    double vx_m_s = 0.0;
    double vz_m_s = 0.0;  // <= 0: falling
};

struct Landing {
    enum class Where { bin, positive_plate, negative_plate, outside_bins };
    Where where = Where::outside_bins;
    int bin = -1;        // with Where::bin: 0 .. edges - 2
    double x_m = 0.0;    // at the bins, or on the plate where it touched
    double z_m = 0.0;    // -(length + drop) at the bins, or where it touched a plate
    double t_s = 0.0;    // from the entry
    double vx_m_s = 0.0, vz_m_s = 0.0;  // velocity there
};

// The field's acceleration along x, -q V / (gap m) (from E = -(V/gap) x_hat).
double field_acceleration(const Plates& p, const Particle& q);

// Without drag, the closed form: x(t) = x0 + vx t + a t^2 / 2, z(t) = vz t - g t^2 / 2 between the
// plates (a = field_acceleration; a particle whose surface reaches a plate, |x| = gap/2 - d/2,
// stays on it), then straight lines in x below them.
Landing land_without_drag(const Plates& p, const Particle& q, const Entry& e);

// Stokes' drag in closed form: with tau = m / (3 pi mu d) and the terminal velocity v_t = tau a_vec
// (a_vec = the field's and gravity's acceleration), v(t) = v_t + (v0 - v_t) e^(-t/tau) and
// x(t) = x0 + v_t t + (v0 - v_t) tau (1 - e^(-t/tau)) in each stage; the crossing times by
// bracketing and bisection to machine precision.
Landing land_stokes_closed_form(const Plates& p, const Particle& q, const Entry& e, const Air& air);

// Any drag law (Air::drag) by GSL's adaptive Runge-Kutta-Prince-Dormand (8,9) integrator with
// relative and absolute tolerances `tolerance` (m, m/s), the crossings located by bisection of
// the step in which they occur.
Landing land_integrated(const Plates& p, const Particle& q, const Entry& e, const Air& air, double tolerance = 1e-12);

// land_without_drag for Drag::none, else land_integrated.
Landing land(const Plates& p, const Particle& q, const Entry& e, const Air& air);

// The bin whose edges hold x, or -1 outside them.
int bin_of(const std::vector<double>& edges_m, double x_m);

}  // namespace tribo::separator
