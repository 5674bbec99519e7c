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

#include "reduced/population.h"

#include <limits>

BOOST_AUTO_TEST_SUITE(population)

namespace {
SpeciesStatistics stats(double r, double wall_rate, std::vector<double> pair_rates) {
    SpeciesStatistics s;
    s.radius_m = r;
    s.residence_s = {0.12, 0.15, 0.18};
    s.wall_rate_per_s = {wall_rate};
    s.wall_dA = EmpiricalDistribution::from_samples({5e-9, 1e-8, 3e-8});
    for (double pr : pair_rates) {
        s.pair_rate_per_s.push_back({pr});
        s.pair_dA.push_back(EmpiricalDistribution::from_samples({4e-9, 8e-9}));
    }
    return s;
}
model::ChargeChannel two_species_channel() {
    model::ChargeChannel c;
    c.name = "avg";
    c.species = {model::SpeciesCharging{14.0, 8.854e-12 * -1.9e6, 2700.0, -2e-12},
                 model::SpeciesCharging{17.0, 8.854e-12 * 3.7e5, 5000.0, 5e-13}};
    c.pairs = {model::PairCharging{}, model::PairCharging{2.6, 8.854e-12 * -2.6e7},
               model::PairCharging{2.6, 8.854e-12 * 2.6e7}, model::PairCharging{}};
    return c;
}
PopulationInput feed(const std::vector<SpeciesStatistics>& sp, int n, double rate) {
    PopulationInput in;
    in.species = sp;
    for (int k = 0; k < n; ++k) {
        in.feed_species.push_back(k % static_cast<int>(sp.size()));
        in.feed_time_s.push_back(k / rate);
    }
    return in;
}
}  // namespace

BOOST_AUTO_TEST_CASE(exchanges_conserve_charge) {
    // Walls off: exchanges add to one particle what they take from the other, so the total is
    // kept up to the rounding of the two additions per exchange (a random walk: 5 sqrt(2N) eps
    // max|q|). The totals are summed in long double so that their own rounding stays far below.
    const auto in = feed({stats(1.59e-3, 100.0, {8.0, 6.0}), stats(1.59e-3, 90.0, {6.0, 8.0})}, 300, 46.0);
    const auto ch = two_species_channel();
    const PopulationResult r = run_population(in, ch, 3, /*walls_charge=*/false);
    long double before = 0.0L, after = 0.0L;
    for (std::size_t k = 0; k < in.feed_species.size(); ++k) {
        before += ch.species[in.feed_species[k]].initial_charge;
        after += r.exit_charge_C[k];
    }
    BOOST_REQUIRE(r.pair_events > 100);
    BOOST_TEST(double(std::abs(after - before)) <=
               5.0 * std::sqrt(2.0 * double(r.pair_events)) * std::numeric_limits<double>::epsilon() * r.max_abs_charge_C);
}

BOOST_AUTO_TEST_CASE(one_species_with_no_gamma_keeps_its_mean) {
    // One species, Gamma = 0, walls off, charges of both signs at entry: exchanges only spread
    // charge towards the mean, which stays where it was (to round-off: 1e-12 relative), while the
    // spread shrinks.
    PopulationInput in = feed({stats(1.59e-3, 100.0, {30.0})}, 200, 46.0);
    double mean0 = 0.0, spread0 = 0.0;
    for (int k = 0; k < 200; ++k) {
        in.initial_charge_C.push_back((k % 2 ? 1.0 : -3.0) * 1e-12);
        mean0 += in.initial_charge_C.back() / 200.0;
    }
    for (double q0 : in.initial_charge_C) spread0 = std::max(spread0, std::abs(q0 - mean0));
    model::ChargeChannel ch;
    ch.species = {model::SpeciesCharging{14.0, -1.7e-5, 2700.0, 0.0}};
    ch.pairs = {model::PairCharging{}};
    const PopulationResult r = run_population(in, ch, 5, false);
    double mean = 0.0, spread = 0.0;
    for (double q : r.exit_charge_C) mean += q / r.exit_charge_C.size();
    for (double q : r.exit_charge_C) spread = std::max(spread, std::abs(q - mean));
    BOOST_REQUIRE(r.pair_events > 100);
    BOOST_TEST(mean == mean0, tt::tolerance(1e-12));
    BOOST_TEST(spread < spread0);
}

BOOST_AUTO_TEST_CASE(wall_only_limit_matches_the_closed_form) {
    // No particle events, one residence time T, one dA: the exit charges have the closed-form mean
    // at t = T (3 standard errors) and the closed-form variance (within 4 standard errors of the
    // sample variance, se(s^2) = sqrt((m4 - s^4) / n) from the sample's fourth central moment: the
    // exit charge q* + (q0 - q*)(1-k)^N, N ~ Poisson, is far from normal, so no normal-theory bound).
    SpeciesStatistics s = stats(1.59e-3, 120.0, {});
    s.residence_s = {0.1};
    s.wall_dA = EmpiricalDistribution::from_quantiles({1e-6});
    const PopulationInput in = feed({s}, 4000, 1000.0);
    model::ChargeChannel ch;
    ch.species = {model::SpeciesCharging{14.265, 8.8541878128e-12 * -1.88e6, 2700.0, -2e-12}};
    ch.pairs = {model::PairCharging{}};
    const PopulationResult r = run_population(in, ch, 11);
    const double S = charging::sphere_surface(1.59e-3), q_sat = S * 8.8541878128e-12 * -1.88e6;
    const double k = 1.0 - std::exp(-14.265 * 1e-6 / S);
    const double mean = gsl_stats_mean(r.exit_charge_C.data(), 1, r.exit_charge_C.size());
    const double se = gsl_stats_sd(r.exit_charge_C.data(), 1, r.exit_charge_C.size()) / std::sqrt(4000.0);
    BOOST_TEST(std::abs(mean - wall_only_mean(-2e-12, q_sat, k, 120.0, 0.1)) <= 3.0 * se);
    const double var = gsl_stats_variance(r.exit_charge_C.data(), 1, r.exit_charge_C.size());
    const double var_exact = wall_only_variance(-2e-12, q_sat, k, 120.0, 0.1);
    double m4 = 0.0;
    for (double q : r.exit_charge_C) m4 += std::pow(q - mean, 4) / r.exit_charge_C.size();
    BOOST_TEST(std::abs(var - var_exact) <= 4.0 * std::sqrt((m4 - var * var) / 4000.0));
}

BOOST_AUTO_TEST_CASE(same_seed_same_charges_and_common_events_across_sets) {
    // Bit-for-bit reproducible for a seed; and two parameter sets replayed on one event draw see
    // the same residence times and event counts (common random numbers), so set differences are
    // not sampling noise.
    const auto in = feed({stats(1.59e-3, 100.0, {8.0, 6.0}), stats(0.794e-3, 90.0, {6.0, 8.0})}, 300, 46.0);
    auto ch = two_species_channel();
    const PopulationResult a = run_population(in, ch, 9), b = run_population(in, ch, 9);
    BOOST_TEST(a.exit_charge_C == b.exit_charge_C, tt::per_element());
    const PopulationEvents ev = generate_population_events(in, 9);
    auto ch2 = ch;
    for (auto& sp : ch2.species) sp.kappa_pw *= 2.0;
    const PopulationResult c = replay_population(in, ev, ch), d = replay_population(in, ev, ch2);
    BOOST_TEST(c.exit_charge_C == a.exit_charge_C, tt::per_element());
    BOOST_TEST(c.residence_s == d.residence_s, tt::per_element());
    BOOST_TEST(c.pair_events == d.pair_events);
    BOOST_TEST(c.exit_charge_C != d.exit_charge_C);
}

BOOST_AUTO_TEST_CASE(recording_does_not_change_the_charges) {
    // With exchanges: recording on a grid splits a particle's summed wall relaxation at the
    // record points, which changes only the rounding (1e-12 relative); records at tau = 0 are
    // the initial charges exactly, and after a particle's exit they are NaN.
    const auto in = feed({stats(1.59e-3, 100.0, {8.0, 6.0}), stats(1.59e-3, 90.0, {6.0, 8.0})}, 300, 46.0);
    const auto ch = two_species_channel();
    const PopulationEvents ev = generate_population_events(in, 5);
    PopulationOptions opt;
    for (int g = 0; g <= 30; ++g) opt.record_tau_s.push_back(0.007 * g);
    const PopulationResult plain = replay_population(in, ev, ch), recorded = replay_population(in, ev, ch, opt);
    BOOST_REQUIRE(plain.pair_events > 50);
    for (std::size_t k = 0; k < plain.exit_charge_C.size(); ++k) {
        BOOST_TEST(recorded.exit_charge_C[k] == plain.exit_charge_C[k], tt::tolerance(1e-12));
        BOOST_TEST(recorded.charge_at_tau_C[0][k] == ch.species[in.feed_species[k]].initial_charge);
        for (std::size_t g = 0; g < opt.record_tau_s.size(); ++g)
            BOOST_TEST(std::isnan(recorded.charge_at_tau_C[g][k]) == (opt.record_tau_s[g] > plain.residence_s[k]));
    }
}

BOOST_AUTO_TEST_CASE(particle_events_come_at_the_input_rates) {
    // Independent of the moment equations: count each particle's particle-particle events by
    // partner species and compare with rate x total residence. Same species: each event counts
    // for both particles, participations = 2 N with N ~ Poisson(lambda/2 sum T), SE = 2 sqrt(N);
    // cross species: N ~ Poisson(lambda_01 sum T_0), seen from both sides (rates balanced:
    // N_0 lambda_01 T_0 = N_1 lambda_10 T_1). 4 SE each. A slow feed leaves particles alone at
    // times, which the presence fraction must make up for.
    auto a = stats(1.59e-3, 100.0, {8.0, 6.0}), b = stats(0.794e-3, 90.0, {6.0, 12.0});
    b.residence_s = {0.12, 0.15, 0.18};
    const auto in = feed({a, b}, 3000, 20.0);
    const PopulationEvents ev = generate_population_events(in, 17);
    double T[2] = {0, 0}, parts[2][2] = {{0, 0}, {0, 0}};
    for (std::size_t k = 0; k < in.feed_species.size(); ++k) T[in.feed_species[k]] += ev.residence_s[k];
    for (const auto& e : ev.pairs) {
        const int si = in.feed_species[e.i], sj = in.feed_species[e.j];
        parts[si][sj] += 1, parts[sj][si] += 1;
    }
    BOOST_TEST_MESSAGE("presence " << ev.partner_presence[0][0] << " " << ev.partner_presence[0][1] << ", unmatched " << ev.unmatched_pair_events);
    BOOST_REQUIRE(ev.unmatched_pair_events > 50);  // the slow feed does leave particles alone
    for (int s = 0; s < 2; ++s) {
        const double expected = in.species[s].pair_rate_per_s[s][0] * T[s];
        BOOST_TEST(std::abs(parts[s][s] - expected) <= 4.0 * 2.0 * std::sqrt(expected / 2.0), "same species " << s);
    }
    const double cross = in.species[0].pair_rate_per_s[1][0] * T[0];
    BOOST_TEST(std::abs(parts[0][1] - cross) <= 4.0 * std::sqrt(cross));
    BOOST_TEST(parts[1][0] == parts[0][1]);
}

BOOST_AUTO_TEST_CASE(recorded_charges_end_at_the_exit_charge) {
    // A record point at each particle's own residence time would equal its exit charge; with a
    // grid, a record at tau <= residence is the charge at tau, and NaN after the exit. Checked
    // here: the last record before the exit lies between q0 and the exit charge for a wall-only
    // population (monotone relaxation towards q*, Eq. 16).
    SpeciesStatistics s = stats(1.59e-3, 120.0, {});
    const PopulationInput in = feed({s}, 50, 100.0);
    model::ChargeChannel ch;
    ch.species = {model::SpeciesCharging{14.265, 8.8541878128e-12 * -1.88e6, 2700.0, -2e-12}};
    ch.pairs = {model::PairCharging{}};
    PopulationOptions opt;
    for (int g = 0; g <= 20; ++g) opt.record_tau_s.push_back(0.01 * g);
    const PopulationResult r = replay_population(in, generate_population_events(in, 4), ch, opt);
    for (std::size_t k = 0; k < 50; ++k)
        for (std::size_t g = 0; g < opt.record_tau_s.size(); ++g) {
            const double q = r.charge_at_tau_C[g][k];
            if (opt.record_tau_s[g] > r.residence_s[k]) {
                BOOST_TEST(std::isnan(q));
            } else {
                BOOST_TEST(q <= -2e-12 * (1.0 - 1e-12));   // moving from q0 towards the more negative q*
                BOOST_TEST(q >= r.exit_charge_C[k] * (1.0 + 1e-12));
            }
        }
}

BOOST_AUTO_TEST_SUITE_END()

#include "input/dem_case.h"
#include "model/input_error.h"
#include "reduced/dem_statistics.h"

#include <filesystem>
#include <fstream>

BOOST_AUTO_TEST_SUITE(dem_statistics)

BOOST_AUTO_TEST_CASE(missing_or_malformed_statistics_are_clear_errors) {
    const model::DemCase c = input::load_dem_case(std::string(TRIBO_TEST_CASES_DIR) + "/samples/ssss-ptfe-1.59.toml");
    const auto dir = std::filesystem::temp_directory_path() / ("tribo-stats-" + std::to_string(::getpid()));
    std::filesystem::create_directories(dir);
    struct Cleanup {
        std::filesystem::path p;
        ~Cleanup() { std::filesystem::remove_all(p); }
    } cleanup{dir};
    try {
        read_dem_statistics(dir.string(), c);
        BOOST_FAIL("no files: must throw");
    } catch (const InputError& e) {
        BOOST_TEST(std::string(e.what()).find("particles.csv") != std::string::npos);
    }
    std::ofstream(dir / "particles.csv") << "id,species,t_insert_s,t_exit_s,residence_s,dA_pw_m2,q_exit_min_C,q_exit_avg_C,q_exit_max_C\n"
                                           "0,PTFE-1.59,0,0.1,0.1,1e-8,-1e-11,-1e-11,-1e-11\n";
    try {
        read_dem_statistics(dir.string(), c);
        BOOST_FAIL("no contact_stats.csv: must throw");
    } catch (const InputError& e) {
        BOOST_TEST(std::string(e.what()).find("contact_stats.csv") != std::string::npos);
    }
    std::ofstream(dir / "contact_stats.csv") << "species,partner,t_since_entry_lo_s,t_since_entry_hi_s,exposure_particle_s,"
                                                "events,rate_per_s\nPTFE-1.59,wall,0.0,0.02,1.0,3,-3.0\n";
    std::ofstream(dir / "dA_distribution.csv") << "species,partner,events,level,dA_m2\nPTFE-1.59,wall,3,0,1e-9\n";
    try {
        read_dem_statistics(dir.string(), c);
        BOOST_FAIL("a negative rate: must throw");
    } catch (const InputError& e) {
        BOOST_TEST(std::string(e.what()).find("contact_stats.csv") != std::string::npos);
        BOOST_TEST(std::string(e.what()).find("-3.0") != std::string::npos);
    }
    std::ofstream(dir / "contact_stats.csv") << "species,partner,t_since_entry_lo_s,t_since_entry_hi_s,exposure_particle_s,"
                                                "events,rate_per_s\nPTFE-1.59,wall,0.0,0.02,1.0,3,3.0\n";
    std::ofstream(dir / "dA_distribution.csv") << "species,partner,events,level,dA_m2\nPTFE-2,wall,3,0,1e-9\n";
    try {
        read_dem_statistics(dir.string(), c);
        BOOST_FAIL("an unknown species: must throw");
    } catch (const InputError& e) {
        BOOST_TEST(std::string(e.what()).find("dA_distribution.csv") != std::string::npos);
        BOOST_TEST(std::string(e.what()).find("PTFE-2") != std::string::npos);
    }
    // Wall events with no dA rows would silently move no charge: an error naming the file.
    std::ofstream(dir / "dA_distribution.csv") << "species,partner,events,level,dA_m2\n";
    try {
        read_dem_statistics(dir.string(), c);
        BOOST_FAIL("rates without a dA distribution: must throw");
    } catch (const InputError& e) {
        BOOST_TEST(std::string(e.what()).find("dA_distribution.csv") != std::string::npos);
        BOOST_TEST(std::string(e.what()).find("PTFE-1.59,wall") != std::string::npos);
    }
    // Bins that do not follow each other.
    std::ofstream(dir / "contact_stats.csv") << "species,partner,t_since_entry_lo_s,t_since_entry_hi_s,exposure_particle_s,"
                                                "events,rate_per_s\nPTFE-1.59,wall,0.0,0.02,1.0,3,3.0\nPTFE-1.59,wall,0.04,0.06,1.0,3,3.0\n";
    std::ofstream(dir / "dA_distribution.csv") << "species,partner,events,level,dA_m2\nPTFE-1.59,wall,3,0,1e-9\n";
    try {
        read_dem_statistics(dir.string(), c);
        BOOST_FAIL("a gap between bins: must throw");
    } catch (const InputError& e) {
        BOOST_TEST(std::string(e.what()).find("t_since_entry_lo_s") != std::string::npos);
        BOOST_TEST(std::string(e.what()).find("0.04") != std::string::npos);
    }
}

BOOST_AUTO_TEST_SUITE_END()

#include "reduced/feed_rate.h"
#include "reduced/parameter_sampling.h"

#include <gsl/gsl_rng.h>

#include <memory>

BOOST_AUTO_TEST_SUITE(feed_and_uncertainty)

BOOST_AUTO_TEST_CASE(little_law_hold_up_from_the_fitted_residence) {
    // Runs whose residence is exactly tau = a + b H: the fit recovers a and b (to round-off) and the
    // hold-up at feed F solves H = F tau(H), i.e. H = F a / (1 - F b); past F = 1/b no steady state.
    const double a = 0.14, b = 2e-3;
    std::vector<FeedRun> runs;
    for (double H : {3.0, 6.0, 14.0}) {
        FeedRun r;
        r.holdup = H;
        r.input.species.resize(1);
        r.input.feed_species = {0, 0};
        r.residence_mean_s = {a + b * H};
        r.wall_rate_per_s = {110.0 + 0.5 * H};
        r.pair_rate_per_s = {{0.3 * H}};
        runs.push_back(r);
    }
    const FeedModel m = fit_feed_model(runs);
    BOOST_TEST(m.residence_s[0].c0 == a, tt::tolerance(1e-12));
    BOOST_TEST(m.residence_s[0].c1 == b, tt::tolerance(1e-9));
    BOOST_TEST(m.pair_rate[0][0].c1 == 0.3, tt::tolerance(1e-12));
    const double F = 107.0, H = holdup_at_feed(m, F);
    BOOST_TEST(H == F * a / (1.0 - F * b), tt::tolerance(1e-12));
    BOOST_TEST(H == F * m.residence_s[0].at(H), tt::tolerance(1e-12));
    BOOST_TEST(std::isnan(holdup_at_feed(m, 1.0 / b + 1.0)));
}

BOOST_AUTO_TEST_CASE(parameter_draws_respect_the_confidence_bounds) {
    // A split normal with each bound at 1.96 sigma: 2.5% of draws fall below the lower bound and
    // 2.5% above the upper (asymmetric sides). 20000 draws: binomial SD sqrt(p(1-p)/n) = 1.1e-3,
    // bound 4 SD. Equal bounds reproduce the avg set exactly.
    auto one = [](double k_pw, double sig) {
        model::ChargeChannel c;
        c.species = {model::SpeciesCharging{k_pw, sig, 2700.0, -2e-12}};
        c.pairs = {model::PairCharging{}};
        return c;
    };
    const auto lo = one(9.805, -1.11e-5), avg = one(14.265, -1.66e-5), hi = one(19.656, -2.22e-5);
    std::unique_ptr<gsl_rng, void (*)(gsl_rng*)> rng(gsl_rng_alloc(gsl_rng_mt19937), gsl_rng_free);
    gsl_rng_set(rng.get(), 21);
    int below = 0, above = 0, sig_beyond = 0;
    const int n = 20000;
    for (int k = 0; k < n; ++k) {
        const auto c = sample_parameter_set(lo, avg, hi, rng.get());
        below += c.species[0].kappa_pw < 9.805;
        above += c.species[0].kappa_pw > 19.656;
        sig_beyond += c.species[0].sigma_sat_pw < -2.22e-5;
    }
    const double tol = 4.0 * std::sqrt(0.025 * 0.975 / n);
    BOOST_TEST(std::abs(below / double(n) - 0.025) <= tol);
    BOOST_TEST(std::abs(above / double(n) - 0.025) <= tol);
    BOOST_TEST(std::abs(sig_beyond / double(n) - 0.025) <= tol);
    const auto same = sample_parameter_set(avg, avg, avg, rng.get());
    BOOST_TEST(same.species[0].kappa_pw == avg.species[0].kappa_pw);
    BOOST_TEST(same.species[0].sigma_sat_pw == avg.species[0].sigma_sat_pw);
}

BOOST_AUTO_TEST_SUITE_END()

#include "reduced/exchange_moments.h"

BOOST_AUTO_TEST_SUITE(exchange_moment_equations)
using population::stats;
using population::feed;
using population::two_species_channel;

BOOST_AUTO_TEST_CASE(wall_only_limit_is_the_closed_form) {
    // No particle events and one dA: the moment equations are exact, so they must reproduce
    // the closed-form mean and variance of reduced/wall_only.h at every age (CVODE rtol 1e-10; the
    // quantile-midpoint expectation is exact for a point mass: 1e-8 relative).
    SpeciesStatistics s = stats(1.59e-3, 120.0, {});
    s.wall_dA = EmpiricalDistribution::from_quantiles({1e-6});
    s.residence_s = {0.1};
    const PopulationInput in = feed({s}, 100, 100.0);
    model::ChargeChannel ch;
    ch.species = {model::SpeciesCharging{14.265, 8.8541878128e-12 * -1.88e6, 2700.0, -2e-12}};
    ch.pairs = {model::PairCharging{}};
    const ExchangeMoments m = exchange_moments(in, ch, 51);
    const double S = charging::sphere_surface(1.59e-3), q_sat = S * 8.8541878128e-12 * -1.88e6;
    const double k = 1.0 - std::exp(-14.265 * 1e-6 / S);
    for (std::size_t g = 0; g < m.species[0].tau_s.size(); g += 10) {
        const double t = m.species[0].tau_s[g];
        BOOST_TEST(m.species[0].mean_C[g] == wall_only_mean(-2e-12, q_sat, k, 120.0, t), tt::tolerance(1e-8));
        if (t > 0) BOOST_TEST(m.species[0].variance_C2[g] == wall_only_variance(-2e-12, q_sat, k, 120.0, t), tt::tolerance(1e-6));
    }
}

BOOST_AUTO_TEST_CASE(with_exchanges_the_mean_field_matches_the_monte_carlo) {
    // Two species with particle-particle exchanges (Gamma != 0): the moment equations' mean exit
    // charge per species against the Monte Carlo's over 2000 particles x 4 seeds, within 4
    // standard errors of the Monte Carlo plus an allowance for the mean-field closure (the
    // partner's charge taken independent of the particle's own, partners at steady feeding),
    // whose error has no closed form: 2% of the exchange-driven part of the charge.
    const auto in = feed({stats(1.59e-3, 100.0, {8.0, 6.0}), stats(1.59e-3, 90.0, {6.0, 8.0})}, 2000, 46.0);
    const auto ch = two_species_channel();
    const ExchangeMoments m = exchange_moments(in, ch);
    auto walls_only = in;
    for (auto& s : walls_only.species) s.pair_rate_per_s.clear();
    const ExchangeMoments w = exchange_moments(walls_only, ch);
    for (std::size_t s = 0; s < 2; ++s) {
        std::vector<double> exits;
        for (std::uint64_t seed = 1; seed <= 4; ++seed) {
            const PopulationResult r = run_population(in, ch, seed);
            for (std::size_t k = 0; k < r.exit_charge_C.size(); ++k)
                if (in.feed_species[k] == int(s)) exits.push_back(r.exit_charge_C[k]);
        }
        const double mc = gsl_stats_mean(exits.data(), 1, exits.size());
        const double se = gsl_stats_sd(exits.data(), 1, exits.size()) / std::sqrt(double(exits.size()));
        const double exchange_part = std::abs(m.exit_mean_C[s] - w.exit_mean_C[s]);
        BOOST_TEST_MESSAGE("species " << s << ": moments " << m.exit_mean_C[s] << ", Monte Carlo " << mc << " +- " << se
                                      << ", exchange part " << exchange_part);
        BOOST_TEST(exchange_part > 10.0 * se);  // the exchanges matter here, so the check has teeth
        BOOST_TEST(std::abs(m.exit_mean_C[s] - mc) <= 4.0 * se + 0.02 * exchange_part);
    }
}

BOOST_AUTO_TEST_SUITE_END()
