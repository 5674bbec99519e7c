// Runs that look fine but are not, and strings that must never reach a shell:
//   - a clogged run exits with its own code (io/exit_status.h: 4) and says so in summary.txt, with
//     the counts of summary.csv; the pitch sweep, the sensitivity study and their tables never
//     average an incomplete run (study/campaigns/sweep.h, study/inputs/sensitivity.h);
//   - `tribo reduced CASE --dem DIR` refuses a DIR holding a run of another case, and applies the
//     declared inputs that run took from an inputs file (study/core/dem_case_match.h);
//   - `tribo bench dem` runs LIGGGHTS without a shell, whatever TMPDIR holds, and removes its
//     temporary folder (io/child_process.h).
#define BOOST_TEST_MODULE run_outcome
#include <boost/test/unit_test.hpp>

#include "study/campaigns/sweep.h"
#include "study/inputs/sensitivity.h"
#include "tests/support/run_tribo.h"

#include <sys/stat.h>
#include <unistd.h>

#include <cmath>
#include <cstdlib>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

using namespace tribo;
namespace fs = std::filesystem;

namespace {

const std::string cases_dir = TRIBO_TEST_CASES_DIR;

struct TempDir {
    fs::path p;
    explicit TempDir(const std::string& tag)
        : p(fs::temp_directory_path() / ("tribo-test-outcome-" + tag + "-" + std::to_string(::getpid()))) {
        fs::remove_all(p);
        fs::create_directories(p);
    }
    ~TempDir() {
        std::error_code ec;
        fs::remove_all(p, ec);
    }
};

std::string read_file(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}

void write_file(const fs::path& p, const std::string& text) { std::ofstream(p, std::ios::binary) << text; }

// key,value rows of a summary.csv.
std::map<std::string, std::string> summary_values(const fs::path& file) {
    std::map<std::string, std::string> out;
    std::istringstream in(read_file(file));
    std::string line;
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        const auto comma = line.find(',');
        if (comma != std::string::npos) out[line.substr(0, comma)] = line.substr(comma + 1);
    }
    return out;
}

// The rows of a CSV with '#' comments, by column name.
std::vector<std::map<std::string, std::string>> csv_rows(const fs::path& file) {
    std::istringstream in(read_file(file));
    std::string line;
    std::vector<std::string> header;
    std::vector<std::map<std::string, std::string>> rows;
    auto split = [](const std::string& s) {
        std::vector<std::string> cells;
        std::string cell;
        std::istringstream c(s);
        while (std::getline(c, cell, ',')) cells.push_back(cell);
        if (!s.empty() && s.back() == ',') cells.push_back("");
        return cells;
    };
    while (std::getline(in, line)) {
        if (line.empty() || line[0] == '#') continue;
        if (header.empty()) {
            header = split(line);
            continue;
        }
        const auto cells = split(line);
        std::map<std::string, std::string> row;
        for (std::size_t k = 0; k < header.size(); ++k) row[header[k]] = k < cells.size() ? cells[k] : "";
        rows.push_back(row);
    }
    return rows;
}

// 3.18 mm PTFE spheres (6.36 mm across) fed at 1000/s into a 14 mm tube split by a 1 mm baffle:
// each half is 6.5 mm wide, barely wider than a sphere, and the spheres arriving together jam on
// the baffle (seeds 3 to 5 at 270 and 360 deg all clog, 3 to 6 of 20 leaving first). A stall
// time of 0.3 s ends the run below a second simulated.
std::string clogging_case() {
    return "[case]\nname = \"clog\"\nseed = 3\nmaterials = \"" + cases_dir +
           "/materials.toml\"\n\n[[species]]\nname = \"PTFE-3.18\"\nmaterial = \"PTFE\"\nradius_mm = 3.18\ncount = 20\n\n"
           "[charger]\npitch_angle_deg = 270\nbaffle_thickness_mm = 1.0\ntube_inner_diameter_mm = 14\n\n"
           "[feed]\nrate_per_s = 1000\ninlet_speed_m_s = 0.5\n\n[run]\nmax_time_s = 5\nstall_time_s = 0.3\n";
}

}  // namespace

BOOST_AUTO_TEST_SUITE(incomplete_runs)

// A clogged run writes its records, exits 4 (neither 0 nor 3: its physical checks may pass) and
// its summary.txt names it incomplete with the counts summary.csv holds.
BOOST_AUTO_TEST_CASE(a_clogged_run_exits_4_and_its_summary_says_so) {
    TempDir d("clog");
    write_file(d.p / "clog.toml", clogging_case());
    const auto r = test::run_tribo({"dem", (d.p / "clog.toml").string(), "--out", (d.p / "run").string(), "--quiet"},
                                   d.p.string());
    BOOST_TEST_MESSAGE(r.output);
    BOOST_TEST(r.exit_code == 4);
    auto v = summary_values(d.p / "run" / "summary.csv");
    BOOST_REQUIRE(v.count("clogged"));
    BOOST_TEST(v["clogged"] == "1");
    const int exited = std::stoi(v["particles_exited"]), inside = std::stoi(v["particles_left_inside"]);
    const int never = 20 - std::stoi(v["particles_inserted"]);
    BOOST_TEST(inside > 0);  // stuck on the baffle: the run cannot be complete
    const std::string text = read_file(d.p / "run" / "summary.txt");
    const std::string counts = std::to_string(exited) + " of 20 particles left through the bottom, " + std::to_string(inside) +
                               " still inside, " + std::to_string(never) + " never inserted";
    BOOST_TEST(test::contains(text, "RUN INCOMPLETE: clogged"));
    BOOST_TEST(test::contains(text, counts));
}

// tribo sweep on the clogging case: every run clogs, so no design has a mean, a CI or a test;
// the table counts them (runs 2, clogged 2, averaged 0) instead of averaging what left early.
BOOST_AUTO_TEST_CASE(a_sweep_never_averages_a_clogged_run) {
    TempDir d("sweep");
    write_file(d.p / "clog.toml", clogging_case());
    const auto r = test::run_tribo({"sweep", "--case", (d.p / "clog.toml").string(), "--pitches", "270", "360",
                                    "--replicates", "2", "--jobs", "1", "--quiet", "--out", (d.p / "sweep").string()},
                                   d.p.string());
    BOOST_TEST_MESSAGE(r.output);
    BOOST_REQUIRE(r.exit_code == 0);
    const auto rows = csv_rows(d.p / "sweep" / "sweep.csv");
    BOOST_REQUIRE(rows.size() == 2u);
    for (const auto& row : rows) {
        BOOST_TEST(row.at("runs") == "2");
        BOOST_TEST(row.at("clogged_runs") == "2");
        const auto averaged = row.find("runs_averaged");
        BOOST_TEST((averaged != row.end() && averaged->second == "0"));
        BOOST_TEST(row.at("pw_area_rate_mean_m2_s").empty());
        BOOST_TEST(row.at("residence_mean_s").empty());
    }
}

// The sweep's statistics over complete runs only: three complete runs with particle-wall rates
// 1, 2 and 3 um^2/s and a clogged one at 9 give the mean 2 and the 95% CI half-width
// t(0.975, 2) s / sqrt(3) = 4.302653 * 1 / sqrt(3) um^2/s. Tolerance 1e-6 relative: the CSV
// prints 7 significant digits.
BOOST_AUTO_TEST_CASE(sweep_statistics_are_over_complete_runs_only) {
    study::DesignResult d;
    d.pitch_deg = 270;
    for (double pw : {1e-6, 2e-6, 9e-6, 3e-6}) {
        records::RunSummary s;
        s.pw_area_rate_m2_s.mean = pw;
        s.pp_area_rate_m2_s.mean = 1e-7;
        s.pw_over_pp = pw / 1e-7;
        s.residence_s.mean = 0.2;
        if (pw == 9e-6) {
            s.clogged = true;
            s.incomplete = "clogged (particles inside, none left for the stall time): 55 of 150 particles left";
        }
        d.runs.push_back(s);
        d.wall_seconds.push_back(1.0);
        d.seeds.push_back(d.seeds.size() + 1);
    }
    const std::vector<study::DesignResult> designs{d};
    TempDir t("csv");
    write_file(t.p / "sweep.csv", study::sweep_csv(designs));
    const auto rows = csv_rows(t.p / "sweep.csv");
    BOOST_REQUIRE(rows.size() == 1u);
    BOOST_TEST(std::stod(rows[0].at("pw_area_rate_mean_m2_s")) == 2e-6, boost::test_tools::tolerance(1e-6));
    BOOST_TEST(std::stod(rows[0].at("pw_area_rate_ci95_m2_s")) == 4.302653 * 1e-6 / std::sqrt(3.0),
               boost::test_tools::tolerance(1e-6));
    BOOST_TEST(rows[0].at("runs_averaged") == "3");
    BOOST_TEST(rows[0].at("incomplete_runs") == "1");
    // The report lists the run left out by its seed.
    BOOST_TEST(test::contains(study::sweep_report(designs), "270 deg, seed 3: clogged"));
}

// Morris effects from complete runs only: an analytic model f = 3 a whose runs at a > 1.5 (the grid
// level a = 2 of p = 4 levels on [0, 2], steps of 4/3) are
// "clogged" and return 1e9. The elementary effects left give mu* = 3 (high - low) = 6 exactly
// (tolerance 1e-12: round-off of from_unit and the difference quotient), from fewer than r
// trajectories; the incomplete runs are counted.
BOOST_AUTO_TEST_CASE(sensitivity_effects_leave_out_incomplete_runs) {
    study::SensitivityPlan plan;
    plan.declared_path = "(analytic)";
    plan.ranges = {{"a", 0.0, 2.0, false}, {"c", -1.0, 1.0, false}};
    plan.units = {"m", "-"};
    plan.samples = {{"one", "", {true, true}}};
    study::make_designs(plan, 8, 4, 5, false, 0);
    int clogged = 0;
    const study::Evaluator eval = [&](const study::SensitivitySample&, const std::map<std::string, double>& v,
                                      const std::atomic<bool>*) {
        study::RunFigures f;
        f.pw_area_rate = 3.0 * v.at("a");
        f.pp_area_rate = f.pp_over_pw = f.residence_s = f.holdup = 1.0;
        f.bulk_min_C = f.bulk_avg_C = f.bulk_max_C = 0.0;
        if (v.at("a") > 1.5) {
            f.pw_area_rate = 1e9;  // what left before the clog: nothing to do with the input
            f.incomplete = "clogged: 3 of 150 particles left";
        }
        return f;
    };
    for (const auto& u : plan.designs[0].points) clogged += numerics::from_unit(plan.ranges[0], u[0]) > 1.5 ? 1 : 0;
    const study::SensitivityOutcome o = study::run_sensitivity(plan, eval, "", 1, nullptr, true);
    BOOST_REQUIRE(o.complete);
    BOOST_REQUIRE(clogged > 0);  // the design reaches the clogging part of the range
    BOOST_TEST(o.runs_incomplete > 0);
    BOOST_TEST(o.incomplete.size() == static_cast<std::size_t>(o.runs_incomplete));
    const auto& e = o.effects[0][0].effects[0][0];  // pw_area_rate, input a
    BOOST_TEST(e.n < plan.r);
    BOOST_TEST(e.n > 0);
    BOOST_TEST(e.mu_star == 6.0, boost::test_tools::tolerance(1e-12));
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(dem_case_match)

// The shipped 270 deg run at its case's feed, given as the DEM of that case with the pitch edited
// to 360 deg: refused (bad input, 2), naming the key and both values.
BOOST_AUTO_TEST_CASE(a_dem_folder_of_another_case_is_refused) {
    TempDir d("other");
    const fs::path run = fs::path(cases_dir) / "dem-results/samples/ssss-ptfe-1.59-baffle";
    fs::create_directories(d.p / "dem");
    for (const auto& f : fs::directory_iterator(run)) fs::copy_file(f.path(), d.p / "dem" / f.path().filename());
    std::string c = read_file(d.p / "dem" / "case.toml");
    const std::string from = "pitch_angle_deg = 270";
    BOOST_REQUIRE(c.find(from) != std::string::npos);
    c.replace(c.find(from), from.size(), "pitch_angle_deg = 360");
    write_file(d.p / "dem" / "case.toml", c);
    const auto r = test::run_tribo({"reduced", cases_dir + "/samples/ssss-ptfe-1.59.toml", "--dem", (d.p / "dem").string(),
                                    "--replicates", "2", "--interval-draws", "0"},
                                   d.p.string());
    BOOST_TEST_MESSAGE(r.output);
    BOOST_TEST(r.exit_code == 2);
    BOOST_TEST(test::contains(r.output, (d.p / "dem" / "case.toml").string()));
    BOOST_TEST(test::contains(r.output, "charger.pitch_angle_deg"));
    BOOST_TEST(test::contains(r.output, "360"));
    BOOST_TEST(test::contains(r.output, "= 270"));
}

// The calibrated run of ssss-ptfe-1.59 (its feed and wall-area inputs from tribo fit's
// calibrated_inputs.toml) given with the plain sample case: the surrogate must run with the
// inputs that run used, so its bulk charges equal, bit for bit (same seed, same inputs), those
// of a copy of the case that sets the calibrated values itself.
BOOST_AUTO_TEST_CASE(the_dem_runs_declared_inputs_are_applied) {
    TempDir d("inputs");
    const std::string dem = cases_dir + "/dem-results/calibrated/samples/ssss-ptfe-1.59-baffle";
    std::string c = read_file(cases_dir + "/samples/ssss-ptfe-1.59.toml");
    for (const char* rel : {"\"../materials.toml\"", "\"../unpublished.toml\"", "\"../paper/species_params.csv\"",
                            "\"../paper/pair_params.csv\""}) {
        const std::string from = rel;
        if (c.find(from) != std::string::npos) c.replace(c.find(from), from.size(), "\"" + cases_dir + "/" + from.substr(4));
    }
    BOOST_REQUIRE(c.find("[inputs]") == std::string::npos);
    c += "\n[inputs]\nfeed_rate = 190.464498\nwall_area_ratio = 0.475437238\nwall_area_factor_PA66 = 2.48133618\n";
    write_file(d.p / "calibrated.toml", c);
    const auto plain = test::run_tribo({"reduced", cases_dir + "/samples/ssss-ptfe-1.59.toml", "--dem", dem, "--replicates",
                                        "2", "--interval-draws", "0", "--out", (d.p / "plain").string()},
                                       d.p.string());
    BOOST_TEST_MESSAGE(plain.output);
    const auto own = test::run_tribo({"reduced", (d.p / "calibrated.toml").string(), "--dem", dem, "--replicates", "2",
                                      "--interval-draws", "0", "--out", (d.p / "own").string()},
                                     d.p.string());
    BOOST_TEST_MESSAGE(own.output);
    BOOST_REQUIRE(plain.exit_code == 0);
    BOOST_REQUIRE(own.exit_code == 0);
    const auto a = csv_rows(d.p / "plain" / "bulk.csv"), b = csv_rows(d.p / "own" / "bulk.csv");
    BOOST_REQUIRE(a.size() == 3u);
    BOOST_REQUIRE(b.size() == 3u);
    for (std::size_t k = 0; k < 3; ++k) BOOST_TEST(a[k].at("population_mean_C") == b[k].at("population_mean_C"));
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(shell_free)

// TMPDIR holding shell syntax: on a shell line `cd '$TMPDIR/...'` it would create WITNESS. A
// stand-in LIGGGHTS first in PATH prints the loop-time line the benchmark reads (so that no real
// LIGGGHTS run is needed); the benchmark must report its time, create nothing and leave TMPDIR
// as empty as it found it.
BOOST_AUTO_TEST_CASE(bench_dem_never_gives_tmpdir_to_a_shell) {
    TempDir d("bench");
    const fs::path witness = d.p / "WITNESS";
    const fs::path tmp = d.p / ("x'$(touch " + witness.string() + ")'y");
    fs::create_directories(tmp);
    const fs::path bin = d.p / "bin";
    fs::create_directories(bin);
    write_file(bin / "liggghts", "#!/bin/sh\necho 'Loop time of 1.25 on 1 procs for 40000 steps with 300 atoms'\n");
    ::chmod((bin / "liggghts").c_str(), 0755);
    const std::string old_path = std::getenv("PATH") ? std::getenv("PATH") : "";
    const char* old_tmp = std::getenv("TMPDIR");
    const std::string saved_tmp = old_tmp ? old_tmp : "";
    ::setenv("PATH", (bin.string() + ":" + old_path).c_str(), 1);
    ::setenv("TMPDIR", tmp.c_str(), 1);
    const auto r = test::run_tribo({"bench", "dem", "--workload", "charger", "--repeat", "1", "--quiet"}, d.p.string());
    ::setenv("PATH", old_path.c_str(), 1);
    if (old_tmp) ::setenv("TMPDIR", saved_tmp.c_str(), 1);
    else ::unsetenv("TMPDIR");
    BOOST_TEST_MESSAGE(r.output);
    BOOST_TEST(r.exit_code == 0);
    BOOST_TEST(!fs::exists(witness));
    BOOST_TEST(fs::is_empty(tmp));
    BOOST_TEST(test::contains(r.output, "1.25"));  // the stand-in's loop time reached the table
}

BOOST_AUTO_TEST_SUITE_END()
