// The design-study numerics (numerics/surface/): the Kriging surface against analytic functions,
// its variance and leave-one-out closed form against refits, the constrained optimum against
// analytic optima, the Pareto front against hand counts and brute force, the expected
// improvement against its closed form and quadrature, and determinism.
#define BOOST_TEST_MODULE surface
#include <boost/test/unit_test.hpp>

#include "numerics/sobol_design.h"
#include "numerics/surface/constrained_optimum.h"
#include "numerics/surface/expected_improvement.h"
#include "numerics/surface/kriging_surface.h"
#include "numerics/surface/pareto.h"

#include <algorithm>
#include <cmath>
#include <cstring>
#include <functional>
#include <memory>
#include <numbers>
#include <random>
#include <set>

using namespace tribo::numerics;

namespace {

Eigen::MatrixXd sobol_points(int d, int n, int skip) {
    const auto p = sobol_design(d, n, skip);
    Eigen::MatrixXd X(n, d);
    for (int i = 0; i < n; ++i)
        for (int k = 0; k < d; ++k) X(i, k) = p[i][k];
    return X;
}

Eigen::VectorXd values(const Eigen::MatrixXd& X, const std::function<double(const Eigen::VectorXd&)>& f) {
    Eigen::VectorXd y(X.rows());
    for (Eigen::Index i = 0; i < X.rows(); ++i) y(i) = f(X.row(i).transpose());
    return y;
}

// Smooth test functions of the unit cube with features on the scale of the cube (about one
// oscillation or bump across it), like a DEM outcome over the design range.
double smooth_2d(const Eigen::VectorXd& x) { return std::sin(3.0 * x(0)) + std::cos(2.0 * x(1)) + 0.5 * x(0) * x(1); }
double smooth_4d(const Eigen::VectorXd& x) {
    return std::exp(-(x(0) - 0.3) * (x(0) - 0.3) - 2.0 * (x(1) - 0.6) * (x(1) - 0.6)) + 0.5 * std::sin(2.0 * x(2)) +
           0.3 * x(3) * x(3);
}

// The function's standard deviation over the cube (4096 Sobol' points): the scale its errors are judged on.
double spread(int d, const std::function<double(const Eigen::VectorXd&)>& f) {
    const Eigen::VectorXd y = values(sobol_points(d, 4096, 7777), f);
    return std::sqrt((y.array() - y.mean()).square().mean());
}

double fresh_rmse(const KrigingSurface& s, int d, const std::function<double(const Eigen::VectorXd&)>& f) {
    const Eigen::MatrixXd X = sobol_points(d, 500, 5000);  // disjoint from the training points
    double sum2 = 0.0;
    for (Eigen::Index i = 0; i < X.rows(); ++i) {
        const Eigen::VectorXd x = X.row(i).transpose();
        const double e = s.predict(x).mean - f(x);
        sum2 += e * e;
    }
    return std::sqrt(sum2 / static_cast<double>(X.rows()));
}

// Deterministic Gaussian noise (libstdc++'s normal_distribution with a fixed engine).
Eigen::VectorXd noisy(const Eigen::VectorXd& y, double sd, unsigned seed) {
    std::mt19937_64 rng(seed);
    std::normal_distribution<double> normal(0.0, sd);
    Eigen::VectorXd out = y;
    for (Eigen::Index i = 0; i < y.size(); ++i) out(i) += normal(rng);
    return out;
}

Eigen::MatrixXd without_row(const Eigen::MatrixXd& X, Eigen::Index i) {
    Eigen::MatrixXd out(X.rows() - 1, X.cols());
    out << X.topRows(i), X.bottomRows(X.rows() - i - 1);
    return out;
}
Eigen::VectorXd without_entry(const Eigen::VectorXd& y, Eigen::Index i) {
    Eigen::VectorXd out(y.size() - 1);
    out << y.head(i), y.tail(y.size() - i - 1);
    return out;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(kriging)

// A surface is useful to a design study when its error stays below the replicate scatter of
// the DEM outcome it stands for (a few percent of the outcome's spread over the design range
// for charge and contact areas): 5% of the spread, both the leave-one-out RMSE and the RMSE at
// 500 fresh points. Both kernels on 30 (2-D) and 60 (4-D) space-filling points of these smooth
// functions reach 0.7-2.5%; a broken fit (lengths at a bound, a wrong trend, the outcome's
// scaling undone wrongly) is off by tens of percent.
BOOST_AUTO_TEST_CASE(reproduces_smooth_functions) {
    struct Case {
        int d, n;
        double (*f)(const Eigen::VectorXd&);
    };
    for (const KrigingKernel kernel : {KrigingKernel::matern52, KrigingKernel::squared_exponential})
        for (const Case c : {Case{2, 30, smooth_2d}, Case{4, 60, smooth_4d}}) {
            const Eigen::MatrixXd X = sobol_points(c.d, c.n, 1);
            KrigingOptions o;
            o.kernel = kernel;
            const KrigingSurface s = KrigingSurface::fit(X, values(X, c.f), {}, o);
            const double scale = spread(c.d, c.f);
            const KrigingLeaveOneOut loo = s.leave_one_out();
            const double fresh = fresh_rmse(s, c.d, c.f);
            BOOST_TEST_MESSAGE((kernel == KrigingKernel::matern52 ? "Matern 5/2, " : "squared exponential, ")
                               << c.d << "-D, " << c.n << " points: spread " << scale << ", LOO RMSE " << loo.rmse
                               << " (" << 100.0 * loo.rmse / scale << "%), fresh-point RMSE " << fresh << " ("
                               << 100.0 * fresh / scale << "%)");
            BOOST_TEST(loo.rmse < 0.05 * scale);
            BOOST_TEST(fresh < 0.05 * scale);
        }
}

// The same with a linear trend: the GP then models only what the plane leaves.
BOOST_AUTO_TEST_CASE(linear_trend_reproduces_smooth_function) {
    const Eigen::MatrixXd X = sobol_points(2, 30, 1);
    KrigingOptions o;
    o.trend = KrigingTrend::linear;
    const KrigingSurface s = KrigingSurface::fit(X, values(X, smooth_2d), {}, o);
    BOOST_TEST(s.trend_coefficients().size() == 3u);
    BOOST_TEST(s.leave_one_out().rmse < 0.05 * spread(2, smooth_2d));  // the tolerance of the case above
    BOOST_TEST(fresh_rmse(s, 2, smooth_2d) < 0.05 * spread(2, smooth_2d));
}

// Without noise the surface interpolates: at a data point the mean is the datum and its
// variance vanishes (to the rounding of a Cholesky solve, 1e-10 of sigma^2); between data the
// variance grows with the distance from the nearest point, here up to the midpoint of a gap.
BOOST_AUTO_TEST_CASE(variance_vanishes_at_data_and_grows_away) {
    Eigen::MatrixXd X(5, 1);
    X << 0.0, 0.25, 0.5, 0.75, 1.0;
    const Eigen::VectorXd y = (4.0 * X.col(0).array()).sin();
    const KrigingSurface s = KrigingSurface::fit(X, y);
    const double sigma2 = s.hyperparameters().amplitude * s.hyperparameters().amplitude;
    for (int i = 0; i < 5; ++i) {
        const KrigingPrediction p = s.predict(X.row(i).transpose());
        BOOST_TEST(std::abs(p.mean - y(i)) < 1e-10 * sigma2 + 1e-12);
        BOOST_TEST(p.variance < 1e-10 * sigma2);
    }
    double previous = 0.0;
    for (double x = 0.5; x <= 0.625 + 1e-12; x += 0.025) {
        const double v = s.predict(Eigen::VectorXd::Constant(1, x)).variance;
        if (x > 0.5) BOOST_TEST(v > previous);
        previous = v;
    }
    BOOST_TEST(previous > 1e-4 * sigma2);  // the gap's midpoint is genuinely uncertain
}

// With noise the surface smooths: it does not pass through the noisy data (an interpolator's
// residuals would be 0; these are a fraction of the noise sd 0.1), it is closer to the true
// function than the data are, and the variance of its mean at a data point is below that
// point's noise variance (the one observation alone would leave at most tau^2).
BOOST_AUTO_TEST_CASE(noise_smooths_instead_of_interpolating) {
    const Eigen::MatrixXd X = sobol_points(2, 40, 1);
    const Eigen::VectorXd truth = values(X, smooth_2d);
    const double sd = 0.1;
    const Eigen::VectorXd y = noisy(truth, sd, 29);
    const Eigen::VectorXd tau2 = Eigen::VectorXd::Constant(40, sd * sd);
    const KrigingSurface s = KrigingSurface::fit(X, y, tau2);
    double to_data = 0.0, to_truth = 0.0, data_to_truth = 0.0;
    for (int i = 0; i < 40; ++i) {
        const KrigingPrediction p = s.predict(X.row(i).transpose());
        to_data += (p.mean - y(i)) * (p.mean - y(i));
        to_truth += (p.mean - truth(i)) * (p.mean - truth(i));
        data_to_truth += (y(i) - truth(i)) * (y(i) - truth(i));
        BOOST_TEST(p.variance > 0.0);
        BOOST_TEST(p.variance < tau2(i));
    }
    BOOST_TEST_MESSAGE("noisy fit: RMS to data " << std::sqrt(to_data / 40) << ", to truth " << std::sqrt(to_truth / 40)
                                                 << ", data to truth " << std::sqrt(data_to_truth / 40));
    BOOST_TEST(std::sqrt(to_data / 40) > 0.3 * sd);
    BOOST_TEST(to_truth < data_to_truth);
}

// A noisy fit is the model its hyperparameters describe: refitting the same data with those
// hyperparameters held gives the same predictions (to 1e-9 of the spread: the two solves differ
// only by rounding). It fails if the amplitude is estimated as if the noise were a fraction of
// sigma^2 (OpenTURNS 1.20's choice when the noise is set after construction).
BOOST_AUTO_TEST_CASE(noisy_fit_is_consistent_with_its_hyperparameters) {
    const Eigen::MatrixXd X = sobol_points(2, 40, 1);
    const Eigen::VectorXd y = noisy(values(X, smooth_2d), 0.1, 29);
    const Eigen::VectorXd tau2 = Eigen::VectorXd::Constant(40, 0.01);
    const KrigingSurface s = KrigingSurface::fit(X, y, tau2);
    KrigingOptions held;
    held.fixed = std::make_shared<KrigingHyperparameters>(s.hyperparameters());
    const KrigingSurface r = KrigingSurface::fit(X, y, tau2, held);
    const Eigen::MatrixXd Z = sobol_points(2, 50, 3000);
    const double tol = 1e-9 * spread(2, smooth_2d);
    for (int i = 0; i < 50; ++i) {
        const Eigen::VectorXd x = Z.row(i).transpose();
        BOOST_TEST(std::abs(s.predict(x).mean - r.predict(x).mean) < tol);
        BOOST_TEST(std::abs(s.predict(x).variance - r.predict(x).variance) < tol * tol + 1e-12 * s.predict(x).variance);
    }
}

// A constant outcome (a clog fraction that is 0 at every design) is the constant surface.
BOOST_AUTO_TEST_CASE(constant_outcome) {
    const Eigen::MatrixXd X = sobol_points(3, 10, 1);
    const KrigingSurface s = KrigingSurface::fit(X, Eigen::VectorXd::Constant(10, 0.25));
    const KrigingPrediction p = s.predict(Eigen::VectorXd::Constant(3, 0.4));
    BOOST_TEST(p.mean == 0.25);
    BOOST_TEST(p.variance == 0.0);
    BOOST_TEST(s.leave_one_out().rmse == 0.0);
}

BOOST_AUTO_TEST_CASE(bad_inputs_refused) {
    const Eigen::MatrixXd X = sobol_points(2, 10, 1);
    const Eigen::VectorXd y = values(X, smooth_2d);
    BOOST_CHECK_THROW(KrigingSurface::fit(X, y.head(9)), std::invalid_argument);
    Eigen::MatrixXd outside = X;
    outside(3, 1) = 1.5;
    BOOST_CHECK_THROW(KrigingSurface::fit(outside, y), std::invalid_argument);
    BOOST_CHECK_THROW(KrigingSurface::fit(X, y, Eigen::VectorXd::Constant(10, -1.0)), std::invalid_argument);
    const KrigingSurface s = KrigingSurface::fit(X, y);
    BOOST_CHECK_THROW(s.predict(Eigen::VectorXd::Zero(3)), std::invalid_argument);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(leave_one_out)

// Dubrule's closed form against its definition: refit without point i with the hyperparameters
// held, predict at x_i. Both are the same algebra by different routes (an n x n solve against
// n solves of n-1); they agree to 1e-7 of the spread in the mean and 1e-6 relative in the
// variance (the covariance matrices have condition numbers up to ~1e8 here), with and without noise.
BOOST_AUTO_TEST_CASE(closed_form_equals_refits) {
    const Eigen::MatrixXd X = sobol_points(2, 25, 1);
    const Eigen::VectorXd clean = values(X, smooth_2d);
    const double scale = spread(2, smooth_2d);
    for (const bool with_noise : {false, true}) {
        const Eigen::VectorXd y = with_noise ? noisy(clean, 0.05, 7) : clean;
        const Eigen::VectorXd tau2 = with_noise ? Eigen::VectorXd::Constant(25, 0.0025) : Eigen::VectorXd();
        const KrigingSurface s = KrigingSurface::fit(X, y, tau2);
        const KrigingLeaveOneOut loo = s.leave_one_out();
        KrigingOptions held;
        held.fixed = std::make_shared<KrigingHyperparameters>(s.hyperparameters());
        double max_dmean = 0.0, max_dvar = 0.0;
        for (Eigen::Index i = 0; i < X.rows(); ++i) {
            const KrigingSurface r = KrigingSurface::fit(without_row(X, i), without_entry(y, i),
                                                         with_noise ? without_entry(tau2, i) : Eigen::VectorXd(), held);
            const KrigingPrediction p = r.predict(X.row(i).transpose());
            max_dmean = std::max(max_dmean, std::abs(p.mean - loo.mean[i]));
            max_dvar = std::max(max_dvar, std::abs(p.variance - loo.variance[i]) / p.variance);
            BOOST_TEST(std::abs(loo.residual[i] - (y(i) - loo.mean[i])) < 1e-12 * scale);
        }
        BOOST_TEST_MESSAGE((with_noise ? "noisy" : "exact") << ": max |mean difference| " << max_dmean
                                                          << ", max relative variance difference " << max_dvar);
        BOOST_TEST(max_dmean < 1e-7 * scale);
        BOOST_TEST(max_dvar < 1e-6);
    }
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(determinism)

// Same inputs, same outputs bit for bit: the likelihood search has fixed starts and no random
// state, so a design study's surfaces, and the optimum found on them, are reproducible.
BOOST_AUTO_TEST_CASE(fits_and_optima_are_bit_identical) {
    const Eigen::MatrixXd X = sobol_points(3, 30, 1);
    const Eigen::VectorXd y = values(X, [](const Eigen::VectorXd& x) { return smooth_4d((Eigen::VectorXd(4) << x, 0.5).finished()); });
    const Eigen::VectorXd tau2 = Eigen::VectorXd::Constant(30, 1e-4);
    const KrigingSurface a = KrigingSurface::fit(X, y, tau2), b = KrigingSurface::fit(X, y, tau2);
    BOOST_TEST(a.hyperparameters().lengths == b.hyperparameters().lengths);
    BOOST_TEST(a.hyperparameters().amplitude == b.hyperparameters().amplitude);
    const Eigen::MatrixXd Z = sobol_points(3, 40, 2000);
    for (int i = 0; i < 40; ++i) {
        const KrigingPrediction p = a.predict(Z.row(i).transpose()), q = b.predict(Z.row(i).transpose());
        BOOST_TEST(std::memcmp(&p.mean, &q.mean, sizeof(double)) == 0);
        BOOST_TEST(std::memcmp(&p.variance, &q.variance, sizeof(double)) == 0);
    }
    const auto la = a.leave_one_out(), lb = b.leave_one_out();
    BOOST_TEST(la.mean == lb.mean);
    BOOST_TEST(la.variance == lb.variance);

    ConstrainedProblem problem;
    problem.dimension = 3;
    problem.objective = [&](const Eigen::VectorXd& x) { return a.predict(x).mean; };
    problem.constraints = {[](const Eigen::VectorXd& x) { return x.sum() - 1.5; }};
    ConstrainedOptions o;
    o.starts = 4;
    const ConstrainedOptimum u = maximise_constrained(problem, o), v = maximise_constrained(problem, o);
    BOOST_TEST(u.x == v.x);
    BOOST_TEST(std::memcmp(&u.value, &v.value, sizeof(double)) == 0);
    BOOST_TEST(u.evaluations == v.evaluations);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(constrained_optimum)

// max -(x0 - 0.8)^2 - (x1 - 0.7)^2  s.t.  x0 + x1 <= 1: the unconstrained peak is infeasible, so
// the optimum is its projection on the line, (0.55, 0.45), f = -0.125 (KKT: grad f = lambda
// (1, 1), lambda = 0.5). Recovered to 1e-6 (COBYLA's final trust radius is 1e-10).
BOOST_AUTO_TEST_CASE(concave_quadratic_with_active_linear_constraint) {
    ConstrainedProblem p;
    p.dimension = 2;
    p.objective = [](const Eigen::VectorXd& x) { return -(x(0) - 0.8) * (x(0) - 0.8) - (x(1) - 0.7) * (x(1) - 0.7); };
    p.constraints = {[](const Eigen::VectorXd& x) { return x(0) + x(1) - 1.0; }};
    const ConstrainedOptimum r = maximise_constrained(p);
    BOOST_TEST_MESSAGE("optimum (" << r.x(0) << ", " << r.x(1) << "), f = " << r.value << ", " << r.evaluations
                                   << " evaluations, error " << (r.x - Eigen::Vector2d(0.55, 0.45)).norm());
    BOOST_TEST(r.feasible);
    BOOST_TEST(std::abs(r.x(0) - 0.55) < 1e-6);
    BOOST_TEST(std::abs(r.x(1) - 0.45) < 1e-6);
    BOOST_TEST(std::abs(r.value + 0.125) < 1e-6);
    BOOST_TEST(r.max_violation <= 1e-9);
}

// The same with x1 held at 0.3 (a choice variable the caller enumerates): the constraint caps
// x0 at 0.7 below the peak's 0.8, so x0 = 0.7 and f = -0.01 - 0.16 = -0.17.
BOOST_AUTO_TEST_CASE(fixed_coordinate_is_held) {
    ConstrainedProblem p;
    p.dimension = 2;
    p.objective = [](const Eigen::VectorXd& x) { return -(x(0) - 0.8) * (x(0) - 0.8) - (x(1) - 0.7) * (x(1) - 0.7); };
    p.constraints = {[](const Eigen::VectorXd& x) { return x(0) + x(1) - 1.0; }};
    p.fixed = {{1, 0.3}};
    const ConstrainedOptimum r = maximise_constrained(p);
    BOOST_TEST(r.feasible);
    BOOST_TEST(r.x(1) == 0.3);
    BOOST_TEST(std::abs(r.x(0) - 0.7) < 1e-6);
    BOOST_TEST(std::abs(r.value + 0.17) < 1e-6);
}

// A higher peak in the infeasible region (a design that clogs) is never chosen: two Gaussian
// bumps, 2 at (0.2, 0.2) and 1 at (0.8, 0.8), with x0 >= 0.5 required. The feasible optimum is
// the lower bump's top, shifted by the higher bump's tail by ~1e-6 (its gradient there is
// 2 exp(-14.4) 40 |d| ~ 3e-5 against a curvature of 40), so within 1e-4 of (0.8, 0.8).
BOOST_AUTO_TEST_CASE(infeasible_higher_peak_is_not_chosen) {
    ConstrainedProblem p;
    p.dimension = 2;
    p.objective = [](const Eigen::VectorXd& x) {
        const Eigen::Vector2d a(0.2, 0.2), b(0.8, 0.8);
        return 2.0 * std::exp(-20.0 * (x - a).squaredNorm()) + std::exp(-20.0 * (x - b).squaredNorm());
    };
    p.constraints = {[](const Eigen::VectorXd& x) { return 0.5 - x(0); }};
    const ConstrainedOptimum r = maximise_constrained(p);
    BOOST_TEST(r.feasible);
    BOOST_TEST(r.x(0) >= 0.5 - 1e-9);
    BOOST_TEST((r.x - Eigen::Vector2d(0.8, 0.8)).norm() < 1e-4);
}

// x0 + x1 >= 2.5 cannot hold in the unit square: no feasible point; the least violation is at
// the corner (1, 1), 0.5.
BOOST_AUTO_TEST_CASE(infeasible_problem_is_reported) {
    ConstrainedProblem p;
    p.dimension = 2;
    p.objective = [](const Eigen::VectorXd& x) { return x(0) - x(1); };
    p.constraints = {[](const Eigen::VectorXd& x) { return 2.5 - x(0) - x(1); }};
    const ConstrainedOptimum r = maximise_constrained(p);
    BOOST_TEST(!r.feasible);
    BOOST_TEST(std::abs(r.max_violation - 0.5) < 1e-6);
}

BOOST_AUTO_TEST_CASE(bad_problems_refused) {
    ConstrainedProblem p;
    p.dimension = 2;
    BOOST_CHECK_THROW(maximise_constrained(p), std::invalid_argument);  // no objective
    p.objective = [](const Eigen::VectorXd& x) { return x.sum(); };
    p.fixed = {{2, 0.5}};
    BOOST_CHECK_THROW(maximise_constrained(p), std::invalid_argument);  // no coordinate 2
    p.fixed = {{0, 1.5}};
    BOOST_CHECK_THROW(maximise_constrained(p), std::invalid_argument);  // outside the box
    p.fixed.clear();
    p.objective = [](const Eigen::VectorXd&) -> double { throw std::runtime_error("model failed"); };
    BOOST_CHECK_THROW(maximise_constrained(p), std::runtime_error);  // f's own exception comes through
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(pareto)

// Maximise the first, minimise the second, on a set counted by hand: (1,5) (2,3) (3,4) and the
// copy (2,3) are dominated by (3,3); (3,3) twice, (0,0), (4,6) and (1,1) are not (equal points do
// not dominate each other). Ordered by the first objective, best first.
BOOST_AUTO_TEST_CASE(known_set) {
    const std::vector<double> a{1, 2, 3, 3, 2, 0, 4, 1, 3}, b{5, 3, 4, 3, 3, 0, 6, 1, 3};
    BOOST_TEST(pareto_front(a, Sense::maximise, b, Sense::minimise) == (std::vector<int>{6, 3, 8, 7, 5}),
               boost::test_tools::per_element());
    // Both maximised: (4,6) dominates every other point.
    BOOST_TEST(pareto_front(a, Sense::maximise, b, Sense::maximise) == (std::vector<int>{6}), boost::test_tools::per_element());
}

// Against the definition, O(n^2), on 400 points on a 0.1 grid (so ties in either objective and
// exact copies are common), for the four combinations of senses.
BOOST_AUTO_TEST_CASE(brute_force) {
    std::mt19937_64 rng(5);
    std::uniform_int_distribution<int> grid(0, 20);
    std::vector<double> a(400), b(400);
    for (int i = 0; i < 400; ++i) a[i] = 0.1 * grid(rng), b[i] = 0.1 * grid(rng);
    for (const Sense sa : {Sense::maximise, Sense::minimise})
        for (const Sense sb : {Sense::maximise, Sense::minimise}) {
            const auto better_eq = [](double u, double v, Sense s) { return s == Sense::maximise ? u >= v : u <= v; };
            std::set<int> expected;
            for (int i = 0; i < 400; ++i) {
                bool dominated = false;
                for (int j = 0; j < 400 && !dominated; ++j)
                    dominated = better_eq(a[j], a[i], sa) && better_eq(b[j], b[i], sb) && (a[j] != a[i] || b[j] != b[i]);
                if (!dominated) expected.insert(i);
            }
            const auto front = pareto_front(a, sa, b, sb);
            BOOST_TEST(std::set<int>(front.begin(), front.end()) == expected);
            BOOST_TEST(front.size() == expected.size());  // no index twice
        }
}

BOOST_AUTO_TEST_CASE(bad_input_refused) {
    BOOST_CHECK_THROW(pareto_front({1, 2}, Sense::maximise, {1}, Sense::maximise), std::invalid_argument);
    BOOST_CHECK_THROW(pareto_front({1, NAN}, Sense::maximise, {1, 2}, Sense::maximise), std::invalid_argument);
    BOOST_TEST(pareto_front({}, Sense::maximise, {}, Sense::minimise).empty());
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(expected_improvement_closed_form)

// Tabulated normal values: phi(0) = 1/sqrt(2 pi) = 0.3989422804014327, Phi(1) =
// 0.8413447460685429, phi(1) = 0.24197072451914337. EI(z) = s (z Phi(z) + phi(z)), so
// EI(0) = s phi(0), EI(1) = s (Phi(1) + phi(1)), EI(-1) = s (phi(1) - Phi(-1)). To 1e-14 relative
// (the erfc and exp of the standard library, a few ulp).
BOOST_AUTO_TEST_CASE(known_values) {
    const auto close = [](double u, double v) { return std::abs(u - v) <= 1e-14 * std::abs(v); };
    BOOST_TEST(close(expected_improvement(3.0, 1.0, 3.0), 0.3989422804014327));
    BOOST_TEST(close(expected_improvement(3.0, 4.0, 1.0), 2.0 * (0.8413447460685429 + 0.24197072451914337)));
    BOOST_TEST(close(expected_improvement(-1.0, 1.0, 0.0), 0.24197072451914337 - (1.0 - 0.8413447460685429)));
    BOOST_TEST(expected_improvement(2.0, 0.0, 1.5) == 0.5);  // no uncertainty: the sure gain
    BOOST_TEST(expected_improvement(1.0, 0.0, 1.5) == 0.0);
    BOOST_TEST(expected_improvement(-50.0, 1.0, 0.0) >= 0.0);  // far below best: 0, never negative
    BOOST_CHECK_THROW(expected_improvement(0.0, -1.0, 0.0), std::invalid_argument);
}

// Against its definition E[max(Y - best, 0)], Y ~ N(mu, s^2), by the trapezoid rule over
// [best, mu + 12 s] with 200000 steps (error ~ (h/s)^2 / 12 ~ 1e-9 relative).
BOOST_AUTO_TEST_CASE(matches_quadrature) {
    for (const auto& [mu, s2, best] : {std::tuple{0.3, 0.04, 0.5}, std::tuple{1.0, 2.5, -0.2}, std::tuple{-2.0, 0.5, -1.0}}) {
        const double s = std::sqrt(s2), hi = std::max(best, mu) + 12.0 * s;
        const int steps = 200000;
        const double h = (hi - best) / steps;
        double sum = 0.0;
        for (int k = 0; k <= steps; ++k) {
            const double y = best + k * h;
            const double w = (k == 0 || k == steps) ? 0.5 : 1.0;
            sum += w * (y - best) * std::exp(-0.5 * (y - mu) * (y - mu) / s2) / (s * std::sqrt(2.0 * std::numbers::pi));
        }
        const double ei = expected_improvement(mu, s2, best);
        BOOST_TEST(std::abs(ei - sum * h) < 1e-8 * ei);
    }
}

BOOST_AUTO_TEST_SUITE_END()
