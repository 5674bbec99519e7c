// The numerics of `tribo sensitivity` and `tribo fit` on analytic models whose answers are known:
// Morris screening (linear effects exact, interactions seen only where they are, a ranking that a
// new seed does not change), the resumable evaluation cache, the weighted least squares (exact
// recovery, CI coverage over seeded noisy replicates, an unidentifiable pair, bounds,
// leave-one-group-out) and the quadratic response surface. Every model is cheap: the suites take
// well under a second each.
#define BOOST_TEST_MODULE fit_numerics
#include <boost/test/unit_test.hpp>

#include "numerics/evaluation_cache.h"
#include "numerics/input_range.h"
#include "numerics/least_squares.h"
#include "numerics/morris.h"
#include "numerics/sobol_design.h"

#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <memory>
#include <set>
#include <sstream>

using namespace tribo::numerics;
namespace fs = std::filesystem;

namespace {

// The outputs of f at every design point, in the inputs' units.
std::vector<std::vector<double>> run_design(const MorrisDesign& d, const std::vector<InputRange>& in,
                                            const std::function<std::vector<double>(const std::vector<double>&)>& f) {
    std::vector<std::vector<double>> y;
    for (const auto& u : d.points) y.push_back(f(from_unit(in, u)));
    return y;
}

std::vector<InputRange> unit_inputs(int k) {
    std::vector<InputRange> in;
    for (int i = 0; i < k; ++i) in.push_back({"x" + std::to_string(i + 1), 0.0, 1.0, false});
    return in;
}

struct RngFree {
    void operator()(gsl_rng* r) const { gsl_rng_free(r); }
};
std::unique_ptr<gsl_rng, RngFree> rng(unsigned long seed) {
    std::unique_ptr<gsl_rng, RngFree> r(gsl_rng_alloc(gsl_rng_mt19937));
    gsl_rng_set(r.get(), seed);
    return r;
}

struct TempDir {
    fs::path p;
    explicit TempDir(const std::string& tag) : p(fs::temp_directory_path() / ("tribo-fitnum-" + tag + "-" + std::to_string(::getpid()))) {
        fs::remove_all(p);
        fs::create_directories(p);
    }
    ~TempDir() { fs::remove_all(p); }
};

// The decay model y(t) = A exp(-t / tau) + c at t = 0, 0.5, ..., 4.5, in two groups of five
// (t < 2.5 and after): A on a log scale, tau and c linear.
const std::vector<InputRange> decay_inputs{{"A", 0.1, 10.0, true}, {"tau", 0.5, 5.0, false}, {"c", -1.0, 1.0, false}};
std::vector<double> decay(const std::vector<double>& x) {
    std::vector<double> y;
    for (int i = 0; i < 10; ++i) y.push_back(x[0] * std::exp(-0.5 * i / x[1]) + x[2]);
    return y;
}
std::vector<Target> targets_of(const std::vector<double>& y, double sigma, int per_group) {
    std::vector<Target> t;
    for (std::size_t i = 0; i < y.size(); ++i)
        t.push_back({"g" + std::to_string(i / per_group), "y" + std::to_string(i), y[i], sigma});
    return t;
}
Model plain(std::vector<double> (*f)(const std::vector<double>&)) {
    return [f](const std::vector<double>& x) { return Evaluation{f(x), {}}; };
}

}  // namespace

BOOST_AUTO_TEST_SUITE(morris_screening)

BOOST_AUTO_TEST_CASE(design_is_a_set_of_one_at_a_time_trajectories_on_the_grid) {
    const int k = 5, r = 7, p = 4;
    const MorrisDesign d = morris_design(k, r, p, 42);
    BOOST_TEST(d.delta == 2.0 / 3.0);  // p / (2 (p - 1)), exact in binary to the last bit either way
    BOOST_REQUIRE(d.points.size() == std::size_t(r * (k + 1)));
    BOOST_REQUIRE(d.moved.size() == std::size_t(r * k));
    for (int t = 0; t < r; ++t) {
        std::set<int> moved;
        for (int j = 0; j < k; ++j) {
            const auto& a = d.points[t * (k + 1) + j];
            const auto& b = d.points[t * (k + 1) + j + 1];
            const int i = d.moved[t * k + j];
            moved.insert(i);
            for (int c = 0; c < k; ++c) {
                // On the grid {0, 1/3, 2/3, 1}: level * 3 is a whole number to rounding (1e-12).
                BOOST_TEST(std::abs(a[c] * (p - 1) - std::round(a[c] * (p - 1))) < 1e-12);
                BOOST_TEST((a[c] >= 0.0 && a[c] <= 1.0));
                if (c == i) {
                    BOOST_TEST(std::abs(std::abs(b[c] - a[c]) - d.delta) < 1e-15);  // one step of Delta
                } else {
                    BOOST_TEST(b[c] == a[c]);
                }
            }
        }
        BOOST_TEST(moved.size() == std::size_t(k));  // every input moves once per trajectory
    }
    // Deterministic in the seed, different for another one.
    BOOST_TEST(morris_design(k, r, p, 42).points == d.points);
    BOOST_TEST(morris_design(k, r, p, 43).points != d.points);
    BOOST_CHECK_THROW(morris_design(k, r, 5, 1), std::invalid_argument);  // odd p
    BOOST_CHECK_THROW(morris_design(k, 1, 4, 1), std::invalid_argument);
    BOOST_CHECK_THROW(morris_design(0, 4, 4, 1), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(pruned_candidates_spread_wider_and_stay_trajectories) {
    const int k = 4, r = 8, p = 4;
    const MorrisDesign plain_design = morris_design(k, r, p, 9);  // the first 8 of the seed's sequence
    const MorrisDesign spread = morris_design(k, r, p, 9, 60);  // 8 of 60 candidates
    BOOST_TEST(spread.r == r);
    BOOST_REQUIRE(spread.points.size() == std::size_t(r * (k + 1)));
    // Elimination keeps the far-apart ones: well above the first 8 (by 10% or more for this seed;
    // any subset of 8 is a fair draw of the 60, the pruned one is near the best).
    BOOST_TEST(morris_spread(spread) > 1.1 * morris_spread(plain_design));
    BOOST_TEST_MESSAGE("spread of 8 of 60: " << morris_spread(spread) << ", of the first 8: " << morris_spread(plain_design));
    // Still one-at-a-time steps of Delta, and still exact on a linear model.
    for (int t = 0; t < r; ++t)
        for (int j = 0; j < k; ++j) {
            const int i = spread.moved[t * k + j];
            const auto& a = spread.points[t * (k + 1) + j];
            const auto& b = spread.points[t * (k + 1) + j + 1];
            BOOST_TEST(std::abs(std::abs(b[i] - a[i]) - spread.delta) < 1e-15);
        }
    const auto in = unit_inputs(k);
    const MorrisResult m = morris_analyse(spread, run_design(spread, in, [](const std::vector<double>& x) {
        return std::vector<double>{x[0] - 2 * x[1] + 3 * x[2] + 0.5 * x[3]};
    }));
    const std::vector<double> a{1.0, 2.0, 3.0, 0.5};
    for (int i = 0; i < k; ++i) BOOST_TEST(m.effects[0][i].mu_star == a[i], boost::test_tools::tolerance(1e-12));
}

BOOST_AUTO_TEST_CASE(linear_model_effects_are_coefficient_times_range_with_zero_spread) {
    // f = sum a_i x_i (the last input through log10 on a log scale): every elementary effect is
    // a_i (high - low), a_4 log10(high / low) for the log input, whatever the trajectory.
    const std::vector<InputRange> in{{"a", 0.0, 2.0, false}, {"b", -1.0, 3.0, false}, {"c", 10.0, 11.0, false}, {"d", 1e-3, 1e-1, true}};
    const std::vector<double> a{1.5, -0.25, 7.0, 3.0};
    const std::vector<double> expected{1.5 * 2.0, -0.25 * 4.0, 7.0 * 1.0, 3.0 * 2.0};
    const MorrisDesign d = morris_design(4, 10, 4, 7);
    const auto y = run_design(d, in, [&](const std::vector<double>& x) {
        return std::vector<double>{a[0] * x[0] + a[1] * x[1] + a[2] * x[2] + a[3] * std::log10(x[3]), -x[0]};
    });
    const MorrisResult m = morris_analyse(d, y);
    BOOST_REQUIRE(m.effects.size() == 2u);
    for (int i = 0; i < 4; ++i) {
        const MorrisEffect& e = m.effects[0][i];
        BOOST_TEST(e.n == 10);
        // Differences of outputs near 80 over steps of 2/3: rounding only, 1e-12 relative.
        BOOST_TEST(e.mu == expected[i], boost::test_tools::tolerance(1e-12));
        BOOST_TEST(e.mu_star == std::abs(expected[i]), boost::test_tools::tolerance(1e-12));
        BOOST_TEST(e.sigma < 1e-12 * std::abs(expected[i]));        // the same effect in every trajectory
        BOOST_TEST(e.mu_star_ci95 < 1e-11 * std::abs(expected[i]));  // t_{0.975,9} = 2.26 times that
    }
    // The second output depends on a alone.
    BOOST_TEST(m.effects[1][0].mu == -2.0, boost::test_tools::tolerance(1e-12));
    for (int i = 1; i < 4; ++i) BOOST_TEST(m.effects[1][i].mu_star == 0.0);
}

BOOST_AUTO_TEST_CASE(an_interaction_spreads_the_effects_of_exactly_the_interacting_inputs) {
    // f = x1 + 2 x2 + 3 x3 x4 + x5: EE_3 = 3 x4 and EE_4 = 3 x3 vary with the trajectory; the
    // others are constant. mu*_3 = 3 E[x4] (= 1.5 for uniform levels) up to sampling.
    const auto in = unit_inputs(5);
    const MorrisDesign d = morris_design(5, 20, 4, 11);
    const MorrisResult m = morris_analyse(d, run_design(d, in, [](const std::vector<double>& x) {
        return std::vector<double>{x[0] + 2 * x[1] + 3 * x[2] * x[3] + x[4]};
    }));
    const auto& e = m.effects[0];
    for (int i : {0, 1, 4}) BOOST_TEST(e[i].sigma < 1e-13);  // rounding of differences of O(1) numbers
    // 3 x on four levels {0, 1/3, 2/3, 1} has sd 3 * 0.37 = 1.1; 20 trajectories cannot all draw
    // one level (the design for this seed is fixed), 0.3 is far below the expected value.
    for (int i : {2, 3}) BOOST_TEST(e[i].sigma > 0.3);
    BOOST_TEST(e[0].mu_star == 1.0, boost::test_tools::tolerance(1e-12));
    BOOST_TEST(e[1].mu_star == 2.0, boost::test_tools::tolerance(1e-12));
    // mu* of x3 is 3 times the mean level of x4 over the trajectories: between 0 and 3, near 1.5;
    // its between-trajectory CI is honest about it (contains 1.5 for this seed, 2.09 sd/sqrt(20)).
    BOOST_TEST(std::abs(e[2].mu_star - 1.5) < e[2].mu_star_ci95);
}

BOOST_AUTO_TEST_CASE(ranking_of_well_separated_effects_is_the_same_for_any_seed) {
    // mu* = 8, about 4 (x2^2: |EE| = 4 (2 u + Delta), 8/3 or 16/3), 0.5 sin(pi/3) / Delta = 0.65
    // for sin(pi x3) / 2 (the same |EE| from every level), 0.2 and 0 (x5 unused): gaps of several
    // between-trajectory CIs at r = 20.
    const auto in = unit_inputs(5);
    const auto f = [](const std::vector<double>& x) {
        return std::vector<double>{8 * x[0] + 4 * x[1] * x[1] + 0.5 * std::sin(M_PI * x[2]) + 0.2 * x[3]};
    };
    const std::vector<int> expected{0, 1, 2, 3, 4};
    for (std::uint64_t seed : {1u, 2u, 3u, 1234u, 99999u}) {
        const MorrisDesign d = morris_design(5, 20, 4, seed);
        const MorrisResult m = morris_analyse(d, run_design(d, in, f));
        BOOST_TEST(morris_ranking(m, 0) == expected, "seed " << seed);
        BOOST_TEST(m.effects[0][4].mu_star == 0.0);
        BOOST_TEST(m.effects[0][2].mu_star == 0.5 * std::sin(M_PI / 3) / (2.0 / 3.0), boost::test_tools::tolerance(1e-12));
    }
}

BOOST_AUTO_TEST_CASE(failed_evaluations_drop_only_their_effects) {
    const auto in = unit_inputs(3);
    const MorrisDesign d = morris_design(3, 6, 4, 5);
    auto y = run_design(d, in, [](const std::vector<double>& x) { return std::vector<double>{x[0] + x[1] + x[2]}; });
    y[1][0] = std::nan("");  // point 1 ends step 0 and begins step 1 of trajectory 0
    const MorrisResult m = morris_analyse(d, y);
    const int a = d.moved[0], b = d.moved[1];
    BOOST_TEST(m.effects[0][a].n == 5);
    BOOST_TEST(m.effects[0][b].n == 5);
    BOOST_TEST(m.effects[0][3 - a - b].n == 6);
    BOOST_TEST(m.effects[0][a].mu_star == 1.0, boost::test_tools::tolerance(1e-12));
    BOOST_CHECK_THROW(morris_analyse(d, std::vector<std::vector<double>>(3, {1.0})), std::invalid_argument);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(evaluation_cache)

BOOST_AUTO_TEST_CASE(a_rerun_reads_back_every_done_point_bit_for_bit) {
    TempDir dir("cache");
    const std::string path = (dir.p / "evals.txt").string();
    int calls = 0;
    const Model model = [&](const std::vector<double>& x) {
        ++calls;
        return Evaluation{{x[0] * x[1], 1.0 / 3.0}, {1e-300, 0.1}};
    };
    const std::vector<std::vector<double>> points{{0.1, 1.0 / 3.0}, {-2.5e-9, 1e300}, {std::nextafter(1.0, 2.0), 0.0}};
    {
        EvaluationCache c(path, "x, y; model v1");
        for (const auto& x : points) c.evaluate(x, model);
        c.evaluate(points[0], model);  // already there
        BOOST_TEST(c.model_calls() == 3);
    }
    BOOST_TEST(calls == 3);
    EvaluationCache again(path, "x, y; model v1");
    BOOST_TEST(again.size() == 3u);
    for (const auto& x : points) {
        const Evaluation& e = again.evaluate(x, model);
        BOOST_TEST(e.values == model(x).values);  // exact: written in round-trip form
        BOOST_TEST(e.std_errors[0] == 1e-300);
    }
    BOOST_TEST(again.model_calls() == 0);
    BOOST_CHECK_THROW(EvaluationCache(path, "another model"), std::runtime_error);
}

BOOST_AUTO_TEST_CASE(a_line_cut_by_an_interruption_is_dropped_and_redone) {
    TempDir dir("cut");
    const std::string path = (dir.p / "evals.txt").string();
    {
        EvaluationCache c(path, "s");
        c.insert({1.0}, {{2.0}, {}});
        c.insert({2.0}, {{4.0}, {}});
    }
    std::ofstream(path, std::ios::app) << "3,";  // the process died while writing this line
    int calls = 0;
    const Model twice = [&](const std::vector<double>& x) {
        ++calls;
        return Evaluation{{2 * x[0]}, {}};
    };
    {
        EvaluationCache c(path, "s");
        BOOST_TEST(c.size() == 2u);
        BOOST_TEST(c.evaluate({3.0}, twice).values.front() == 6.0);
    }
    BOOST_TEST(calls == 1);
    EvaluationCache c(path, "s");
    BOOST_TEST(c.size() == 3u);
    std::ofstream(path, std::ios::app) << "1;x;\n";
    BOOST_CHECK_THROW(EvaluationCache(path, "s"), std::runtime_error);  // a malformed whole line is refused
}

BOOST_AUTO_TEST_CASE(an_interrupted_morris_study_resumes_to_the_same_answer) {
    TempDir dir("morris");
    const std::string path = (dir.p / "evals.txt").string();
    const auto in = unit_inputs(3);
    const MorrisDesign d = morris_design(3, 8, 4, 3);
    int calls = 0;
    const Model model = [&](const std::vector<double>& x) {
        ++calls;
        return Evaluation{{x[0] + x[1] * x[2]}, {}};
    };
    {
        EvaluationCache c(path, "morris");
        for (std::size_t j = 0; j < d.points.size() / 2; ++j) c.evaluate(from_unit(in, d.points[j]), model);
    }  // interrupted half way
    EvaluationCache c(path, "morris");
    std::vector<std::vector<double>> y;
    for (const auto& u : d.points) y.push_back(c.evaluate(from_unit(in, u), model).values);
    // Points repeat within a design only by chance; every distinct point is evaluated once.
    std::set<std::vector<double>> distinct(d.points.begin(), d.points.end());
    BOOST_TEST(calls == int(distinct.size()));
    std::vector<std::vector<double>> fresh;
    for (const auto& u : d.points) {
        const auto x = from_unit(in, u);
        fresh.push_back({x[0] + x[1] * x[2]});
    }
    BOOST_TEST(morris_analyse(d, y).elementary == morris_analyse(d, fresh).elementary);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(least_squares_fit)

BOOST_AUTO_TEST_CASE(recovers_the_inputs_of_noise_free_targets) {
    const std::vector<double> truth{2.0, 1.7, 0.3};
    FitProblem p{decay_inputs, {}, targets_of(decay(truth), 0.01, 5), plain(decay)};
    const FitResult r = fit_least_squares(p);
    BOOST_TEST(r.converged);
    for (int j = 0; j < 3; ++j)
        // Zero residual at the truth; the forward-difference Jacobian changes the path, not that
        // point; xtol = 1e-10 in the logistic coordinate: 1e-8 relative is ample.
        BOOST_TEST(r.values[j] == truth[j], boost::test_tools::tolerance(1e-8));
    BOOST_TEST(r.chi2 < 1e-12);  // residuals of 1e-8 over sigma 1e-2, squared, times 10
    BOOST_TEST(r.dof == 7);
    BOOST_TEST(r.unidentified.empty());
    BOOST_TEST(r.quantile == 1.959964, boost::test_tools::tolerance(1e-6));
    for (int j = 0; j < 3; ++j) {
        BOOST_TEST(r.std_errors[j] > 0.0);
        BOOST_TEST((r.ci95_low[j] < truth[j] && truth[j] < r.ci95_high[j]));
        BOOST_TEST(!r.at_bound[j]);
        BOOST_TEST(r.correlation[j][j] == 1.0);
    }
    BOOST_TEST(r.residuals.size() == 10u);
    BOOST_TEST(r.residuals[3].sigma == 0.01);
}

BOOST_AUTO_TEST_CASE(the_ci_covers_the_truth_in_about_95_percent_of_noisy_replicates) {
    // 200 replicates with Gaussian noise of the stated sigma. Coverage is binomial: sd
    // sqrt(0.95 0.05 / 200) = 0.015, so [0.91, 0.99] is 2.6 sd either side; the mean chi^2 / dof
    // has sd sqrt(2 / (7 200)) = 0.038, so 1 +- 0.15 is 4 sd. The noise (0.02 against outputs
    // near 1) keeps the model nearly linear over the scatter, where the Gauss-Newton CI holds.
    const std::vector<double> truth{2.0, 1.7, 0.3};
    const std::vector<double> clean = decay(truth);
    const double sigma = 0.02;
    const int replicates = 200;
    auto g = rng(2026);
    std::vector<int> covered(3, 0);
    double chi2_per_dof = 0.0;
    FitOptions o;
    o.leave_one_group_out = false;
    for (int k = 0; k < replicates; ++k) {
        std::vector<double> y = clean;
        for (double& v : y) v += gsl_ran_gaussian(g.get(), sigma);
        const FitResult r = fit_least_squares({decay_inputs, {}, targets_of(y, sigma, 5), plain(decay)}, o);
        BOOST_REQUIRE(r.converged);
        for (int j = 0; j < 3; ++j) covered[j] += r.ci95_low[j] <= truth[j] && truth[j] <= r.ci95_high[j];
        chi2_per_dof += r.chi2 / r.dof / replicates;
    }
    for (int j = 0; j < 3; ++j) {
        const double c = double(covered[j]) / replicates;
        BOOST_TEST((c >= 0.91 && c <= 0.99), decay_inputs[j].name << " coverage " << c);
        BOOST_TEST_MESSAGE(decay_inputs[j].name << ": 95% CI covered the truth in " << c * 100 << "% of " << replicates);
    }
    BOOST_TEST(std::abs(chi2_per_dof - 1.0) < 0.15, "mean chi2/dof " << chi2_per_dof);
}

BOOST_AUTO_TEST_CASE(a_pair_identified_only_as_a_sum_shows_correlation_minus_one) {
    // y_i = (a + b) t_i + c t_i^2: any a + b = 1 fits; a and b on ranges of the same width, so the
    // unidentified direction in unit coordinates is (1, -1, 0) / sqrt 2.
    const std::vector<InputRange> in{{"a", 0.0, 1.0, false}, {"b", 0.0, 1.0, false}, {"c", -2.0, 2.0, false}};
    const Model m = [](const std::vector<double>& x) {
        Evaluation e;
        for (int i = 1; i <= 6; ++i) e.values.push_back((x[0] + x[1]) * i + x[2] * i * i);
        return e;
    };
    std::vector<double> y;
    for (int i = 1; i <= 6; ++i) y.push_back(1.0 * i + 0.5 * i * i);
    const FitResult r = fit_least_squares({in, {}, targets_of(y, 0.1, 2), m});
    BOOST_TEST(r.values[0] + r.values[1] == 1.0, boost::test_tools::tolerance(1e-8));
    BOOST_TEST(r.values[2] == 0.5, boost::test_tools::tolerance(1e-8));
    BOOST_TEST(r.correlation[0][1] < -0.999);  // floored eigenvalue: covariance 1e10 times larger along it
    BOOST_TEST(std::abs(r.correlation[0][2]) < 0.999);
    BOOST_REQUIRE(r.unidentified.size() == 1u);
    const auto& v = r.unidentified[0];
    // An eigenvector of a matrix with an exact null direction, to rounding of the FD Jacobian.
    BOOST_TEST(std::abs(std::abs(v[0]) - std::sqrt(0.5)) < 1e-6);
    BOOST_TEST(std::abs(v[0] + v[1]) < 1e-6);
    BOOST_TEST(std::abs(v[2]) < 1e-6);
}

BOOST_AUTO_TEST_CASE(a_truth_beyond_the_range_ends_the_fit_at_the_bound) {
    // c = 1.5 made the targets; c's range ends at 1: the fit stays inside and runs to the end.
    const std::vector<double> y = decay({2.0, 1.7, 1.5});
    const FitResult r = fit_least_squares({decay_inputs, {}, targets_of(y, 0.01, 5), plain(decay)});
    BOOST_TEST(r.values[2] <= 1.0);
    BOOST_TEST(r.values[2] > 1.0 - 1e-5);  // logistic coordinate beyond 11: u within 1e-5 of 1
    BOOST_TEST(r.ci95_high[2] <= 1.0);
    BOOST_TEST(r.chi2 > 1.0);  // c short by 0.5 at sigma 0.01 cannot be made up by A and tau
    BOOST_TEST(r.at_bound[2]);
    BOOST_TEST_MESSAGE("bound: c = " << r.values[2] << ", at_bound " << r.at_bound[2] << ", " << r.iterations << " iterations, stop: "
                                     << r.stop << ", chi2 " << r.chi2);
}

BOOST_AUTO_TEST_CASE(model_noise_enters_the_weights) {
    const std::vector<double> truth{2.0, 1.7, 0.3};
    const Model noisy = [](const std::vector<double>& x) { return Evaluation{decay(x), std::vector<double>(10, 0.03)}; };
    const FitResult r = fit_least_squares({decay_inputs, {}, targets_of(decay(truth), 0.04, 5), noisy});
    for (const auto& t : r.residuals) BOOST_TEST(t.sigma == 0.05, boost::test_tools::tolerance(1e-14));  // hypot(0.03, 0.04)
    BOOST_TEST(r.passes == 1);  // a constant model sigma needs no reweighting
    // The same fit with an uncertainty 1.25 times larger: standard errors 1.25 times the 0.04-only ones.
    const FitResult only_target = fit_least_squares({decay_inputs, {}, targets_of(decay(truth), 0.04, 5), plain(decay)});
    for (int j = 0; j < 3; ++j) BOOST_TEST(r.std_errors[j] == 1.25 * only_target.std_errors[j], boost::test_tools::tolerance(1e-6));
}

BOOST_AUTO_TEST_CASE(a_log_scale_input_gets_a_ci_that_is_a_factor) {
    // A on [0.1, 10] on a log scale: the CI is u +- q sigma_u, i.e. A / f to A f with one factor f.
    const FitResult r = fit_least_squares({decay_inputs, {}, targets_of(decay({2.0, 1.7, 0.3}), 0.05, 5), plain(decay)});
    BOOST_TEST(r.values[0] / r.ci95_low[0] == r.ci95_high[0] / r.values[0], boost::test_tools::tolerance(1e-12));
    // tau linear: symmetric about the value, q sigma either side.
    BOOST_TEST(r.ci95_high[1] - r.values[1] == r.values[1] - r.ci95_low[1], boost::test_tools::tolerance(1e-9));
    BOOST_TEST(r.ci95_high[1] - r.values[1] == r.quantile * r.std_errors[1], boost::test_tools::tolerance(1e-9));
    // The delta method: sigma_A = A ln(100) sigma_u, so ln(f) = q sigma_A / A.
    BOOST_TEST(std::log(r.ci95_high[0] / r.values[0]) == r.quantile * r.std_errors[0] / r.values[0], boost::test_tools::tolerance(1e-9));
}

BOOST_AUTO_TEST_CASE(a_model_noise_that_depends_on_the_inputs_is_refreshed_at_the_solution) {
    // sigma_model = 0.05 c: from the start (c = 0) to the truth (c = 0.3) the weights change by
    // far more than 1%, so a second solve follows; the reported sigma is the one at the solution.
    const std::vector<double> truth{2.0, 1.7, 0.3};
    const Model noisy = [](const std::vector<double>& x) { return Evaluation{decay(x), std::vector<double>(10, 0.05 * std::abs(x[2]))}; };
    const FitResult r = fit_least_squares({decay_inputs, {}, targets_of(decay(truth), 0.01, 5), noisy});
    BOOST_TEST(r.passes >= 2);
    for (int j = 0; j < 3; ++j) BOOST_TEST(r.values[j] == truth[j], boost::test_tools::tolerance(1e-8));
    for (const auto& t : r.residuals) BOOST_TEST(t.sigma == std::hypot(0.01, 0.05 * 0.3), boost::test_tools::tolerance(1e-6));
}

BOOST_AUTO_TEST_CASE(leave_one_group_out_barely_moves_a_consistent_fit_and_flags_an_inconsistent_group) {
    // Four groups of three, as four cases of three targets each.
    const std::vector<double> truth{2.0, 1.7, 0.3};
    std::vector<double> y = decay(truth);
    y.push_back(truth[0] + truth[2]);  // 11 and 12: y at t = 0 again, and c
    y.push_back(truth[2]);
    const Model m = [](const std::vector<double>& x) {
        Evaluation e{decay(x), {}};
        e.values.push_back(x[0] + x[2]);
        e.values.push_back(x[2]);
        return e;
    };
    const FitResult r = fit_least_squares({decay_inputs, {}, targets_of(y, 0.01, 3), m});
    BOOST_REQUIRE(r.leave_one_out.size() == 4u);
    for (const LeaveOneOut& l : r.leave_one_out) {
        BOOST_TEST(l.refitted);
        BOOST_TEST(l.predicted.size() == 3u);
        // The consistent model refits to the same zero-residual point: shifts at the solver's
        // convergence tolerance (1e-8 relative, as for the full fit).
        for (int j = 0; j < 3; ++j) BOOST_TEST(std::abs(l.shift[j]) < 1e-7 * std::abs(truth[j]), l.group);
        BOOST_TEST(l.predicted_chi2 < 1e-8);
    }
    // Group g3 (targets 10-12) made inconsistent: c off by 0.2 = 20 sigma there.
    y[11] += 0.2;
    const FitResult bad = fit_least_squares({decay_inputs, {}, targets_of(y, 0.01, 3), m});
    const LeaveOneOut& g3 = bad.leave_one_out[3];
    BOOST_TEST(g3.group == "g3");
    BOOST_TEST(g3.predicted_chi2 > 100.0);  // about (0.2/0.01)^2 = 400 from target 12 alone
    for (int g = 0; g < 3; ++g) BOOST_TEST(bad.leave_one_out[g].predicted_chi2 < g3.predicted_chi2);
    BOOST_TEST(std::abs(g3.values[2] - truth[2]) < 1e-6);  // without g3 the rest fit the truth again
}

BOOST_AUTO_TEST_CASE(the_step_tolerance_stops_early_and_leave_one_out_still_moves) {
    // Group g3 inconsistent (c off by 20 sigma in one target): the leave-one-out refit without
    // it must still move c back to the truth when the fit stops at the step test (met twice in
    // a row, absolute in unit coordinates), as tribo fit's direct method on the DEM uses it.
    const std::vector<double> truth{2.0, 1.7, 0.3};
    std::vector<double> y = decay(truth);
    y.push_back(truth[0] + truth[2]);
    y.push_back(truth[2]);
    y[11] += 0.2;
    int calls = 0;
    const Model m = [&](const std::vector<double>& x) {
        ++calls;
        Evaluation e{decay(x), {}};
        e.values.push_back(x[0] + x[2]);
        e.values.push_back(x[2]);
        return e;
    };
    FitOptions o;
    o.fd_step = 0.05;  // as tribo fit's direct method on the DEM
    const FitResult tight = fit_least_squares({decay_inputs, {}, targets_of(y, 0.01, 3), m}, o);
    const int tight_calls = calls;
    calls = 0;
    o.step_tol_u = 1e-3;
    const FitResult r = fit_least_squares({decay_inputs, {}, targets_of(y, 0.01, 3), m}, o);
    BOOST_TEST(r.converged);
    BOOST_TEST(calls < tight_calls);  // it stops earlier than xtol = 1e-10 ...
    for (int j = 0; j < 3; ++j)
        // ... where the steps are below 1e-3 of a range (2 to 10 in these units) twice running,
        // and Gauss-Newton converges faster than geometrically: 1e-2 of the value is ample.
        BOOST_TEST(r.values[j] == tight.values[j], boost::test_tools::tolerance(1e-2));
    const LeaveOneOut& g3 = r.leave_one_out[3];
    BOOST_TEST(g3.group == "g3");
    BOOST_TEST(std::abs(r.values[2] - truth[2]) > 0.02);   // the full fit is pulled by g3 ...
    BOOST_TEST(std::abs(g3.values[2] - truth[2]) < 0.01);  // ... the refit without it is not
}

BOOST_AUTO_TEST_CASE(ill_posed_problems_are_refused) {
    const auto y = targets_of(decay({2.0, 1.7, 0.3}), 0.01, 5);
    BOOST_CHECK_THROW(fit_least_squares({decay_inputs, {}, {y.begin(), y.begin() + 2}, plain(decay)}), std::invalid_argument);
    BOOST_CHECK_THROW(fit_least_squares({decay_inputs, {2.0, 1.7, 5.0}, y, plain(decay)}), std::invalid_argument);  // start outside
    BOOST_CHECK_THROW(fit_least_squares({decay_inputs, {}, targets_of(decay({2.0, 1.7, 0.3}), 0.0, 5), plain(decay)}),
                      std::invalid_argument);  // no uncertainty at all
    const Model short_model = [](const std::vector<double>&) { return Evaluation{{1.0, 2.0}, {}}; };
    BOOST_CHECK_THROW(fit_least_squares({decay_inputs, {}, y, short_model}), std::runtime_error);
    // A model that fails part way (a DEM run that crashes): its own exception, through GSL's C frames untouched.
    int calls = 0;
    const Model failing = [&](const std::vector<double>& x) {
        if (++calls == 6) throw std::logic_error("run 6 failed");
        return Evaluation{decay(x), {}};
    };
    BOOST_CHECK_THROW(fit_least_squares({decay_inputs, {}, y, failing}), std::logic_error);
    BOOST_TEST(calls == 6);
    const Model nan_model = [](const std::vector<double>&) { return Evaluation{std::vector<double>(10, std::nan("")), {}}; };
    BOOST_CHECK_THROW(fit_least_squares({decay_inputs, {}, y, nan_model}), std::runtime_error);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(response_surface)

// Six outputs, each a quadratic in (x1, x2) on [1, 3] x [-2, 2].
const std::vector<InputRange> quad_inputs{{"x1", 1.0, 3.0, false}, {"x2", -2.0, 2.0, false}};
std::vector<double> quadratic(const std::vector<double>& x) {
    const double a = x[0], b = x[1];
    return {a + b, a * a - b, a * b + 1.0, b * b + 0.5 * a, 2.0 * a - a * b + b * b, a * a + b * b};
}

BOOST_AUTO_TEST_CASE(sobol_design_is_deterministic_and_fills_the_cube) {
    const auto d = sobol_design(3, 64);
    BOOST_TEST(d.size() == 64u);
    BOOST_TEST(sobol_design(3, 64) == d);
    BOOST_TEST(sobol_design(3, 8, 56).back() == d.back());  // skip passes over points of the same sequence
    // Low discrepancy: each octant of the cube gets 64 / 8 = 8 points exactly (a (t, m, s)-net).
    std::vector<int> octant(8, 0);
    for (const auto& u : d) ++octant[(u[0] >= 0.5) + 2 * (u[1] >= 0.5) + 4 * (u[2] >= 0.5)];
    for (int n : octant) BOOST_TEST(n == 8);
    BOOST_CHECK_THROW(sobol_design(41, 1), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(a_quadratic_model_is_reproduced_exactly) {
    const auto u = sobol_design(2, 12);
    std::vector<std::vector<double>> y;
    for (const auto& p : u) y.push_back(quadratic(from_unit(quad_inputs, p)));
    const QuadraticSurface s = fit_quadratic_surface(u, y);
    for (const auto& p : sobol_design(2, 20, 100)) {
        const auto exact = quadratic(from_unit(quad_inputs, p));
        const auto fitted = s.evaluate(p);
        // SVD least squares of a consistent system of order-10 numbers: rounding, 1e-12.
        for (std::size_t q = 0; q < exact.size(); ++q) BOOST_TEST(std::abs(fitted[q] - exact[q]) < 1e-12);
    }
    for (double rms : s.rms_residual) BOOST_TEST(rms < 1e-12);
    for (double loo : s.loo_rms) BOOST_TEST(loo < 1e-11);  // exact surface: a left-out point is predicted too
    BOOST_CHECK_THROW(fit_quadratic_surface({u.begin(), u.begin() + 5}, {y.begin(), y.begin() + 5}), std::invalid_argument);
}

BOOST_AUTO_TEST_CASE(a_cubic_model_shows_its_lack_of_fit_and_predicts_worse_than_it_fits) {
    // y = u^3 on [0, 1]: the best quadratic misses by up to about 0.02; the leave-one-out error
    // exceeds the in-sample one (PRESS >= SSR term by term since 0 <= h_jj < 1).
    std::vector<std::vector<double>> u, y;
    for (int j = 0; j <= 10; ++j) {
        u.push_back({j / 10.0});
        y.push_back({std::pow(j / 10.0, 3)});
    }
    const QuadraticSurface s = fit_quadratic_surface(u, y);
    BOOST_TEST(s.rms_residual[0] > 1e-3);
    BOOST_TEST(s.r_squared[0] < 1.0);
    BOOST_TEST(s.r_squared[0] > 0.99);  // a cubic on [0, 1] is nearly quadratic
    BOOST_TEST(s.loo_rms[0] > s.rms_residual[0] * std::sqrt(8.0 / 11.0));  // sqrt(SSR/n) <= loo_rms
    // Three points, three terms: each fixes the curve alone, nothing is predicted.
    const QuadraticSurface exact = fit_quadratic_surface({{0.0}, {0.5}, {1.0}}, {{0.0}, {0.125}, {1.0}});
    BOOST_TEST(std::isinf(exact.loo_rms[0]));
}

BOOST_AUTO_TEST_CASE(the_surface_method_on_a_quadratic_model_recovers_the_inputs) {
    const std::vector<double> truth{2.2, -0.7};
    int calls = 0;
    const Model counted = [&](const std::vector<double>& x) {
        ++calls;
        return Evaluation{quadratic(x), {}};
    };
    const FitProblem p{quad_inputs, {}, targets_of(quadratic(truth), 0.01, 2), counted};
    const SurfaceFit sf = fit_via_surface(p);
    // The surface is the model: the same zero-residual point as a direct fit, to the solver's tolerance.
    for (int j = 0; j < 2; ++j) BOOST_TEST(sf.fit.values[j] == truth[j], boost::test_tools::tolerance(1e-8));
    BOOST_TEST(sf.design.size() == std::size_t(3 * quadratic_terms(2)));  // 18 Sobol' points, the first the centre
    BOOST_TEST(sf.design.front() == std::vector<double>(2, 0.5));
    BOOST_TEST(sf.model_calls == int(sf.design.size()) + 1);  // and one check at the optimum
    BOOST_TEST(calls == sf.model_calls);
    for (const auto& c : sf.check) BOOST_TEST(std::abs(c.weighted) < 1e-5);  // residual 1e-7 against sigma 0.01
    const FitResult direct = fit_least_squares(p);
    for (int j = 0; j < 2; ++j) BOOST_TEST(sf.fit.std_errors[j] == direct.std_errors[j], boost::test_tools::tolerance(1e-5));
}

BOOST_AUTO_TEST_SUITE_END()
