#pragma once
// Convergence of the DEM stepper towards CVODE over successive halvings of dt, and the largest
// dt that keeps the DEM's contact-area change within a tolerance for every phase of the impact
// relative to the step grid.
#include "verify/oblique_impact.h"
#include "verify/verlet_collision.h"

#include <string>
#include <vector>

namespace tribo::verify {

// Reference (CVODE) outputs of one collision, in the quantities the stepper also reports.
struct CollisionReference {
    double max_overlap_m, contact_time_s, normal_restitution, tangential_restitution, rebound_spin_i, delta_area_m2;
    double rebound_spin_j, rebound_angle_contact_deg;
};
CollisionReference cvode_reference(const StepperCollisionInput& collision);

// The same collision as an input of the CVODE oblique model (rtol 1e-12).
ObliqueImpactInput oblique_input(const StepperCollisionInput& collision);

struct ConvergenceLevel {
    double dt_s;
    double steps_per_contact;
    // relative errors against CVODE
    double err_max_overlap, err_contact_time, err_restitution, err_delta_area_sum, err_delta_area_interp;
    double err_tangential_restitution, err_rebound_spin;  // NaN for a normal impact
};

struct ConvergenceStudy {
    CollisionReference reference;
    std::vector<ConvergenceLevel> levels;
    // Observed orders: least-squares slope of log(error) against log(dt) over the finest levels (GSL fit).
    double order_max_overlap, order_contact_time, order_restitution, order_delta_area_sum;
    double order_tangential_restitution, order_rebound_spin;
};

// levels: number of dt values, dt0, dt0/2, ...; fit_levels: how many of the finest enter the fit.
ConvergenceStudy convergence_study(const StepperCollisionInput& collision, double dt0, int levels, int fit_levels = 3);

// Worst relative error of the summed dA over `phases` phases (m + 0.5)/phases of first touch.
double worst_delta_area_error(const StepperCollisionInput& collision, double reference_delta_area, int phases);

struct SafeTimeStep {
    double dt_s;           // largest dt found with worst error <= tolerance
    double worst_error;    // at that dt
    double contact_time_s;
};
// Halves from contact_time/4 until the worst-phase error is within tolerance, then bisects
// (geometrically) between the last failing and the first passing dt.
SafeTimeStep largest_safe_dt(const StepperCollisionInput& collision, double tolerance = 0.01, int phases = 24,
                             int bisections = 12);

// Observed order from a least-squares fit of log(err) on log(dt) (GSL gsl_fit_linear).
double fitted_order(const std::vector<double>& dt, const std::vector<double>& err);

// Rayleigh time of a sphere, T_R = pi r sqrt(rho / G) / (0.1631 nu + 0.8766) [s].
double rayleigh_time(double radius_m, double density_kg_m3, double shear_modulus_Pa, double poisson_ratio);

}  // namespace tribo::verify
