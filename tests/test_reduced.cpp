// The reduced model's kernels: moment equations and Monte Carlo against the wall-only closed
// forms, and the linear predictor against the paper's worked example.
#define BOOST_TEST_MODULE reduced
#include <boost/test/unit_test.hpp>

#include "dem/charging/transfer.h"
#include "reduced/monte_carlo.h"
#include "reduced/predictor.h"
#include "reduced/wall_only.h"

#include <gsl/gsl_statistics_double.h>

#include <cmath>

using namespace tribo;
using namespace tribo::reduced;
namespace tt = boost::test_tools;

namespace {
WallOnlyModel model(double dA, double lambda) {
    WallOnlyModel m;
    m.q0 = -2e-12;
    m.surface = charging::sphere_surface(1.59e-3);
    m.q_sat = m.surface * 8.8541878128e-12 * -1.88e6;
    m.kappa = 14.265;
    m.dA_samples = {dA};
    m.rate_per_s = {lambda};
    return m;
}
}  // namespace

BOOST_AUTO_TEST_SUITE(moment_equations)

BOOST_AUTO_TEST_CASE(wall_only_moments_match_the_closed_forms) {
    // A large dA (k = 0.35) so the variance is far from zero; CVODE at rtol 1e-10: 1e-7 relative.
    const WallOnlyModel m = model(1e-6, 120.0);
    const double k = 1.0 - std::exp(-m.kappa * 1e-6 / m.surface);
    const auto pts = wall_only_moments(m, {0.01, 0.05, 0.1, 0.2});
    for (const MomentPoint& p : pts) {
        BOOST_TEST(p.mean_C == wall_only_mean(m.q0, m.q_sat, k, 120.0, p.t_s), tt::tolerance(1e-7));
        BOOST_TEST(p.variance_C2 == wall_only_variance(m.q0, m.q_sat, k, 120.0, p.t_s), tt::tolerance(1e-6));
    }
}

BOOST_AUTO_TEST_CASE(piecewise_rates_integrate_bin_by_bin) {
    // Rate 200 /s for 0.02 s, then 50 /s: E[u](t) = u0 exp(-(1 - m1) int lambda).
    WallOnlyModel m = model(2e-7, 0.0);
    m.rate_per_s = {200.0, 50.0};
    const double f = std::exp(-m.kappa * 2e-7 / m.surface);
    const double t = 0.07, integral = 200.0 * 0.02 + 50.0 * (t - 0.02);
    const auto p = wall_only_moments(m, {t});
    BOOST_TEST(p[0].mean_C - m.q_sat == (m.q0 - m.q_sat) * std::exp(-(1.0 - f) * integral), tt::tolerance(1e-8));
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(monte_carlo)

BOOST_AUTO_TEST_CASE(mean_and_variance_agree_with_the_closed_forms) {
    const WallOnlyModel m = model(1e-6, 120.0);
    const double k = 1.0 - std::exp(-m.kappa * 1e-6 / m.surface);
    const std::vector<double> times{0.01, 0.05, 0.1};
    const int n = 20000;
    const MonteCarloResult r = wall_only_monte_carlo(m, {}, n, times, 42);
    for (std::size_t i = 0; i < times.size(); ++i) {
        const auto& x = r.charge_at[i];
        BOOST_REQUIRE_EQUAL(x.size(), static_cast<std::size_t>(n));
        const double mean = gsl_stats_mean(x.data(), 1, x.size());
        const double var = gsl_stats_variance_m(x.data(), 1, x.size(), mean);
        const double se_mean = std::sqrt(var / n);
        // Standard error of the sample variance from the sample's fourth central moment.
        double m4 = 0.0;
        for (double v : x) m4 += std::pow(v - mean, 4);
        m4 /= n;
        const double se_var = std::sqrt((m4 - var * var) / n);
        // 3 standard errors for the mean (the bound); 4 for the variance, whose error
        // distribution is skewed at this n.
        BOOST_TEST(std::abs(mean - wall_only_mean(m.q0, m.q_sat, k, 120.0, times[i])) <= 3.0 * se_mean);
        BOOST_TEST(std::abs(var - wall_only_variance(m.q0, m.q_sat, k, 120.0, times[i])) <= 4.0 * se_var);
    }
}

BOOST_AUTO_TEST_CASE(same_seed_same_numbers) {
    const WallOnlyModel m = model(3e-7, 80.0);
    const auto a = wall_only_monte_carlo(m, {0.1, 0.2, 0.15}, 500, {0.05}, 7);
    const auto b = wall_only_monte_carlo(m, {0.1, 0.2, 0.15}, 500, {0.05}, 7);
    const auto c = wall_only_monte_carlo(m, {0.1, 0.2, 0.15}, 500, {0.05}, 8);
    BOOST_TEST(a.exit_charge_C == b.exit_charge_C, tt::per_element());  // bit for bit
    BOOST_TEST(a.exit_charge_C != c.exit_charge_C);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(predictor)

BOOST_AUTO_TEST_CASE(paper_worked_example) {
    // Section 5.2: 150 particles with initial charge 1.0 nC and a change of -2.0 nC each give
    // 150 x (1.0 + (-2.0)) nC = -150 nC (exact arithmetic on these numbers).
    PredictorTerm t;
    t.count = 150;
    t.initial_charge_C = 1.0e-9;
    t.charge_change_C[0] = t.charge_change_C[1] = t.charge_change_C[2] = -2.0e-9;
    const Prediction p = predict_bulk_charge({t});
    BOOST_TEST(p.bulk_C[1] == -150e-9, tt::tolerance(1e-14));
}

BOOST_AUTO_TEST_SUITE_END()
