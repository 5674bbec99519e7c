// tribo paper end to end: the report with every section, valid figures whose drawn data
// equal the CSV beside them, identical CSVs for the same seed, clear errors with nothing written;
// and the shipped DEM results against a fresh DEM run.
#define BOOST_TEST_MODULE paper
#include <boost/test/unit_test.hpp>

#include "input/csv_table.h"
#include "input/dem_case.h"
#include "model/input_error.h"
#include "plots/validate.h"
#include "study/campaigns/crosscheck.h"
#include "study/job/dem_job.h"
#include "study/report/paper_report.h"

#include <gsl/gsl_cdf.h>
#include <gsl/gsl_statistics_double.h>

#include <unistd.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <sstream>

using namespace tribo;
namespace fs = std::filesystem;

namespace {
study::Context context() {
    study::Context c;
    c.cases_dir = TRIBO_TEST_CASES_DIR;
    c.command_line = "test_paper";
    return c;
}
fs::path scratch(const std::string& what) {
    const fs::path p = fs::temp_directory_path() / ("tribo-paper-" + what + "-" + std::to_string(::getpid()));
    fs::remove_all(p);
    return p;
}
std::string read(const fs::path& p) {
    std::ifstream in(p);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}
study::PaperOptions quick(const fs::path& out) {
    study::PaperOptions o;
    o.out = out.string();
    o.quiet = true;
    o.replicates = 4;       // fewer than the default: the checks here are structural
    o.interval_draws = 20;
    return o;
}
}  // namespace

namespace tt = boost::test_tools;

BOOST_AUTO_TEST_SUITE(paper_report)

BOOST_AUTO_TEST_CASE(report_sections_figures_and_determinism) {
    const fs::path a = scratch("a"), b = scratch("b");
    const study::PaperSummary s = study::run_paper(quick(a), context(), nullptr);
    study::run_paper(quick(b), context(), nullptr);
    const std::string report = read(a / "report.md");
    for (const char* heading : {"## Agreement counts", "## 1. Verification", "## 2. Calibration", "## 3. The DEM charger",
                                "### 3.1 Pitch sweep", "### 3.2 Bulk charge", "## 4. The reduced models", "### 4.3 Linear-combination",
                                "### 4.5 Change in surface charge density", "### 4.6 Charge versus residence", "## 5. Feed rate"})
        BOOST_TEST(report.find(heading) != std::string::npos, "report section " << heading);
    // Every figure the report embeds exists as a valid PNG and SVG, and the data it draws equal the CSV beside it.
    int embedded = 0;
    for (std::size_t at = report.find("](figures/"); at != std::string::npos; at = report.find("](figures/", at + 1)) {
        const std::string name = report.substr(at + 10, report.find(".png)", at) - at - 10);
        ++embedded;
        const fs::path stem = a / "figures" / name;
        BOOST_TEST(plots::is_png(stem.string() + ".png"), name);
        BOOST_TEST(plots::is_svg(stem.string() + ".svg"), name);
        const auto drawn = plots::read_script_data(stem.string() + ".gp"), tabulated = plots::read_csv_data(stem.string() + ".csv");
        BOOST_TEST(!drawn.empty(), name);
        BOOST_TEST(drawn.size() == tabulated.size(), name);
        for (std::size_t r = 0; r < std::min(drawn.size(), tabulated.size()); ++r)
            for (std::size_t c = 0; c < drawn[r].size(); ++c)
                BOOST_TEST((drawn[r][c] == tabulated[r][c] || (std::isnan(drawn[r][c]) && std::isnan(tabulated[r][c]))),
                           name << " row " << r << " column " << c);
    }
    BOOST_TEST(embedded == s.figures);
    BOOST_TEST(embedded >= 20);  // plots 1-6 of the issue: 3 + 4 + 5 + 1 + 6 + 1
    // Same seed, same numbers: every CSV identical (the report itself carries wall times).
    int csvs = 0;
    for (const auto& f : fs::recursive_directory_iterator(a))
        if (f.path().extension() == ".csv") {
            ++csvs;
            BOOST_TEST(read(f.path()) == read(b / fs::relative(f.path(), a)), f.path().filename().string());
        }
    BOOST_TEST(csvs > 40);
    fs::remove_all(a);
    fs::remove_all(b);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(paper_errors)

BOOST_AUTO_TEST_CASE(unwritable_output_is_a_clear_error_and_writes_nothing) {
    // /proc refuses new entries even to root (permission bits do not stop root).
    const fs::path out = "/proc/tribo-no-such-dir/results";
    try {
        study::run_paper(quick(out), context(), nullptr);
        BOOST_FAIL("an unwritable output folder must throw");
    } catch (const std::exception& e) {
        BOOST_TEST(std::string(e.what()).find("/proc/tribo-no-such-dir") != std::string::npos, e.what());
    }
    BOOST_TEST(!fs::exists(out));
}

BOOST_AUTO_TEST_CASE(missing_statistics_file_is_a_clear_error_and_writes_nothing) {
    // A DEM-results folder whose sample lacks dA_distribution.csv: the error names that file and
    // the output folder never appears (staged, removed on the error).
    const fs::path results = scratch("results"), out = scratch("out");
    fs::copy(fs::path(TRIBO_TEST_CASES_DIR) / "dem-results", results, fs::copy_options::recursive);
    fs::remove(results / "samples" / "ssss-ptfe-1.59-baffle" / "dA_distribution.csv");
    study::PaperOptions o = quick(out);
    o.dem_results = results.string();
    try {
        study::run_paper(o, context(), nullptr);
        BOOST_FAIL("a missing statistics file must throw");
    } catch (const InputError& e) {
        BOOST_TEST(std::string(e.what()).find("ssss-ptfe-1.59-baffle/dA_distribution.csv") != std::string::npos, e.what());
    }
    BOOST_TEST(!fs::exists(out));
    for (const auto& f : fs::directory_iterator(out.parent_path()))
        BOOST_TEST(f.path().filename().string().rfind(out.filename().string() + ".", 0) != 0, "left behind: " << f.path());
    fs::remove_all(results);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(shipped_results)

BOOST_AUTO_TEST_CASE(a_fresh_dem_run_agrees_with_the_shipped_one) {
    // ssss-ptfe-1.59 again with another seed and 120 particles: per-particle means (residence,
    // particle-wall dA, exit charge of the avg set) must agree with the shipped run's within 4
    // combined standard errors. The SEs treat the particles as independent, which they nearly
    // are (particle-particle contact area is 4% of the wall's in this sample); the shorter feed
    // changes the share of start-up and wind-down, a bias well below one SE at this hold-up (6).
    model::DemCase c = input::load_dem_case(std::string(TRIBO_TEST_CASES_DIR) + "/samples/ssss-ptfe-1.59.toml");
    c.seed = 977;
    c.species[0].count = 120;
    study::DemJobOptions jo;
    jo.quiet = true;
    const study::DemJobResult fresh = study::run_dem_job(c, jo);
    const input::CsvTable shipped = input::CsvTable::load(std::string(TRIBO_TEST_CASES_DIR) +
                                                          "/dem-results/samples/ssss-ptfe-1.59-baffle/particles.csv");
    auto column = [&](const std::string& name) {
        std::vector<double> v;
        for (std::size_t k = 0; k < shipped.rows(); ++k)
            if (!shipped.text(k, "residence_s").empty()) v.push_back(shipped.number(k, name));
        return v;
    };
    std::vector<double> res_s = column("residence_s"), pw_s = column("dA_pw_m2"), q_s = column("q_exit_avg_C");
    std::vector<double> res_f, pw_f, q_f;
    const auto& avg = fresh.charges.at(1);
    BOOST_REQUIRE(avg.channel == "avg");
    for (const auto& p : fresh.run.particles) {
        if (p.t_exit < 0) continue;
        res_f.push_back(p.t_exit - p.t_insert);
        pw_f.push_back(p.area_wall);
        q_f.push_back(avg.exit_C.at(p.id));
    }
    BOOST_REQUIRE(res_f.size() > 100);
    auto agree = [](const std::vector<double>& a, const std::vector<double>& b, const char* what) {
        const double ma = gsl_stats_mean(a.data(), 1, a.size()), mb = gsl_stats_mean(b.data(), 1, b.size());
        const double se = std::sqrt(gsl_stats_variance(a.data(), 1, a.size()) / a.size() + gsl_stats_variance(b.data(), 1, b.size()) / b.size());
        BOOST_TEST(std::abs(ma - mb) <= 4.0 * se, what << ": shipped " << ma << ", fresh " << mb << ", SE " << se);
    };
    agree(res_s, res_f, "residence time");
    agree(pw_s, pw_f, "particle-wall dA per particle");
    agree(q_s, q_f, "exit charge (avg set)");
}

// The shipped cross-check (cases/dem-results/crosscheck) says what its own runs say: each series'
// mean and 95% CI half-width (Student t over seeds) recomputed from runs.csv equal the table's to
// its 10 printed digits, and every agreement follows from those numbers.
BOOST_AUTO_TEST_CASE(the_shipped_crosscheck_follows_from_its_runs) {
    const std::string dir = std::string(TRIBO_TEST_CASES_DIR) + "/dem-results/crosscheck";
    const input::CsvTable runs = input::CsvTable::load(dir + "/runs.csv");
    const std::vector<study::CrosscheckRow> rows = study::read_crosscheck_csv(dir + "/crosscheck.csv");
    const std::map<std::string, std::string> column{{"PW area rate", "pw_area_rate_m2_s"},
                                                    {"PP area rate", "pp_area_rate_m2_s"},
                                                    {"mean residence", "residence_s"},
                                                    {"mean hold-up", "holdup_mean"},
                                                    {"bulk charge (avg set)", "bulk_avg_C"}};
    BOOST_REQUIRE(!rows.empty());
    for (const study::CrosscheckRow& r : rows) {
        const std::pair<const char*, const study::SeriesMean*> series[] = {
            {"tribo", &r.tribo}, {"liggghts", &r.liggghts}, {"tribo-mesh", &r.tribo_mesh}};
        for (const auto& [engine, m] : series) {
            std::vector<double> x;
            for (std::size_t k = 0; k < runs.rows(); ++k) {
                // A case without a baffle has no mesh series: ours stands for it (study/campaigns/crosscheck.cpp).
                const bool ours_for_mesh = std::string(engine) == "tribo-mesh" && !r.baffle;
                if (runs.text(k, "case") == r.case_name && runs.text(k, "engine") == (ours_for_mesh ? "tribo" : engine))
                    x.push_back(runs.number(k, column.at(r.quantity)));
            }
            BOOST_REQUIRE(x.size() >= 2);
            const double mean = gsl_stats_mean(x.data(), 1, x.size());
            const double half = gsl_cdf_tdist_Pinv(0.975, x.size() - 1.0) * gsl_stats_sd(x.data(), 1, x.size()) / std::sqrt(x.size());
            BOOST_TEST(m->n == static_cast<int>(x.size()));
            BOOST_TEST(m->mean == mean, tt::tolerance(1e-9));  // printed with 10 significant digits
            BOOST_TEST(m->half == half, tt::tolerance(1e-9));
        }
        // The combined half-width of a difference is the root sum of squares of the two.
        BOOST_TEST(r.engines().half == std::hypot(r.tribo.half, r.liggghts.half), tt::tolerance(1e-15));
    }
}

BOOST_AUTO_TEST_SUITE_END()
