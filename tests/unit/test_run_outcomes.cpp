// The design outcomes of a run (study/job/run_outcomes.h) on synthetic records with known answers:
// mean and SD of the charge and of q/m with known masses, the bulk charge, the steady-state
// throughput and hold-up of a known exit series, the q/m overlap of two distributions (identical,
// disjoint, two Gaussians against the closed form); replicate aggregation that leaves a clogged
// run out and counts it; and `tribo sweep --no-near-field` writing the charge columns.
#define BOOST_TEST_MODULE run_outcomes
#include <boost/test/unit_test.hpp>

#include "study/campaigns/sweep.h"
#include "input/csv_table.h"
#include "input/dem_case.h"
#include "study/job/dem_job.h"
#include "study/job/run_outcomes.h"
#include "tests/support/run_tribo.h"
#include "tests/support/scratch.h"

#include <gsl/gsl_cdf.h>

#include <cmath>
#include <filesystem>
#include <numbers>

using namespace tribo;
namespace fs = std::filesystem;
using boost::test_tools::tolerance;

namespace {

const std::string cases_dir = TRIBO_TEST_CASES_DIR;

// Two species of masses 2 and 5 ug; channel "avg". A: charges -1, -2, -3 pC and one particle
// still inside; B: +2 and +6 pC.
study::RunRecords two_species_records() {
    study::RunRecords r;
    r.species = {"A-1.0", "B"};
    r.species_mass_kg = {2e-9, 5e-9};
    r.channels = {"avg"};
    const double nan = std::nan("");
    r.particles = {{0, 0.5, {-1e-12}}, {0, 0.6, {-2e-12}}, {1, 0.7, {2e-12}}, {0, 0.8, {-3e-12}},
                   {1, 0.9, {6e-12}},  {0, -1.0, {nan}}};
    return r;
}

// Twelve 1.59 mm PTFE spheres with charging (the paper's tables) through the default charger.
std::string small_charging_case() {
    return "[case]\nname = \"small charging run\"\nseed = 1\nmaterials = \"" + cases_dir +
           "/materials.toml\"\n\n[[species]]\nname = \"PTFE-1.59\"\nmaterial = \"PTFE\"\nradius_mm = 1.59\ncount = 12\n\n"
           "[charger]\npitch_angle_deg = 270\n\n[feed]\nrate_per_s = 46\n\n[charging]\nspecies_parameters = \"" +
           cases_dir + "/paper/species_params.csv\"\npair_parameters = \"" + cases_dir + "/paper/pair_params.csv\"\n\n[run]\nmax_time_s = 5\n";
}

}  // namespace

BOOST_AUTO_TEST_SUITE(run_outcomes)

// Means and SDs by hand: A's charges -1, -2, -3 pC have mean -2 and SD 1 pC; B's +2, +6 mean 4 and
// SD 2 sqrt(2) pC; q/m of A = q / 2 ug, of B = q / 5 ug. The particle still inside counts nowhere.
// Tolerance 1e-12 relative: a few roundings of sums of five numbers.
BOOST_AUTO_TEST_CASE(charge_and_charge_to_mass_with_known_masses) {
    const study::RunOutcomes o = study::run_outcomes(two_species_records());
    BOOST_REQUIRE(o.charges.size() == 1u);
    const study::ChargeOutcome& c = o.charges[0];
    BOOST_TEST(o.exited == 5);
    BOOST_TEST(c.bulk_charge_C == 2e-12, tolerance(1e-12));
    BOOST_TEST(c.charge_C.mean == 0.4e-12, tolerance(1e-12));
    BOOST_TEST(c.species_charge_C[0].mean == -2e-12, tolerance(1e-12));
    BOOST_TEST(c.species_charge_C[0].sd == 1e-12, tolerance(1e-12));
    BOOST_TEST(c.species_charge_C[1].mean == 4e-12, tolerance(1e-12));
    BOOST_TEST(c.species_charge_C[1].sd == 2.0 * std::sqrt(2.0) * 1e-12, tolerance(1e-12));
    BOOST_TEST(c.species_charge_to_mass_C_kg[0].mean == -2e-12 / 2e-9, tolerance(1e-12));
    BOOST_TEST(c.species_charge_to_mass_C_kg[0].sd == 1e-12 / 2e-9, tolerance(1e-12));
    BOOST_TEST(c.species_charge_to_mass_C_kg[1].mean == 4e-12 / 5e-9, tolerance(1e-12));
    // Bulk q/m: mean of -0.5, -1, -1.5, 0.4, 1.2 mC/kg = -0.28 mC/kg.
    BOOST_TEST(c.charge_to_mass_C_kg.mean == -0.28e-3, tolerance(1e-12));
    BOOST_TEST(c.charge_to_mass_contrast_C_kg == -1e-3 - 0.8e-3, tolerance(1e-12));
    // Every A below every B: a cut at zero separates them, overlap 0.
    BOOST_TEST(c.charge_to_mass_overlap == 0.0);
}

// 100 exits: 10 at 0.1 s spacing (the filling transient), 80 at 0.02 s (steady, 50/s), 10 at 0.1 s
// (emptying). The window drops floor(100/10) = 10 at each end, so it spans the 80 steady exits:
// 79 intervals of 0.02 s, 50/s; 1 ug each gives 50 ug/s = 0.18 g/h. The hold-up is 7 inside the
// window and 0 outside, so its steady value is 7 exactly. Tolerance 1e-9 relative: the exit
// times are sums of 0.02 s steps (round-off ~1e-15 s on spans of 1.6 s).
BOOST_AUTO_TEST_CASE(throughput_and_holdup_of_a_known_exit_series) {
    study::RunRecords r;
    r.species = {"A"};
    r.species_mass_kg = {1e-9};
    double t = 0.0;
    for (int k = 0; k < 100; ++k) {
        t += (k < 10 || k > 89) ? 0.1 : 0.02;
        r.particles.push_back({0, t, {}});
        if (k == 9) r.holdup.push_back({t - 0.05, 0});
    }
    for (double h = r.particles[10].t_exit_s; h <= r.particles[89].t_exit_s + 1e-9; h += 0.01) r.holdup.push_back({h, 7});
    r.holdup.push_back({t, 0});
    const study::RunOutcomes o = study::run_outcomes(r);
    BOOST_TEST(o.steady.exits == 79);
    BOOST_TEST(o.throughput_per_s == 50.0, tolerance(1e-9));
    BOOST_TEST(o.throughput_kg_h == 50.0 * 1e-9 * 3600.0, tolerance(1e-9));
    BOOST_TEST(o.holdup == 7.0, tolerance(1e-12));
    BOOST_TEST(o.charges.empty());  // no channels: a run without charging
}

// Identical samples: F_a = F_b everywhere, overlap 1 (a cut misclassifies half). Disjoint
// samples: D = 1, overlap 0. Both exact.
BOOST_AUTO_TEST_CASE(overlap_of_identical_and_disjoint_samples) {
    const std::vector<double> a{-3e-6, -1e-6, 0.5e-6, 2e-6, 2e-6};
    BOOST_TEST(study::distribution_overlap(a, a) == 1.0);
    BOOST_TEST(study::distribution_overlap(a, {10e-6, 11e-6, 12e-6}) == 0.0);
    BOOST_TEST(std::isnan(study::distribution_overlap(a, {})));
}

// Two Gaussians N(0, s) and N(d, s) in q/m: overlap = 1 - (2 Phi(d / 2s) - 1) = 2 Phi(-d / 2s).
// The samples are the quantiles x_i = mu + s Phi^-1((i - 1/2) / n), whose empirical distribution
// function stays within 1/(2n) of the true one everywhere; D is a difference of two such, so it
// is within 1/n of the closed form: the tolerance, 1/n absolute (n = 2000: 5e-4).
BOOST_AUTO_TEST_CASE(overlap_of_two_gaussians_against_the_closed_form) {
    const int n = 2000;
    const double s = 3e-6;  // C/kg
    for (double d : {0.5 * s, s, 2.0 * s, 4.0 * s}) {
        std::vector<double> a, b;
        for (int i = 1; i <= n; ++i) {
            const double z = gsl_cdf_ugaussian_Pinv((i - 0.5) / n);
            a.push_back(-1e-6 + s * z);
            b.push_back(-1e-6 + d + s * z);
        }
        const double closed = 2.0 * gsl_cdf_ugaussian_P(-d / (2.0 * s));
        BOOST_TEST_MESSAGE("d/s = " << d / s << ": overlap " << study::distribution_overlap(a, b) << ", closed form " << closed);
        BOOST_TEST(std::abs(study::distribution_overlap(a, b) - closed) <= 1.0 / n);
    }
}

// Three complete runs with throughput 40, 50, 60 /s and a clogged one at 5 /s: mean 50 with the
// 95% half-width t(0.975, 2) 10 / sqrt(3) over the complete runs, clog fraction 1/4; the sweep's
// outcomes CSV says the same. Tolerance 1e-6 relative: the CSV's 7 significant digits.
BOOST_AUTO_TEST_CASE(a_clogged_run_is_counted_never_averaged) {
    study::DesignResult d;
    d.pitch_deg = 270;
    for (double rate : {40.0, 50.0, 5.0, 60.0}) {
        study::RunOutcomes o;
        o.throughput_per_s = rate;
        if (rate == 5.0) {
            o.clogged = true;
            o.incomplete = "clogged (particles inside, none left for the stall time): 9 of 20 particles left";
        }
        d.outcomes.push_back(o);
    }
    const study::ReplicateOutcomes a = study::aggregate_replicates(d.outcomes);
    BOOST_TEST(a.runs == 4);
    BOOST_TEST(a.complete == 3);
    BOOST_TEST(a.clogged == 1);
    BOOST_TEST(a.clog_fraction == 0.25);
    BOOST_TEST(a.of("throughput").mean == 50.0, tolerance(1e-12));
    BOOST_TEST(a.of("throughput").half_width == 4.302653 * 10.0 / std::sqrt(3.0), tolerance(1e-6));
    const auto rows = input::CsvTable::parse(study::sweep_outcomes_csv({d}), "sweep_outcomes.csv");
    BOOST_REQUIRE(rows.rows() == 1u);
    BOOST_TEST(rows.text(0, "clogged_runs") == "1");
    BOOST_TEST(rows.text(0, "runs_averaged") == "3");
    BOOST_TEST(rows.number(0, "clog_fraction") == 0.25);
    BOOST_TEST(rows.number(0, "throughput_mean_per_s") == 50.0, tolerance(1e-6));
}

// tribo sweep --no-near-field on twelve charging 1.59 mm PTFE spheres, two pitches, two seeds:
// exit 0, case.toml records the near field off, and sweep_outcomes.csv holds the charge columns
// of every parameter set. Each complete run's 12 particles all leave, so the bulk charge is 12
// times the mean charge, and one species of one mass makes the mean q/m the mean charge over
// that mass (m = 4/3 pi r^3 rho, PTFE 2200 kg/m3 in cases/materials.toml). Tolerance 1e-5
// relative: the CSV's 7 digits on both sides.
BOOST_AUTO_TEST_CASE(tribo_sweep_writes_the_charge_columns) {
    const fs::path d = test::scratch_dir("tribo-test-run-outcomes");
    const fs::path case_file = d / "charging.toml";
    test::write_file(case_file, small_charging_case());
    const fs::path out = d / "sweep";
    const auto r = test::run_tribo({"sweep", "--case", case_file.string(), "--pitches", "270", "360", "--replicates", "2",
                                    "--jobs", "2", "--quiet", "--no-near-field", "--out", out.string()},
                                   d.string());
    BOOST_TEST_MESSAGE(r.output);
    BOOST_REQUIRE(r.exit_code == 0);
    BOOST_TEST(test::contains(test::read_file(out / "case.toml"), "near_field = false"));
    const auto rows = input::CsvTable::parse(test::read_file(out / "sweep_outcomes.csv"), "sweep_outcomes.csv");
    BOOST_REQUIRE(rows.rows() == 2u);
    const double r_m = 1.59e-3, rho = 2200.0, m = rho * 4.0 / 3.0 * std::numbers::pi * r_m * r_m * r_m;
    for (std::size_t k = 0; k < rows.rows(); ++k) {
        BOOST_TEST(rows.text(k, "runs") == "2");
        if (rows.text(k, "runs_averaged") == "0") continue;  // nothing averaged: no means to compare
        for (const std::string set : {"min", "avg", "max"}) {
            const double bulk = rows.number(k, set + "_bulk_charge_mean_C");
            const double mean = rows.number(k, set + "_mean_charge_mean_C");
            const double qm = rows.number(k, set + "_ptfe_1_59_mean_charge_to_mass_mean_C_kg");
            BOOST_TEST(bulk == 12.0 * mean, tolerance(1e-5));
            BOOST_TEST(qm == mean / m, tolerance(1e-5));
            BOOST_TEST(mean != 0.0);  // the particles charged on the way
        }
        BOOST_TEST(rows.number(k, "throughput_mean_per_s") > 0.0);
    }
    fs::remove_all(d);
}

// A run's outcomes from its result folder equal those from the job itself (the design study
// continues from folders of runs done before): particles.csv and holdup.csv keep exit times
// and charges to 10 significant digits, so each outcome agrees within 1e-7 relative (a time
// difference over the steady window, ~0.2 s, of times ~0.4 s rounded at 1e-10 relative; the
// hold-up samples, rounded at 1e-6, fall on the same side of the window's edges).
BOOST_AUTO_TEST_CASE(outcomes_from_the_result_folder_equal_the_jobs) {
    const fs::path d = test::scratch_dir("tribo-test-run-outcomes");
    const fs::path case_file = d / "folder.toml";
    test::write_file(case_file, small_charging_case());
    model::DemCase c = input::load_dem_case(case_file.string());
    c.charging.near_field = false;
    study::DemJobOptions o;
    o.quiet = true;
    o.out = (d / "folder-run").string();
    const study::DemJobResult job = study::run_dem_job(c, o);
    const auto a = study::outcome_values(study::run_outcomes(study::records_of(c, job)));
    const study::RunRecords from_folder = study::records_from_folder(c, o.out);
    const auto b = study::outcome_values(study::run_outcomes(from_folder));
    BOOST_TEST(from_folder.incomplete == job.summary.incomplete);
    BOOST_TEST(from_folder.clogged == job.run.clogged);
    BOOST_REQUIRE(a.size() == b.size());
    for (std::size_t k = 0; k < a.size(); ++k) {
        BOOST_TEST(a[k].name == b[k].name);
        BOOST_TEST_CONTEXT(a[k].name) { BOOST_TEST(a[k].value == b[k].value, tolerance(1e-7)); }
    }
    fs::remove_all(d);
}

BOOST_AUTO_TEST_SUITE_END()
