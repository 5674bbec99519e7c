#pragma once
// A response surface with its uncertainty for one outcome of a design study: Kriging (Gaussian
// process regression) fitted by OpenTURNS's KrigingAlgorithm.
//
// Model (Santner, Williams & Notz, The Design and Analysis of Computer Experiments, 2003, Ch. 3;
// Rasmussen & Williams, Gaussian Processes for Machine Learning, 2006, Eqs. 2.25-2.26):
//   y_i = m(x_i) + Z(x_i) + e_i,  m(x) = beta^T f(x) (constant or linear trend, estimated by
//   generalised least squares), Z a zero-mean Gaussian process with covariance
//   sigma^2 r(x - x'), e_i ~ N(0, tau_i^2) independent (tau_i^2 = the caller's noise variance,
//   e.g. the replicate variance over the replicate count; zero: interpolation).
//   Matern 5/2: r(h) = (1 + sqrt5 d + 5 d^2 / 3) exp(-sqrt5 d), d = |h / l| (anisotropic, one
//   length l_k per coordinate); squared exponential: r(h) = exp(-d^2 / 2).
//   predict(x) gives the conditional mean of m + Z at x and the variance of that mean (the
//   universal Kriging variance, trend uncertainty included; the observation noise e is not in it).
//
// Why Kriging: a design study has 20-100 expensive, noisy DEM points in 2-8 variables; Kriging
// interpolates where the data are exact, smooths by exactly the declared replicate noise where
// they are not, and gives the prediction variance that the confirmation runs and the expected
// improvement (numerics/surface/constrained_optimum.h) need, which a polynomial response surface
// (numerics/least_squares.h) does not. Why Matern 5/2: the outcomes (charge, contact areas, clog
// fraction) are smooth but not analytic in the geometry; the squared exponential assumes
// infinitely differentiable outcomes and gives over-confident variances and ill-conditioned
// matrices on dense designs (Stein, Interpolation of Spatial Data, 1999, Sec. 1.7; Rasmussen &
// Williams Sec. 4.2); Matern 5/2 assumes twice-differentiable ones.
//
// Hyperparameters (l_k, sigma) by maximum likelihood: OpenTURNS's TNC from `starts` points of a
// Sobol' design (numerics/sobol_design.h, skipping `seed` points) in log l over the declared
// bounds, the best kept (MultiStart). Without noise sigma is the analytic ML estimate given the
// lengths; with noise it is optimised with them. Everything is deterministic: the same inputs and
// options give bit-identical surfaces. The outcome is standardised internally (mean 0, standard
// deviation 1; noise divided by the variance) so that the bounds on sigma and the conditioning do
// not depend on the outcome's unit; everything returned is in the caller's units. X must be in the
// unit cube (the caller scales its design variables): the length bounds are fractions of it.
//
// Leave-one-out in closed form (Dubrule, Math. Geol. 15 (1983) 687-699): with K the covariance
// matrix of the observations (noise included), F the trend matrix and
//   Q = K^-1 - K^-1 F (F^T K^-1 F)^-1 F^T K^-1,
// the universal Kriging prediction of y_i from the other points with the same hyperparameters
// has the residual y_i - yhat_-i = (Q y)_i / Q_ii and the error variance 1 / Q_ii; the variance of
// the mean prediction at x_i is 1 / Q_ii - tau_i^2. Exact (no approximation), and the same as
// refitting without the point with the hyperparameters held (tests/physics/test_surface.cpp
// checks that against refits); it costs one n x n factorisation instead of n.
//
// A constant outcome (all y equal, e.g. a clog fraction that is 0 everywhere) gives the constant
// surface with zero variance. Not thread-safe across concurrent calls on one surface (OpenTURNS
// objects share their state); separate surfaces may be used from separate threads.
#include <Eigen/Core>

#include <memory>
#include <vector>

namespace tribo::numerics {

enum class KrigingTrend { constant, linear };
enum class KrigingKernel { matern52, squared_exponential };

struct KrigingHyperparameters {
    std::vector<double> lengths;  // correlation length per coordinate, in unit-cube coordinates
    double amplitude = 0.0;       // sigma, the process standard deviation, in the outcome's unit
};

struct KrigingOptions {
    KrigingTrend trend = KrigingTrend::constant;
    KrigingKernel kernel = KrigingKernel::matern52;
    int starts = 8;     // maximum-likelihood starts (Sobol' points in log l)
    int seed = 0;       // Sobol' points skipped before the starts: another seed, other starts
    double min_length = 0.01, max_length = 10.0;  // bounds on l_k (unit cube)
    // Standardised-outcome bounds on sigma when it is optimised (with noise): the data's
    // standard deviation is 1 there, so the process amplitude lies well inside.
    double min_amplitude = 1e-2, max_amplitude = 1e2;
    // Set: no likelihood optimisation, these hyperparameters are used as they are (in the
    // caller's units); the trend is still estimated by generalised least squares.
    std::shared_ptr<const KrigingHyperparameters> fixed;
};

struct KrigingPrediction {
    double mean = 0.0;
    double variance = 0.0;  // of the mean prediction (noise excluded), outcome's unit squared
};

struct KrigingLeaveOneOut {
    std::vector<double> mean;      // per point: the prediction without it
    std::vector<double> variance;  // per point: the variance of that mean prediction
    std::vector<double> residual;  // y_i - mean_i
    double rmse = 0.0;             // sqrt(mean of residual^2)
};

class KrigingSurface {
public:
    // X: n x d, every coordinate in [0, 1]; y: n values; noise_variance: n values >= 0 or empty
    // (none). Throws std::invalid_argument for mismatched sizes, n < 3, a point outside the unit
    // cube, a non-finite value or a negative variance.
    static KrigingSurface fit(const Eigen::MatrixXd& X, const Eigen::VectorXd& y,
                              const Eigen::VectorXd& noise_variance = Eigen::VectorXd(),
                              const KrigingOptions& options = {});

    KrigingPrediction predict(const Eigen::VectorXd& x) const;
    KrigingLeaveOneOut leave_one_out() const;

    const KrigingHyperparameters& hyperparameters() const;
    // In the outcome's unit: the constant term, then (linear trend) one per coordinate.
    std::vector<double> trend_coefficients() const;
    int dimension() const;
    int size() const;

    ~KrigingSurface();
    KrigingSurface(KrigingSurface&&) noexcept;
    KrigingSurface& operator=(KrigingSurface&&) noexcept;

private:
    struct Impl;
    explicit KrigingSurface(std::unique_ptr<Impl> impl);
    std::unique_ptr<Impl> impl_;
};

}  // namespace tribo::numerics
