// tribo fit's study (study/inputs/fit_study.h) on an analytic stand-in for the DEM: it recovers known
// inputs from targets generated with them, reports each case's residual and the leave-one-out
// refits, and refuses bad input naming the option or file, the key and the value.
#define BOOST_TEST_MODULE fit_study
#include <boost/test/unit_test.hpp>

#include "model/input_error.h"
#include "study/inputs/fit_study.h"
#include "study/report/paper_alternatives.h"

#include <cmath>
#include <filesystem>
#include <fstream>
#include <map>
#include <string>
#include <unistd.h>

namespace fs = std::filesystem;
namespace tt = boost::test_tools;
using tribo::study::CaseModel;
using tribo::study::FitSettings;
using tribo::study::RunFigures;

namespace {

const std::vector<std::string> cases{"ssms-ptfe", "ssms-pa66", "msss-ptfe-pvc", "msms-lpa66-sptfe"};

// A smooth stand-in: PP/PW grows with the feed and falls with the stiffness, the charge ends scale
// with the wall-area ratio; each case has its own coefficients so that the targets identify the
// three inputs. Quadratic in the unit coordinates of log(feed), the ratio and log(Y) (so the
// response surface can represent it exactly).
RunFigures stand_in(const std::string& id, const std::map<std::string, double>& v) {
    const double k = 1.0 + 0.3 * static_cast<double>(std::find(cases.begin(), cases.end(), id) - cases.begin());
    const double f = std::log(v.at("feed_rate") / 20.0) / std::log(1500.0 / 20.0);
    const double y = std::log(v.at("youngs_modulus.PTFE") / 0.3e9) / std::log(5.5e9 / 0.3e9);
    const double a = v.at("wall_area_ratio");
    RunFigures r;
    r.pw_area_rate = 1e-6;
    r.pp_over_pw = 0.05 + 0.3 * k * f - 0.1 * y + 0.05 * f * y;
    r.pp_area_rate = r.pp_over_pw * r.pw_area_rate;
    r.bulk_min_C = -1e-9 * k * a * (1.0 + 0.5 * f);
    r.bulk_max_C = -3e-9 * k * a * (1.0 - 0.2 * y);
    r.bulk_avg_C = 0.5 * (r.bulk_min_C + r.bulk_max_C);
    return r;
}

struct Scratch {
    fs::path dir = fs::temp_directory_path() / ("tribo-fit-" + std::to_string(::getpid()));
    Scratch() { fs::create_directories(dir); }
    ~Scratch() { fs::remove_all(dir); }
};

// simulation_calibration.csv rows made by the stand-in at `truth` (the ends listed unsorted, as
// the paper prints them).
std::string targets_at(const std::map<std::string, double>& truth, const std::string& extra_row = "") {
    std::string s = "# synthetic targets\ncase_id,sim_range_end_a_C,sim_range_end_b_C,pp_over_pw,pp_over_pw_ci95,source\n";
    for (const auto& id : cases) {
        const RunFigures r = stand_in(id, truth);
        char line[256];
        std::snprintf(line, sizeof line, "%s,%.17g,%.17g,%.17g,0.01,synthetic\n", id.c_str(), r.bulk_max_C, r.bulk_min_C,
                      r.pp_over_pw);
        s += line;
    }
    return s + extra_row;
}

tribo::study::Context context() {
    tribo::study::Context ctx;
    ctx.cases_dir = TRIBO_TEST_CASES_DIR;
    return ctx;
}

FitSettings settings(const std::string& targets, const std::string& method) {
    FitSettings s;
    s.targets_path = targets;
    s.inputs = {"feed_rate", "wall_area_ratio", "youngs_modulus.PTFE"};
    s.method = method;
    s.quiet = true;
    s.jobs = 1;
    return s;
}

std::string error_of(const std::function<void()>& f) {
    try {
        f();
    } catch (const tribo::InputError& e) {
        return e.what();
    }
    return "";
}

}  // namespace

BOOST_AUTO_TEST_SUITE(fit_recovers_inputs)

BOOST_AUTO_TEST_CASE(known_inputs_from_synthetic_targets) {
    Scratch scratch;
    const std::map<std::string, double> truth{{"feed_rate", 180.0}, {"wall_area_ratio", 0.45}, {"youngs_modulus.PTFE", 1.2e9}};
    const std::string path = (scratch.dir / "targets.csv").string();
    std::ofstream(path) << targets_at(truth);
    const CaseModel model = stand_in;
    for (const std::string method : {"surface", "direct"}) {
        const auto o = tribo::study::run_fit(context(), settings(path, method), model, nullptr);
        // Noise-free targets of a model the surface represents exactly (quadratic in the unit
        // coordinates; the charge ends are products of two of them): the least squares meets them
        // to the solver's tolerance; 1e-4 relative leaves room for the finite-difference Jacobian.
        for (std::size_t i = 0; i < o.fit.names.size(); ++i)
            BOOST_TEST(o.fit.values[i] == truth.at(o.fit.names[i]), tt::tolerance(1e-4));
        BOOST_TEST(o.rows.size() == cases.size());
        for (const auto& r : o.rows) {
            BOOST_TEST(r.pp_inside_ci());
            BOOST_TEST(std::abs(r.end_error(false)) < 1e-4);
            BOOST_TEST(std::abs(r.end_error(true)) < 1e-4);
        }
        // One refit per case left out; each still meets the truth (the model is consistent).
        BOOST_TEST(o.fit.leave_one_out.size() == cases.size());
        for (const auto& l : o.fit.leave_one_out)
            if (l.refitted) BOOST_TEST(l.predicted_chi2 < 1e-3);
    }
}

BOOST_AUTO_TEST_CASE(a_fixed_value_is_held_in_every_run_and_the_rest_recovered) {
    // --fixed: the stand-in's third input held at its true value, the other two fitted: they come
    // back (the same tolerance as the three-input fit); fixing a fitted input is refused by name.
    Scratch scratch;
    const std::map<std::string, double> truth{{"feed_rate", 180.0}, {"wall_area_ratio", 0.45}, {"youngs_modulus.PTFE", 1.2e9}};
    const std::string path = (scratch.dir / "targets.csv").string();
    std::ofstream(path) << targets_at(truth);
    const std::string fixed = (scratch.dir / "fixed.toml").string();
    std::ofstream(fixed) << "[inputs]\n\"youngs_modulus.PTFE\" = 1.2e9\n\"pp_kappa\" = \"paper\"\n";
    FitSettings s = settings(path, "direct");
    s.inputs = {"feed_rate", "wall_area_ratio"};
    s.fixed_file = fixed;
    const CaseModel model = stand_in;
    const auto o = tribo::study::run_fit(context(), s, model, nullptr);
    for (std::size_t i = 0; i < o.fit.names.size(); ++i) BOOST_TEST(o.fit.values[i] == truth.at(o.fit.names[i]), tt::tolerance(1e-4));
    BOOST_TEST(o.fixed.at("pp_kappa") == "paper");
    s.inputs = {"feed_rate", "youngs_modulus.PTFE"};
    const std::string e = error_of([&] { tribo::study::run_fit(context(), s, model, nullptr); });
    BOOST_TEST(e.find(fixed) != std::string::npos, e);
    BOOST_TEST(e.find("inputs.youngs_modulus.PTFE") != std::string::npos, e);
}

BOOST_AUTO_TEST_CASE(the_check_scores_the_truth_at_zero_and_a_shift_by_the_fits_weights) {
    // tribo fit --check: the targets at given values with the fit's own weights. At the values
    // that made the targets every residual is zero (round-trip of %.17g: exact); with the wall
    // ratio 10% high, the charge ends are 10% off and PP/PW is untouched (the stand-in's ratio
    // acts on the charge only), so chi^2 = sum over the ends of (0.1 end / sigma_end)^2 with
    // sigma_end = half Table 9's last printed digit, 0.005 nC / sqrt(3) (a uniform error).
    Scratch scratch;
    const std::map<std::string, double> truth{{"feed_rate", 180.0}, {"wall_area_ratio", 0.45}, {"youngs_modulus.PTFE", 1.2e9}};
    const std::string path = (scratch.dir / "targets.csv").string();
    std::ofstream(path) << targets_at(truth);
    FitSettings s = settings(path, "direct");
    s.inputs.clear();
    const CaseModel model = stand_in;
    const auto at = tribo::study::run_check(context(), s, truth, model, nullptr);
    BOOST_TEST(at.targets == 3 * cases.size());
    BOOST_TEST(at.chi2 == 0.0);
    for (const auto& r : at.rows) BOOST_TEST(r.ends_within_25pct());
    auto shifted = truth;
    shifted["wall_area_ratio"] = 1.1 * truth.at("wall_area_ratio");
    const auto off = tribo::study::run_check(context(), s, shifted, model, nullptr);
    const double sigma_end = 0.005e-9 / std::sqrt(3.0);
    double expected = 0.0;
    for (const auto& id : cases) {
        const RunFigures r = stand_in(id, truth);
        for (double end : {r.bulk_min_C, r.bulk_max_C}) expected += std::pow(0.1 * end / sigma_end, 2);
    }
    BOOST_TEST(off.chi2 == expected, tt::tolerance(1e-9));  // 1.1 x rounds in the last bits of each end
    for (const auto& r : off.rows) {
        BOOST_TEST(r.end_error(false) == -0.1, tt::tolerance(1e-9));  // negative ends 10% larger in magnitude
        BOOST_TEST(r.pp_inside_ci());
    }
    // The folders of two checks, as tribo paper tables them: sorted by chi^2, counts as computed,
    // chi^2 as written in run.toml (6 significant digits), the inputs' first comment as the label.
    const auto check_file = [&](const std::string& name, double ratio) {
        const std::string f = (scratch.dir / (name + ".toml")).string();
        std::ofstream(f) << "# " << name << " label\n[inputs]\n\"feed_rate\" = 180\n\"wall_area_ratio\" = " << ratio
                         << "\n\"youngs_modulus.PTFE\" = 1.2e9\n";
        s.check_file = f;
        s.out = (scratch.dir / "alternatives" / name).string();
        tribo::study::write_check(context(), s, model, nullptr);
    };
    check_file("shifted", 1.1 * 0.45);
    check_file("truth", 0.45);
    const auto checks = tribo::study::alternative_checks((scratch.dir / "alternatives").string());
    BOOST_REQUIRE_EQUAL(checks.size(), 2u);
    BOOST_TEST(checks[0].name == "truth");
    BOOST_TEST(checks[0].what == "truth label");
    BOOST_TEST(checks[0].chi2 == 0.0);
    BOOST_TEST(checks[0].ends_within == 4);
    BOOST_TEST(checks[1].chi2 == off.chi2, tt::tolerance(1e-5));  // written to 6 digits
    BOOST_TEST(checks[1].pp_inside == 4);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(fit_errors)

BOOST_AUTO_TEST_CASE(bad_input_is_named) {
    Scratch scratch;
    const std::map<std::string, double> truth{{"feed_rate", 100.0}, {"wall_area_ratio", 0.5}, {"youngs_modulus.PTFE", 1e9}};
    const std::string good = (scratch.dir / "good.csv").string();
    std::ofstream(good) << targets_at(truth);
    const CaseModel model = stand_in;
    // An unknown declared input.
    FitSettings s = settings(good, "surface");
    s.inputs = {"no_such_input"};
    std::string e = error_of([&] { tribo::study::run_fit(context(), s, model, nullptr); });
    BOOST_TEST(e.find("no_such_input") != std::string::npos);
    // More than four inputs.
    s.inputs = {"feed_rate", "wall_area_ratio", "youngs_modulus.PTFE", "youngs_modulus.PA66", "baffle_thickness"};
    e = error_of([&] { tribo::study::run_fit(context(), s, model, nullptr); });
    BOOST_TEST(e.find("--inputs") != std::string::npos);
    // A target naming an unknown case.
    const std::string bad = (scratch.dir / "bad.csv").string();
    std::ofstream(bad) << targets_at(truth, "no-such-case,-1e-9,-2e-9,0.2,0.01,synthetic\n");
    e = error_of([&] { tribo::study::run_fit(context(), settings(bad, "surface"), model, nullptr); });
    BOOST_TEST(e.find(bad) != std::string::npos);
    BOOST_TEST(e.find("no-such-case") != std::string::npos);
    // An unknown method.
    e = error_of([&] { tribo::study::run_fit(context(), settings(good, "guess"), model, nullptr); });
    BOOST_TEST(e.find("--method") != std::string::npos);
    BOOST_TEST(e.find("guess") != std::string::npos);
}

BOOST_AUTO_TEST_SUITE_END()
