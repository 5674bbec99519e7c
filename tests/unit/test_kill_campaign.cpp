// A kill campaign: tribo dem (with checkpoints), tribo sweep and tribo paper --fresh are killed
// (SIGKILL or SIGTERM, at times drawn from a fixed seed) over and over while writing to a folder
// that already holds a complete result. After every kill the folder is the previous complete
// result or a new complete one, equal to the uninterrupted run's (never a partial one); staging
// left by a killed writer is gone once the next run has started; and a run resumed from its
// checkpoint completes with the records of the uninterrupted run, bit for bit (our engine).
#define BOOST_TEST_MODULE kill_campaign
#include <boost/test/unit_test.hpp>
#include "tests/support/run_tribo.h"
#include "tests/support/scratch.h"

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;
namespace test = tribo::test;

namespace {

const fs::path source_cases = TRIBO_TEST_CASES_DIR;

fs::path scratch() {
    static const fs::path p = test::scratch_dir("tribo-kill-campaign");
    return p;
}

using test::read_file;

bool has(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

struct Ended {
    pid_t pid = 0;
    int exit_code = -1;  // 128 + signal if killed by one
    std::string output;
};

// tribo with `args`; if delay_s >= 0, `sig` is sent that long after the start (if it still runs).
Ended run(const std::vector<std::string>& args, double delay_s = -1.0, int sig = SIGKILL) {
    const test::Started s = test::start_tribo(args, (scratch() / "child-output.txt").string());
    const test::TriboRun r = delay_s >= 0.0 ? test::finish_tribo_after(s, delay_s, sig) : test::finish_tribo(s);
    return {static_cast<pid_t>(s.pid), r.exit_code, r.output};
}

// Staging (FOLDER.partial-PID, FOLDER.old-PID) beside `folder` not made by process `pid`.
std::vector<std::string> debris_not_of(const fs::path& folder, pid_t pid) {
    std::vector<std::string> found;
    const std::string leaf = folder.filename().string();
    for (const auto& e : fs::directory_iterator(folder.parent_path())) {
        const std::string n = e.path().filename().string();
        for (const std::string suffix : {".partial-", ".old-"})
            if (n.rfind(leaf + suffix, 0) == 0 && n.substr(leaf.size() + suffix.size()) != std::to_string(pid)) found.push_back(n);
    }
    return found;
}

// Whether the writer `e` got as far as cleaning up after the writers before it: it finished, or
// the lock's journal beside `folder` names it (the journal is begun after the cleanup). A run
// killed before that point cannot have removed anything.
bool cleaned_up(const fs::path& folder, const Ended& e) {
    return e.exit_code == 0 || has(read_file(folder.string() + ".tribo-lock"), "\npid = " + std::to_string(e.pid) + "\n");
}

// The kills of each part; the sanitizer tree (several times slower) runs a quarter of them.
#ifdef TRIBO_KILLS_SCALE
constexpr int kills_scale = TRIBO_KILLS_SCALE;
#else
constexpr int kills_scale = 1;
#endif

bool complete(const fs::path& folder) { return has(read_file(folder / ".tribo-result"), "state = \"complete\""); }

const std::vector<std::string> records = {"events.csv", "particles.csv", "contact_stats.csv", "dA_distribution.csv",
                                          "holdup.csv", "charge.txt"};

// The records of `a` and `b` are the same bytes.
void same_records(const fs::path& a, const fs::path& b, const std::string& what) {
    for (const std::string& f : records) BOOST_TEST(read_file(a / f) == read_file(b / f), what << ": " << f);
}

}  // namespace

BOOST_AUTO_TEST_SUITE(kill_campaign)

BOOST_AUTO_TEST_CASE(dem_sweep_and_paper_survive_200_kills) {
    std::mt19937 rng(20261222);  // the kill times and signals: the same campaign on every run
    std::uniform_real_distribution<double> unit(0.0, 1.0);
    const auto signal_of = [&] { return unit(rng) < 0.5 ? SIGKILL : SIGTERM; };
    int kills = 0;

    // 1. tribo dem: 20 charged PTFE spheres (under a second of wall time), checkpoints every 0.1 s.
    const fs::path c = scratch() / "case.toml";
    std::ofstream(c) << "[case]\nname = \"campaign\"\nseed = 5\nmaterials = \"" << (source_cases / "materials.toml").string()
                     << "\"\n[[species]]\nmaterial = \"PTFE\"\nradius_mm = 1.59\ncount = 20\ninitial_charge_C = -1e-12\n"
                        "[feed]\nrate_per_s = 400\n[charging]\nspecies_parameters = \""
                     << (source_cases / "paper" / "species_params.csv").string() << "\"\n";
    const fs::path ref = scratch() / "dem-ref", out = scratch() / "dem";
    const auto t0 = std::chrono::steady_clock::now();
    BOOST_TEST_REQUIRE(run({"dem", c.string(), "--out", ref.string(), "--quiet"}).exit_code == 0);
    const double wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    BOOST_TEST_REQUIRE(run({"dem", c.string(), "--out", out.string(), "--quiet"}).exit_code == 0);
    const fs::path checkpoint = out.string() + ".checkpoint";
    int checked = 0;  // kills after which the debris check applied
    for (int k = 0; k < 150 / kills_scale; ++k, ++kills) {
        const int sig = signal_of();
        const Ended e = run({"--overwrite", "dem", c.string(), "--out", out.string(), "--quiet", "--checkpoint-every-s", "0.1"},
                            unit(rng) * 1.2 * wall, sig);
        // The earlier complete result, or the new one: the same records either way.
        BOOST_TEST_REQUIRE(complete(out), "kill " << k << ": " << e.output);
        same_records(out, ref, "kill " + std::to_string(k));
        if (cleaned_up(out, e)) {
            BOOST_TEST(debris_not_of(out, e.pid).empty(), "kill " << k);
            ++checked;
        }
        if (k % 25 == 24) BOOST_TEST_MESSAGE("dem: " << k + 1 << " kills");
        if (fs::exists(checkpoint)) {
            // Resumed, the run ends as the uninterrupted one.
            const Ended r = run({"--overwrite", "dem", "--resume", out.string(), "--quiet"});
            BOOST_TEST_REQUIRE(r.exit_code == 0, "resume after kill " << k << ": " << r.output);
            same_records(out, ref, "resume after kill " + std::to_string(k));
            BOOST_TEST(!fs::exists(checkpoint));
            BOOST_TEST(debris_not_of(out, 0).empty(), "resume after kill " << k);
        }
    }

    // 2. tribo sweep: two pitches, two seeds, 6 particles per run.
    const fs::path cases = scratch() / "cases";
    fs::create_directories(cases / "sweep");
    std::string sweep_case = read_file(source_cases / "sweep" / "ptfe-3.18.toml");
    sweep_case.replace(sweep_case.find("count = 150"), 11, "count = 6");
    sweep_case.replace(sweep_case.find("../materials.toml"), 17, (source_cases / "materials.toml").string());
    sweep_case.replace(sweep_case.find("../unpublished.toml"), 19, (source_cases / "unpublished.toml").string());
    std::ofstream(cases / "sweep" / "ptfe-3.18.toml") << sweep_case;
    const fs::path sweep = scratch() / "sweep";
    const std::vector<std::string> sweep_args{"sweep", "--case", (cases / "sweep" / "ptfe-3.18.toml").string(), "--pitches", "180",
                                              "270", "--replicates", "2", "--jobs", "1", "--quiet", "--out", sweep.string()};
    const auto s0 = std::chrono::steady_clock::now();
    BOOST_TEST_REQUIRE(run(sweep_args).exit_code == 0);
    const double sweep_wall = std::chrono::duration<double>(std::chrono::steady_clock::now() - s0).count();
    const std::string sweep_ref = read_file(sweep / "sweep.txt");
    std::vector<std::string> overwrite{"--overwrite"};
    overwrite.insert(overwrite.end(), sweep_args.begin(), sweep_args.end());
    for (int k = 0; k < 35 / kills_scale; ++k, ++kills) {
        const Ended e = run(overwrite, unit(rng) * 1.2 * sweep_wall, signal_of());
        BOOST_TEST_REQUIRE(complete(sweep), "sweep kill " << k << ": " << e.output);
        BOOST_TEST(read_file(sweep / "sweep.txt") == sweep_ref, "sweep kill " << k);
        if (cleaned_up(sweep, e)) {
            BOOST_TEST(debris_not_of(sweep, e.pid).empty(), "sweep kill " << k);
            ++checked;
        }
    }

    // 3. tribo paper --fresh on a cut-down cases folder, killed during its DEM runs: never a
    // paper folder (none was complete before), and no staging of an earlier kill left.
    fs::create_directories(cases / "samples");
    fs::copy_file(source_cases / "materials.toml", cases / "materials.toml");
    fs::copy_file(source_cases / "unpublished.toml", cases / "unpublished.toml");
    fs::copy(source_cases / "paper", cases / "paper", fs::copy_options::recursive);
    std::string sample = read_file(source_cases / "samples" / "ssss-ptfe-0.794.toml");
    sample.replace(sample.find("count = 300"), 11, "count = 6");
    std::ofstream(cases / "samples" / "ssss-ptfe-0.794.toml") << sample;
    const fs::path paper = scratch() / "paper";
    for (int k = 0; k < 15 / kills_scale; ++k, ++kills) {
        const Ended e = run({"--cases", cases.string(), "paper", "--fresh", "--jobs", "1", "--quiet", "--out", paper.string()},
                            unit(rng) * 4.0, signal_of());
        BOOST_TEST(e.exit_code != 0, "paper kill " << k << ": " << e.output);
        BOOST_TEST(!fs::exists(paper), "paper kill " << k);
        if (cleaned_up(paper, e)) {
            BOOST_TEST(debris_not_of(paper, e.pid).empty(), "paper kill " << k);
            ++checked;
        }
        if (fs::exists(paper.string() + ".interrupted"))
            BOOST_TEST(has(read_file(paper.string() + ".interrupted/.tribo-result"), "state = \"interrupted\""));
    }
    BOOST_TEST(kills == 150 / kills_scale + 35 / kills_scale + 15 / kills_scale);
    // Start-up (about 0.25 s before a writer takes its lock) is a large share of these short
    // runs, so many kills land before the cleanup; at 2026-12-22 81 of 200 landed after it.
    BOOST_TEST(checked >= kills / 4, checked << " of " << kills << " kills checked for debris");
    // After the last kill, one more run to each name leaves nothing but its result (for the
    // paper, a run that is refused after its start, its inputs missing, and so writes nothing).
    BOOST_TEST(run({"--overwrite", "dem", c.string(), "--out", out.string(), "--quiet"}).exit_code == 0);
    BOOST_TEST(debris_not_of(out, 0).empty());
    BOOST_TEST(run(overwrite).exit_code == 0);
    BOOST_TEST(debris_not_of(sweep, 0).empty());
    const Ended refused = run({"--cases", cases.string(), "paper", "--quiet", "--dem-results", (scratch() / "none").string(),
                               "--out", paper.string()});
    BOOST_TEST(refused.exit_code == 2, refused.output);
    BOOST_TEST(debris_not_of(paper, 0).empty());
}

BOOST_AUTO_TEST_SUITE_END()

struct CleanUp {
    ~CleanUp() {
        std::error_code ec;
        fs::remove_all(scratch(), ec);
    }
};
BOOST_TEST_GLOBAL_FIXTURE(CleanUp);
