// `tribo sensitivity` (study/inputs/sensitivity.h) on analytic stand-ins for the DEM: the whole study
// machinery (designs, distinct runs per sample, caches, parallel evaluation, Morris analysis,
// tornado order, result tables) with an evaluator whose effects are known in closed form; the
// resume of an interrupted study; and the options refused with their names. No DEM run: every
// suite takes well under a second (they also run under AddressSanitizer).
#define BOOST_TEST_MODULE sensitivity
#include <boost/test/unit_test.hpp>

#include "model/input_error.h"
#include "study/inputs/sensitivity.h"
#include "study/inputs/tornado_figure.h"
#include "tests/support/run_tribo.h"

#include <unistd.h>

#include <atomic>
#include <cmath>
#include <filesystem>
#include <fstream>
#include <iterator>
#include <mutex>

using namespace tribo;
using namespace tribo::study;
namespace fs = std::filesystem;

namespace {

// Four inputs: a and c linear, b on a log scale, d linear and acting on nothing.
SensitivityPlan analytic_plan(bool d_acts_on_second, int r = 6, std::uint64_t seed = 3) {
    SensitivityPlan plan;
    plan.declared_path = "(analytic)";
    plan.ranges = {{"a", 0.0, 2.0, false}, {"b", 1.0, 100.0, true}, {"c", -1.0, 1.0, false}, {"d", 0.0, 1.0, false}};
    plan.units = {"m", "Pa", "-", "-"};
    plan.samples = {{"one", "", {true, true, true, true}}, {"two", "", {true, true, true, d_acts_on_second}}};
    make_designs(plan, r, 4, seed, false, 0);
    return plan;
}

// Figures linear in a and c, linear in ln b, independent of d. Sample "two" doubles every slope.
RunFigures analytic(const SensitivitySample& s, const std::map<std::string, double>& v) {
    const double g = s.name == "two" ? 2.0 : 1.0;
    RunFigures f;
    f.pw_area_rate = g * 3.0 * v.at("a");
    f.pp_area_rate = -g * 0.5 * v.at("c");
    f.pp_over_pw = g * 2.0 * std::log(v.at("b"));
    f.residence_s = 1.0;
    f.holdup = v.count("d") ? 7.0 + 0.0 * v.at("d") : 7.0;
    f.bulk_min_C = f.bulk_max_C = 0.0;
    f.bulk_avg_C = g * (v.at("a") - 4.0 * v.at("c"));
    f.wall_s = 0.5;
    return f;
}

struct CountingEvaluator {
    std::atomic<int> calls{0};
    std::atomic<bool>* stop_at_half = nullptr;
    int half = 0;
    std::mutex lock;
    std::vector<std::string> seen_keys;  // "sample:names" of what each call was given
    Evaluator get() {
        return [this](const SensitivitySample& s, const std::map<std::string, double>& v, const std::atomic<bool>*) {
            const int n = ++calls;
            {
                std::lock_guard<std::mutex> g(lock);
                std::string names;
                for (const auto& [k, x] : v) names += k;
                seen_keys.push_back(s.name + ":" + names);
            }
            if (stop_at_half && n >= half) stop_at_half->store(true);  // this run is "cut short"
            return analytic(s, v);
        };
    }
};

struct TempDir {
    fs::path path;
    explicit TempDir(const std::string& tag)
        : path(fs::temp_directory_path() / ("tribo-test-sensitivity-" + tag + "-" + std::to_string(::getpid()))) {
        fs::remove_all(path);
        fs::create_directories(path);
    }
    ~TempDir() { fs::remove_all(path); }
};

std::size_t q_of(const std::string& name) {
    const auto& n = figure_names();
    return static_cast<std::size_t>(std::find(n.begin(), n.end(), name) - n.begin());
}

}  // namespace

BOOST_AUTO_TEST_SUITE(sensitivity_effects)

// A linear effect's elementary effect is exact: mu* = |slope| (high - low) for a and c, and for
// f = s ln b on a log scale |s| ln(high/low). The relative tolerance 1e-12 covers the round-off
// of from_unit and of the difference quotient (a few ulps of O(1) values, divided by Delta = 2/3).
BOOST_AUTO_TEST_CASE(linear_effects_are_slope_times_range) {
    const SensitivityPlan plan = analytic_plan(true);
    CountingEvaluator ev;
    const SensitivityOutcome o = run_sensitivity(plan, ev.get(), "", 2, nullptr, true);
    BOOST_REQUIRE(o.complete);
    BOOST_TEST(o.runs_evaluated == o.runs_needed);
    for (std::size_t s = 0; s < 2; ++s) {
        const double g = s == 1 ? 2.0 : 1.0;
        const auto& eff = o.effects[0][s].effects;
        const auto mu_star = [&](const std::string& q, int i) { return eff[q_of(q)][i].mu_star; };
        BOOST_TEST(mu_star("pw_area_rate_m2_s", 0) == g * 3.0 * 2.0, boost::test_tools::tolerance(1e-12));
        BOOST_TEST(mu_star("pp_area_rate_m2_s", 2) == g * 0.5 * 2.0, boost::test_tools::tolerance(1e-12));
        BOOST_TEST(mu_star("pp_over_pw", 1) == g * 2.0 * std::log(100.0), boost::test_tools::tolerance(1e-12));
        BOOST_TEST(mu_star("bulk_avg_C", 0) == g * 2.0, boost::test_tools::tolerance(1e-12));
        BOOST_TEST(mu_star("bulk_avg_C", 2) == g * 8.0, boost::test_tools::tolerance(1e-12));
        // The sign survives in mu; a linear effect has no spread (sigma at round-off level).
        BOOST_TEST(eff[q_of("pp_area_rate_m2_s")][2].mu == -g * 1.0, boost::test_tools::tolerance(1e-12));
        BOOST_TEST(eff[q_of("pw_area_rate_m2_s")][0].sigma < 1e-12);
        // Inputs a figure does not depend on: the same outputs, so exactly zero.
        for (int i : {1, 2, 3}) BOOST_TEST(mu_star("pw_area_rate_m2_s", i) == 0.0);
        for (int i : {0, 1, 2, 3}) BOOST_TEST(mu_star("residence_s", i) == 0.0);
        BOOST_TEST(mu_star("bulk_avg_C", 3) == 0.0);
        for (int i = 0; i < 4; ++i) BOOST_TEST(eff[0][i].n == plan.r);
    }
}

// The tornado order and the ranking table put the acting inputs first, largest mu* first.
BOOST_AUTO_TEST_CASE(tornado_ranks_the_acting_inputs_first) {
    const SensitivityPlan plan = analytic_plan(true);
    CountingEvaluator ev;
    const SensitivityOutcome o = run_sensitivity(plan, ev.get(), "", 1, nullptr, true);
    const std::size_t q = q_of("bulk_avg_C");
    std::vector<TornadoSample> samples;
    for (std::size_t s = 0; s < 2; ++s) {
        TornadoSample t{plan.samples[s].name, {}, {}};
        for (const auto& e : o.effects[0][s].effects[q]) {
            t.mu_star.push_back(e.mu_star);
            t.ci95.push_back(e.mu_star_ci95);
        }
        samples.push_back(t);
    }
    const std::vector<int> order = tornado_order(samples, 4);
    BOOST_TEST(order[0] == 2);  // c: 8 per range
    BOOST_TEST(order[1] == 0);  // a: 2 per range
    const plots::Figure f = tornado_figure("t", "t", "y", {"a", "b", "c", "d"}, samples);
    BOOST_TEST(f.x_tick_labels.front() == "c");
    BOOST_TEST(f.x_tick_labels.at(1) == "a");
    const std::string text = ranking_text(plan, o);
    BOOST_TEST(text.find("bulk_avg_C  c 8.00e+00") != std::string::npos, text);
    const std::string effects = effects_csv(plan, o);
    BOOST_TEST(effects.find("3,one,bulk_avg_C,c,true,-8,8,") != std::string::npos, effects);
}

// The tornado plots render for every quantity (also one whose mu* are all zero).
BOOST_AUTO_TEST_CASE(tornado_figures_are_written) {
    const TempDir tmp("figures");
    const SensitivityPlan plan = analytic_plan(true, 2);
    CountingEvaluator ev;
    const SensitivityOutcome o = run_sensitivity(plan, ev.get(), "", 1, nullptr, true);
    const std::vector<std::string> written = write_tornado_figures(plan, o, tmp.path.string());
    BOOST_TEST(written.size() == figure_names().size());
    for (const std::string& name : written)
        for (const char* ext : {".png", ".svg", ".csv", ".gp"}) BOOST_TEST(fs::is_regular_file(tmp.path / (name + ext)), name + ext);
}

// An input that cannot act on a sample is left out of its runs: the points that differ only in
// it are one run, and its effect is exactly zero.
BOOST_AUTO_TEST_CASE(inputs_that_cannot_act_share_runs) {
    const SensitivityPlan plan = analytic_plan(false);
    CountingEvaluator ev;
    const SensitivityOutcome o = run_sensitivity(plan, ev.get(), "", 2, nullptr, true);
    int two_calls = 0;
    for (const std::string& k : ev.seen_keys) {
        if (k.rfind("two:", 0) == 0) {
            ++two_calls;
            BOOST_TEST(k == "two:abc");  // d not given to sample two
        }
    }
    // Each trajectory's step in d repeats the point before it: at most r k distinct for "two".
    BOOST_TEST(two_calls <= plan.r * 4);
    BOOST_TEST(o.runs_needed == ev.calls.load());
    for (std::size_t q = 0; q < figure_names().size(); ++q) BOOST_TEST(o.effects[0][1].effects[q][3].mu_star == 0.0);
}

// The check seed: a second design; a linear model's ranking does not depend on the seed (rho 1
// for quantities with distinct mu*; ties of zeros get Spearman's mid ranks in both).
BOOST_AUTO_TEST_CASE(second_seed_gives_the_same_ranking) {
    SensitivityPlan plan = analytic_plan(true);
    make_designs(plan, plan.r, 4, 3, true, 11);
    CountingEvaluator ev;
    const SensitivityOutcome o = run_sensitivity(plan, ev.get(), "", 2, nullptr, true);
    BOOST_REQUIRE(o.effects.size() == 2);
    const auto rho = seed_spearman(plan, o);
    BOOST_TEST(rho[0][q_of("bulk_avg_C")] == 1.0, boost::test_tools::tolerance(1e-12));
    BOOST_TEST(rho[1][q_of("pw_area_rate_m2_s")] == 1.0, boost::test_tools::tolerance(1e-12));
    BOOST_TEST(seed_check_csv(plan, o).find("one,bulk_avg_C,1.0000") != std::string::npos);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(sensitivity_resume)

// Stopped after about half of its runs, the study keeps the runs done (not the one cut short);
// rerun with the same cache it evaluates only the missing ones and gives identical effects (bit
// for bit: the cache stores the shortest round-trip text of every double).
BOOST_AUTO_TEST_CASE(interrupted_study_resumes_with_the_missing_runs_only) {
    const TempDir tmp("resume");
    const SensitivityPlan plan = analytic_plan(true);
    CountingEvaluator reference_ev;
    const SensitivityOutcome reference = run_sensitivity(plan, reference_ev.get(), "", 1, nullptr, true);
    const int n = reference.runs_needed;

    std::atomic<bool> stop{false};
    CountingEvaluator first_ev;
    first_ev.stop_at_half = &stop;
    first_ev.half = n / 2;
    const SensitivityOutcome first = run_sensitivity(plan, first_ev.get(), tmp.path.string(), 2, &stop, true);
    BOOST_TEST(!first.complete);
    BOOST_TEST(first.effects.empty());
    BOOST_TEST(first.runs_evaluated >= 1);
    BOOST_TEST(first.runs_evaluated < n);

    CountingEvaluator second_ev;
    const SensitivityOutcome second = run_sensitivity(plan, second_ev.get(), tmp.path.string(), 2, nullptr, true);
    BOOST_REQUIRE(second.complete);
    BOOST_TEST(second.runs_from_cache == first.runs_evaluated);
    BOOST_TEST(second_ev.calls.load() == n - first.runs_evaluated);
    BOOST_TEST(second.runs_evaluated == n - first.runs_evaluated);
    for (std::size_t s = 0; s < 2; ++s)
        for (std::size_t q = 0; q < figure_names().size(); ++q)
            for (int i = 0; i < 4; ++i) {
                const auto& a = reference.effects[0][s].effects[q][i];
                const auto& b = second.effects[0][s].effects[q][i];
                BOOST_TEST(a.mu == b.mu);
                BOOST_TEST(a.mu_star == b.mu_star);
            }
    BOOST_TEST(effects_csv(plan, reference) == effects_csv(plan, second));

    // A third run finds everything cached.
    CountingEvaluator third_ev;
    const SensitivityOutcome third = run_sensitivity(plan, third_ev.get(), tmp.path.string(), 2, nullptr, true);
    BOOST_TEST(third_ev.calls.load() == 0);
    BOOST_TEST(third.runs_from_cache == n);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(sensitivity_errors)

namespace {
void expect_option_error(const SensitivitySettings& s, const std::string& key, const std::string& value) {
    try {
        plan_sensitivity(TRIBO_TEST_CASES_DIR, s);
        BOOST_ERROR("no error for " + key + " = " + value);
    } catch (const InputError& e) {
        BOOST_TEST(e.source() == "command line");
        BOOST_TEST(e.key() == key);
        BOOST_TEST(e.value() == value);
    }
}
}  // namespace

BOOST_AUTO_TEST_CASE(bad_options_name_the_option_and_value) {
    SensitivitySettings s;
    s.samples = {"ssms-ptfe", "no-such-sample"};
    expect_option_error(s, "--samples", "no-such-sample");
    s = {};
    s.inputs = {"feed_rate", "no_such_input"};
    expect_option_error(s, "--inputs", "no_such_input");
    s.inputs = {"wall_curvature"};  // a reading: not screened
    expect_option_error(s, "--inputs", "wall_curvature");
    s = {};
    s.trajectories = 1;
    expect_option_error(s, "--trajectories", "1");
    s = {};
    s.levels = 5;
    expect_option_error(s, "--levels", "5");
    s.levels = 0;
    expect_option_error(s, "--levels", "0");
}

std::string read_file(const std::string& path) {
    std::ifstream in(path);
    return std::string(std::istreambuf_iterator<char>(in), std::istreambuf_iterator<char>());
}

// The default plan: every numeric declared input, the readings listed as not screened, and the
// inputs of materials a sample does not hold marked as not acting on it.
BOOST_AUTO_TEST_CASE(default_plan_screens_every_numeric_input) {
    const SensitivityPlan plan = plan_sensitivity(TRIBO_TEST_CASES_DIR, SensitivitySettings{});
    BOOST_TEST(plan.samples.size() == 2u);
    BOOST_TEST(plan.ranges.size() > 10u);
    BOOST_TEST((std::find(plan.not_screened.begin(), plan.not_screened.end(), "shear_dashpot") != plan.not_screened.end()));
    for (std::size_t i = 0; i < plan.ranges.size(); ++i) {
        if (plan.ranges[i].name == "youngs_modulus.PA66") {
            BOOST_TEST(!plan.samples[0].acts[i]);
            BOOST_TEST(!plan.samples[1].acts[i]);
        }
        if (plan.ranges[i].name == "youngs_modulus.PVC") {
            BOOST_TEST(!plan.samples[0].acts[i]);  // ssms-ptfe holds no PVC
            BOOST_TEST(plan.samples[1].acts[i]);
        }
        if (plan.ranges[i].name == "feed_rate") BOOST_TEST(plan.samples[0].acts[i]);
    }
    BOOST_TEST(plan.designs.at(0).points.size() == static_cast<std::size_t>(4 * (plan.ranges.size() + 1)));
    // The stream-fed samples record no hold-up count: it is left out of "all" (so the shipped
    // screening's 28 inputs, and with them its design, are still what the default plans).
    BOOST_TEST((std::find(plan.not_screened.begin(), plan.not_screened.end(), "target_holdup") != plan.not_screened.end()));
    const std::string shipped = read_file(std::string(TRIBO_TEST_CASES_DIR) + "/dem-results/sensitivity/run.toml");
    std::string names;
    for (const auto& r : plan.ranges) names += (names.empty() ? "" : ", ") + ("\"" + r.name + "\"");
    BOOST_TEST(shipped.find("inputs = [" + names + "]") != std::string::npos, names);
}

// The program refuses them with exit code 2, names them, and writes nothing.
BOOST_AUTO_TEST_CASE(program_writes_nothing_on_bad_options) {
    const TempDir tmp("cli");
    const std::string out = (tmp.path / "s").string();
    for (const std::string bad : {"--samples nope", "--inputs nope", "--trajectories 1", "--levels 3"}) {
        const test::TriboRun r = test::run_tribo("sensitivity " + bad + " --out " + out);
        BOOST_TEST(r.exit_code == 2, bad);
        BOOST_TEST(test::contains(r.output, bad.substr(0, bad.find(' '))), r.output);
        BOOST_TEST(fs::is_empty(tmp.path), bad);
    }
}

BOOST_AUTO_TEST_SUITE_END()
