#pragma once
// Weighted nonlinear least squares for calibrating inputs against targets, with GSL's
// gsl_multifit_nlinear (trust region, Levenberg-Marquardt steps with More's scaling, SVD solver so
// that a rank-deficient Jacobian does not fail; GSL manual, "Nonlinear Least-Squares Fitting").
//
// The cost is  chi^2 = sum_i ((m_i(x) - t_i) / s_i)^2,  s_i^2 = sigma_target,i^2 + sigma_model,i^2,
// so that the noise of a DEM output enters its weight. sigma_model is held fixed while GSL solves
// (a weight that moves with x would make the cost inconsistent) and refreshed at the solution,
// with another solve if it changed by more than 1% (iteratively reweighted least squares).
//
// Bounds: the solver works in z in R^k with  u = 1 / (1 + exp(-z))  (logistic) and  x = from_unit(u)
// (numerics/input_range.h), so every trial point lies strictly inside the declared range, linear
// or log. The Jacobian is by finite differences in u (a step `fd_step` of the unit range, forward
// or central, backward where forward would leave the range), times du/dz = u (1 - u).
//
// Uncertainty (the Gauss-Newton approximation): C_u = (J_u^T J_u)^-1 of the weighted residuals in
// unit coordinates at the solution; C_x = D C_u D with D = dx/du (delta method); correlation from
// C_u. Eigenvalues of J_u^T J_u below rcond * the largest are floored there: their eigenvectors are
// reported as unidentified directions, and the covariance is then huge along them (a pair
// identified only as a combination shows a correlation near +-1, with the sign of the trade-off).
// 95% CI: u +- q sigma_u mapped back to x and clipped to the range (symmetric for a linear input,
// a factor for a log one), q = the normal 0.975 quantile, 1.959964 (the weights are absolute
// uncertainties). With scale_covariance, C is multiplied by chi^2/dof when that exceeds 1 (the
// Birge ratio squared) and q is Student's t_{0.975, dof}.
//
// Leave-one-group-out: per group of targets (e.g. one case's), the fit again without that group,
// from the full fit's solution; reported: the refit values, their shift from the full fit (also in
// units of the full fit's standard errors) and the residuals the refit predicts for the left-out
// group. A group whose removal leaves fewer targets than inputs is reported as not refitted.
//
// Response surface: a quadratic in the unit coordinates fitted (least squares, gsl_multifit_linear)
// to the model's outputs on a Sobol' design, then the least squares above run on that surface
// (cheap), with the surface's residual RMS as the model's standard error; the true model is then
// evaluated once at the surface's optimum as a check (Box & Wilson 1951; Myers, Montgomery &
// Anderson-Cook, Response Surface Methodology).
//
// Both methods remember their own evaluations (no point is computed twice within one call); for a
// study that must survive an interruption, pass a model wrapped by cached(model, file_cache)
// (numerics/evaluation_cache.h): the surface's design is deterministic, and a rerun of either
// method retraces the same points, so it finds them in the file.
#include "numerics/evaluation_cache.h"
#include "numerics/input_range.h"

#include <string>
#include <vector>

namespace tribo::numerics {

struct Target {
    std::string group;  // targets of one group are left out together (e.g. one case's)
    std::string name;
    double value = 0.0;
    double sigma = 0.0;  // standard uncertainty (e.g. a 95% CI half-width / 1.96); >= 0
};

struct FitProblem {
    std::vector<InputRange> inputs;  // the fitted inputs, bounded by their ranges
    std::vector<double> start;       // in the inputs' units; empty: the middle of each range (u = 0.5)
    std::vector<Target> targets;
    Model model;  // outputs in the targets' order, one per target
};

struct FitOptions {
    int max_iterations = 100;
    double xtol = 1e-10, gtol = 1e-10, ftol = 0.0;  // gsl_multifit_nlinear_test's
    // Also stop after two consecutive steps below this in unit coordinates (largest component);
    // 0: off. For a model that is rough below some scale (a DEM) GSL's relative xtol either stops
    // at the first short trust-region step or lets the solver crawl through that roughness.
    double step_tol_u = 0.0;
    // Finite-difference step in unit coordinates: 1e-6 suits a smooth model in double precision
    // (about sqrt(epsilon)); for a noisy model choose a step whose output change is well above the noise.
    double fd_step = 1e-6;
    bool central_differences = false;  // forward: k evaluations per Jacobian; central: 2k
    int reweight_passes = 3;           // solves at most, refreshing sigma_model between them
    bool scale_covariance = false;     // see above
    bool leave_one_group_out = true;
    double rcond = 1e-10;  // identifiability threshold on the eigenvalues of J_u^T J_u
};

struct TargetResidual {
    std::string group, name;
    double target = 0.0, model = 0.0;
    double sigma = 0.0;     // sqrt(sigma_target^2 + sigma_model^2)
    double raw = 0.0;       // model - target
    double weighted = 0.0;  // raw / sigma
};

struct LeaveOneOut {
    std::string group;
    bool refitted = false;
    std::vector<double> values;
    std::vector<double> shift;           // values - the full fit's
    std::vector<double> shift_in_sigma;  // shift / the full fit's std_errors
    std::vector<TargetResidual> predicted;  // the left-out targets at the refit values
    double predicted_chi2 = 0.0;
};

struct FitResult {
    std::vector<std::string> names;
    std::vector<double> values;      // in the inputs' units
    std::vector<double> std_errors;  // delta method, inputs' units
    std::vector<double> ci95_low, ci95_high;
    std::vector<bool> at_bound;  // within 1e-6 of an end of the range (unit coordinates)
    std::vector<std::vector<double>> covariance;   // inputs' units
    std::vector<std::vector<double>> correlation;
    std::vector<double> eigenvalues;                // of J_u^T J_u, ascending
    std::vector<std::vector<double>> unidentified;  // unit-coordinate directions with eigenvalue < rcond * max
    std::vector<TargetResidual> residuals;
    double chi2 = 0.0;
    int dof = 0;            // targets - inputs
    double quantile = 0.0;  // q of the CIs
    int iterations = 0;     // summed over the reweighting passes
    int passes = 0;
    int model_calls = 0;    // distinct model evaluations, leave-one-out included
    bool converged = false;
    std::string stop;       // why the solver stopped
    std::vector<LeaveOneOut> leave_one_out;
};

// Throws std::invalid_argument for an ill-posed problem (no inputs, fewer targets than inputs, a
// start outside the range, a target with sigma < 0, s_i = 0) and std::runtime_error when the model
// returns the wrong count of outputs or a non-finite one.
FitResult fit_least_squares(const FitProblem& problem, const FitOptions& options = {});

// A quadratic in v = u - 1/2 per output: c_0 + sum_i b_i v_i + sum_{i<=j} c_ij v_i v_j.
struct QuadraticSurface {
    int k = 0;
    std::vector<std::vector<double>> coefficients;  // [output][term], terms in the order above
    std::vector<double> rms_residual;  // sqrt(SSR / (n - terms)); 0 when n = terms
    std::vector<double> r_squared;
    // Leave-one-out prediction error (PRESS, Allen 1974): sqrt(mean (e_j / (1 - h_jj))^2), h the hat
    // matrix; what the surface predicts at a point it was not fitted to, unlike rms_residual.
    // Infinite when a point alone fixes a term (h_jj = 1, e.g. n = terms).
    std::vector<double> loo_rms;
    std::vector<double> evaluate(const std::vector<double>& u) const;
};
int quadratic_terms(int k);
// Least squares through points u (unit cube) with outputs[j] the outputs at u[j]; needs at least
// quadratic_terms(k) points (std::invalid_argument otherwise).
QuadraticSurface fit_quadratic_surface(const std::vector<std::vector<double>>& u,
                                       const std::vector<std::vector<double>>& outputs);

struct SurfaceOptions {
    int points = 0;  // design points; 0: 3 quadratic_terms(k)
    int skip = 0;    // Sobol' points skipped
    bool centre = true;  // the centre of the cube in the design (GSL's sequence starts there; added if skipped)
};

struct SurfaceFit {
    std::vector<std::vector<double>> design;  // unit coordinates, as evaluated
    QuadraticSurface surface;
    FitResult fit;                        // on the surface
    std::vector<TargetResidual> check;    // the true model at fit.values
    int model_calls = 0;                  // evaluations of the true model
};
SurfaceFit fit_via_surface(const FitProblem& problem, const SurfaceOptions& surface = {}, const FitOptions& options = {});

}  // namespace tribo::numerics
