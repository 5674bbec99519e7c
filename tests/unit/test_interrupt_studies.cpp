// Stopping a study that writes several parts: a signal sent once a part is on disk (polled for,
// not guessed by a delay) ends tribo with 128 + the signal, every finished part under
// OUT.interrupted (a nested study's inner result inside the outer's), no staging folder left,
// OUT itself untouched, and where the study caches runs, a rerun that uses them and ends with the
// result an uninterrupted run gives. The studies run on a cut-down copy of the cases folder (a
// few particles per run), so that each takes seconds.
#define BOOST_TEST_MODULE interrupt_studies
#include <boost/test/unit_test.hpp>
#include "tests/support/run_tribo.h"
#include "tests/support/scratch.h"

#include <chrono>
#include <cstdlib>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <functional>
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
    static const fs::path p = test::scratch_dir("tribo-interrupt");
    return p;
}

using test::read_file;

bool has(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

// `from` with every `what` replaced by `with` (which must occur).
std::string replaced(std::string text, const std::string& what, const std::string& with) {
    const auto at = text.find(what);
    BOOST_TEST_REQUIRE(at != std::string::npos, what);
    return text.replace(at, what.size(), with);
}

// A copy of the cases folder with one sample, ssss-ptfe-0.794, cut to `count` particles (with its
// neutralised no-baffle twin that dem-results adds, and their bare-tube runs) and the sweep's case
// cut to `count` particles: the folder structure and every other input as shipped.
fs::path small_cases(const std::string& name, int count) {
    const fs::path d = scratch() / name;
    fs::create_directories(d / "samples");
    fs::create_directories(d / "sweep");
    fs::copy_file(source_cases / "materials.toml", d / "materials.toml");
    fs::copy_file(source_cases / "unpublished.toml", d / "unpublished.toml");
    fs::copy(source_cases / "paper", d / "paper", fs::copy_options::recursive);
    std::ofstream(d / "samples" / "ssss-ptfe-0.794.toml")
        << replaced(read_file(source_cases / "samples" / "ssss-ptfe-0.794.toml"), "count = 300", "count = " + std::to_string(count));
    std::ofstream(d / "sweep" / "ptfe-3.18.toml")
        << replaced(read_file(source_cases / "sweep" / "ptfe-3.18.toml"), "count = 150", "count = " + std::to_string(count));
    return d;
}

// Entries of `folder`'s parent named FOLDER.partial-* or FOLDER.old-* (staging of a writer).
std::vector<std::string> staging_debris(const fs::path& folder) {
    std::vector<std::string> found;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(folder.parent_path(), ec)) {
        const std::string n = e.path().filename().string(), leaf = folder.filename().string();
        if (n.rfind(leaf + ".partial-", 0) == 0 || n.rfind(leaf + ".old-", 0) == 0) found.push_back(n);
    }
    return found;
}

// Any staging folder (NAME.partial-PID) anywhere under `root`.
std::vector<std::string> nested_staging(const fs::path& root) {
    std::vector<std::string> found;
    std::error_code ec;
    for (const auto& e : fs::recursive_directory_iterator(root, ec))
        if (has(e.path().filename().string(), ".partial-")) found.push_back(e.path().string());
    return found;
}

// The first entry of `parent` whose name starts with `prefix` (empty if none).
fs::path first_named(const fs::path& parent, const std::string& prefix) {
    std::error_code ec;
    for (const auto& e : fs::directory_iterator(parent, ec))
        if (e.path().filename().string().rfind(prefix, 0) == 0) return e.path();
    return {};
}

struct Stopped {
    bool signalled = false;  // false: the program ended before the part appeared
    int exit_code = -1;      // 128 + signal if killed by one
    std::string output;
};

// The processes whose parent is `parent` (from /proc).
std::vector<pid_t> children_of(pid_t parent) {
    std::vector<pid_t> found;
    std::error_code ec;
    for (const auto& e : fs::directory_iterator("/proc", ec)) {
        const std::string stat = read_file(e.path() / "stat");
        const auto close = stat.rfind(')');  // "pid (name) state ppid ..."
        if (close == std::string::npos) continue;
        std::istringstream rest(stat.substr(close + 1));
        char state = 0;
        long ppid = 0;
        if (rest >> state >> ppid && ppid == parent) found.push_back(static_cast<pid_t>(std::stol(e.path().filename().string())));
    }
    return found;
}

// Runs `argv` (argv[0] the program), sends `sig` as soon as `ready()` holds (polled every 20 ms;
// to the program, or with `to_children` to each process it started, as a batch scheduler
// signals every process of a job), and waits for the end. Fails the test if neither happens
// within `limit_s`.
Stopped run_until(const std::vector<std::string>& argv, const std::function<bool()>& ready, int sig, double limit_s = 240.0,
                  bool to_children = false) {
    const std::string log = (scratch() / "child-output.txt").string();
    const pid_t pid = test::start_program(argv, log).pid;
    Stopped r;
    int status = 0;
    const auto t0 = std::chrono::steady_clock::now();
    for (;;) {
        if (::waitpid(pid, &status, WNOHANG) == pid) break;
        if (!r.signalled && ready()) {
            if (to_children)
                for (const pid_t child : children_of(pid)) ::kill(child, sig);
            else
                ::kill(pid, sig);
            r.signalled = true;
        }
        if (std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() > limit_s) {
            ::kill(pid, SIGKILL);
            ::waitpid(pid, &status, 0);
            BOOST_FAIL("the program neither reached the point to stop nor ended within the limit");
        }
        std::this_thread::sleep_for(std::chrono::milliseconds(20));
    }
    r.exit_code = WIFEXITED(status) ? WEXITSTATUS(status) : 128 + WTERMSIG(status);
    r.output = read_file(log);
    return r;
}

std::vector<std::string> tribo_argv(const std::vector<std::string>& args) {
    std::vector<std::string> argv{TRIBO_EXECUTABLE};
    argv.insert(argv.end(), args.begin(), args.end());
    return argv;
}

// A run folder holds what a finished DEM run writes: the compact files dem-results keeps.
bool finished_run_folder(const fs::path& d) {
    for (const char* f : {"particles.csv", "contact_stats.csv", "dA_distribution.csv", "summary.csv", "case.toml", "run.toml"})
        if (!fs::is_regular_file(d / f)) return false;
    return true;
}

// Lines of a text without those naming wall times (which differ from run to run).
std::string without_wall_times(const std::string& text) {
    std::istringstream in(text);
    std::string line, kept;
    while (std::getline(in, line))
        if (!has(line, "wall") && !has(line, " s wall") && !has(line, "command_line")) kept += line + "\n";
    return kept;
}

// The number N of fit.txt's line "N DEM runs made by this call" (-1 if absent).
int runs_made(const std::string& fit_txt) {
    const auto at = fit_txt.find(" DEM runs made by this call");
    if (at == std::string::npos) return -1;
    const auto begin = fit_txt.rfind('\n', at);
    return std::stoi(fit_txt.substr(begin == std::string::npos ? 0 : begin + 1, at));
}

}  // namespace

BOOST_AUTO_TEST_SUITE(multi_part_studies)

BOOST_AUTO_TEST_CASE(dem_results_keeps_the_finished_stages_and_runs) {
    const fs::path cases = small_cases("cases-dem-results", 6);
    const fs::path out = scratch() / "dem-results";
    // Once the samples' comparison is on disk the samples are done and the bare tube (or the
    // sweep after it) is running: the signal lands between parts or inside a later stage.
    const Stopped r = run_until(tribo_argv({"--cases", cases.string(), "dem-results", "--out", out.string(), "--jobs", "1", "--quiet",
                                       "--no-near-field"}),
                                [&] {
                                    const fs::path staging = first_named(out.parent_path(), "dem-results.partial-");
                                    return !staging.empty() && fs::exists(staging / "samples" / "comparison.csv");
                                },
                                SIGINT);
    BOOST_TEST_REQUIRE(r.signalled, r.output);
    BOOST_TEST(r.exit_code == 128 + SIGINT, r.output);
    BOOST_TEST(!fs::exists(out));
    BOOST_TEST(staging_debris(out).empty());
    const fs::path kept = out.string() + ".interrupted";
    BOOST_TEST_REQUIRE(fs::is_directory(kept), r.output);
    BOOST_TEST(has(read_file(kept / ".tribo-result"), "state = \"interrupted\""));
    BOOST_TEST(nested_staging(kept).empty());
    BOOST_TEST(!fs::exists(kept / "raw"));  // the full run folders are never kept
    // The finished stage: the sample, its no-baffle twin and their comparison.
    BOOST_TEST(fs::exists(kept / "samples" / "comparison.csv"));
    int runs = 0;
    for (const auto& e : fs::recursive_directory_iterator(kept))
        if (e.is_directory() && fs::exists(e.path() / "summary.csv")) {
            ++runs;
            // Only finished runs are kept: a run cut short (NAME.interrupted) is not.
            BOOST_TEST(finished_run_folder(e.path()), e.path());
            BOOST_TEST(!has(e.path().filename().string(), ".interrupted"), e.path());
        }
    BOOST_TEST(runs >= 2);  // at least the two sample runs
    BOOST_TEST(has(r.output, kept.string()));  // the message says where they are
}

BOOST_AUTO_TEST_CASE(paper_fresh_keeps_its_dem_runs_inside_its_interrupted_folder) {
    const fs::path cases = small_cases("cases-paper", 6);
    const fs::path out = scratch() / "paper";
    // The DEM results are staged inside the paper's staging folder: once their samples are done,
    // SIGTERM (the bare tube is running then).
    const Stopped r = run_until(tribo_argv({"--cases", cases.string(), "paper", "--fresh", "--out", out.string(), "--jobs", "1",
                                       "--quiet"}),
                                [&] {
                                    const fs::path staging = first_named(out.parent_path(), "paper.partial-");
                                    if (staging.empty()) return false;
                                    const fs::path inner = first_named(staging, "dem-results.partial-");
                                    return !inner.empty() && fs::exists(inner / "samples" / "comparison.csv");
                                },
                                SIGTERM);
    BOOST_TEST_REQUIRE(r.signalled, r.output);
    BOOST_TEST(r.exit_code == 128 + SIGTERM, r.output);
    BOOST_TEST(!fs::exists(out));
    BOOST_TEST(staging_debris(out).empty());
    const fs::path kept = out.string() + ".interrupted";
    BOOST_TEST_REQUIRE(fs::is_directory(kept), r.output);
    BOOST_TEST(nested_staging(kept).empty());
    // The inner study's interrupted result, inside the outer's.
    const fs::path inner = kept / "dem-results.interrupted";
    BOOST_TEST_REQUIRE(fs::is_directory(inner), r.output);
    BOOST_TEST(has(read_file(inner / ".tribo-result"), "state = \"interrupted\""));
    BOOST_TEST(fs::exists(inner / "samples" / "comparison.csv"));
    for (const auto& e : fs::directory_iterator(inner / "samples"))
        if (e.is_directory()) BOOST_TEST(finished_run_folder(e.path()), e.path());
}

BOOST_AUTO_TEST_CASE(sweep_keeps_its_finished_runs) {
    const fs::path cases = small_cases("cases-sweep", 6);
    const fs::path out = scratch() / "sweep";
    const Stopped r = run_until(tribo_argv({"--cases", cases.string(), "sweep", "--pitches", "180", "270", "--replicates", "3", "--jobs",
                                       "1", "--quiet", "--out", out.string()}),
                                [&] {
                                    const fs::path staging = first_named(out.parent_path(), "sweep.partial-");
                                    return !staging.empty() && fs::exists(staging / "runs" / "pitch-180-seed-1" / "summary.csv");
                                },
                                SIGINT);
    BOOST_TEST_REQUIRE(r.signalled, r.output);
    BOOST_TEST(r.exit_code == 128 + SIGINT, r.output);
    BOOST_TEST(!fs::exists(out));
    BOOST_TEST(staging_debris(out).empty());
    const fs::path kept = out.string() + ".interrupted";
    BOOST_TEST_REQUIRE(fs::is_directory(kept), r.output);
    BOOST_TEST(nested_staging(kept).empty());
    BOOST_TEST(finished_run_folder(kept / "runs" / "pitch-180-seed-1"));
}

BOOST_AUTO_TEST_CASE(fit_resumes_from_its_cache_and_ends_as_an_uninterrupted_fit) {
    const fs::path cases = small_cases("cases-fit", 6);
    const fs::path targets = scratch() / "targets.csv";
    // A target for the one sample (made-up values: the test is of the resume, not of the fit).
    std::ofstream(targets) << "case_id,sim_range_end_a_C,sim_range_end_b_C,pp_over_pw,pp_over_pw_ci95,source\n"
                              "ssss-ptfe-0.794,-1.0e-11,-3.0e-11,0.10,0.02,test\n";
    const auto fit = [&](const fs::path& out) {
        return tribo_argv({"--cases", cases.string(), "fit", "--targets", targets.string(), "--inputs", "friction.PTFE-Aluminium",
                      "--method", "surface", "--jobs", "1", "--quiet", "--no-near-field", "--out", out.string()});
    };
    const fs::path whole = scratch() / "fit-whole", part = scratch() / "fit-part";
    const Stopped w = run_until(fit(whole), [] { return false; }, 0);
    BOOST_TEST_REQUIRE(w.exit_code == 0, w.output);
    // Once the cache holds the second run, the third is under way: SIGINT cuts it short.
    const fs::path cache = part.string() + ".cache/ssss-ptfe-0.794.cache";
    const Stopped r = run_until(fit(part),
                                [&] {
                                    std::istringstream in(read_file(cache));
                                    std::string line;
                                    int entries = 0;  // the lines after the two '#' header lines
                                    while (std::getline(in, line)) entries += !line.empty() && line[0] != '#';
                                    return entries >= 2;
                                },
                                SIGINT);
    BOOST_TEST_REQUIRE(r.signalled, r.output);
    BOOST_TEST(r.exit_code == 128 + SIGINT, r.output);
    BOOST_TEST(!fs::exists(part));
    BOOST_TEST(staging_debris(part).empty());
    BOOST_TEST(fs::exists(cache));  // the finished runs, where a rerun finds them
    const Stopped again = run_until(fit(part), [] { return false; }, 0);
    BOOST_TEST_REQUIRE(again.exit_code == 0, again.output);
    // The rerun made fewer runs than the whole fit: the cached ones were reused ...
    BOOST_TEST(runs_made(read_file(part / "fit.txt")) < runs_made(read_file(whole / "fit.txt")));
    BOOST_TEST(runs_made(read_file(part / "fit.txt")) > 0);
    // ... and, a run cut short never being cached, the fit is the uninterrupted one's to the digit.
    BOOST_TEST(without_wall_times(read_file(part / "fit.csv")) == without_wall_times(read_file(whole / "fit.csv")));
}

BOOST_AUTO_TEST_SUITE_END()

#ifdef TRIBO_MPIEXEC
BOOST_AUTO_TEST_SUITE(liggghts_signal)

namespace {

// The 30 + 30 particle MSSS PTFE/PVC sample placed above the baffle at once (the region feed) on
// a coarse baffle mesh: a LIGGGHTS run of some seconds on 2 ranks.
fs::path mpi_case() {
    static int made = 0;
    const fs::path cases = small_cases("cases-mpi-" + std::to_string(++made), 6);
    std::string text = read_file(source_cases / "samples" / "msss-ptfe-pvc.toml");
    text = replaced(text, "count = 150", "count = 30");
    text = replaced(text, "count = 150", "count = 30");
    text = replaced(text, "[feed]\n", "[feed]\nmode = \"region\"\n");
    text = replaced(text, "[charger]\n", "[charger]\nbaffle_mesh_step_deg = 6.0\n");
    const fs::path c = cases / "samples" / "msss-ptfe-pvc.toml";
    std::ofstream(c) << text;
    return c;
}

// `tribo dem` of that case on the LIGGGHTS engine under mpirun -np 2, stopped by SIGTERM once
// LIGGGHTS has run a while (its log is in the staging folder); checks what every stop must
// leave, and returns the exit code.
int stop_on_two_ranks(const std::string& name, bool to_ranks) {
    const fs::path out = scratch() / name;
    // No periodic checkpoint (one every 1000 s): a checkpoint on disk afterwards is the stop's.
    const std::vector<std::string> argv{TRIBO_MPIEXEC, "-np", "2", "--oversubscribe", TRIBO_EXECUTABLE, "dem", mpi_case().string(),
                                        "--engine", "liggghts", "--no-near-field", "--out", out.string(),
                                        "--checkpoint-every-s", "1000"};
    auto t0 = std::chrono::steady_clock::now();
    bool started = false;
    const Stopped r = run_until(argv, [&] {
        if (!started && fs::exists(first_named(out.parent_path(), name + ".partial-") / "liggghts.log"))
            started = true, t0 = std::chrono::steady_clock::now();
        return started && std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count() > 2.0;
    }, SIGTERM, 240.0, to_ranks);
    BOOST_TEST_REQUIRE(r.signalled, r.output);
    BOOST_TEST(!has(r.output, "MPI_ABORT"), r.output);
    const fs::path kept = out.string() + ".interrupted";
    BOOST_TEST_REQUIRE(fs::is_directory(kept), r.output);
    BOOST_TEST(fs::exists(kept / "summary.csv"));
    BOOST_TEST(has(read_file(kept / "run.toml"), "interrupted = true"));
    BOOST_TEST(has(read_file(kept / "run.toml"), "ranks = 2"));
    BOOST_TEST(staging_debris(out).empty());
    BOOST_TEST(!fs::exists(out));
    BOOST_TEST(fs::exists(out.string() + ".checkpoint"));
    // One message for the stop, from rank 0 (both ranks got the signal).
    std::size_t said = 0;
    for (auto at = r.output.find("tribo: interrupted"); at != std::string::npos; at = r.output.find("tribo: interrupted", at + 1))
        ++said;
    BOOST_TEST(said == 1u, r.output);
    return r.exit_code;
}

}  // namespace

// A batch scheduler signals every process of the job: each rank gets SIGTERM; they stop at one
// step, exit 143, and mpirun passes 143 on.
BOOST_AUTO_TEST_CASE(sigterm_to_every_rank_stops_them_at_one_step) {
    BOOST_TEST(stop_on_two_ranks("mpi-ranks", true) == 128 + SIGTERM);
}

// SIGTERM to mpirun: Open MPI 4.1 sends the ranks SIGCONT, waits odls_base_sigkill_timeout
// seconds (default 1), forwards SIGTERM, waits as long again and kills them. The ranks must stop
// and write within that wait; 5 s here, so that a loaded test machine meets it (the README says
// how to give a real run more). mpirun then exits with its own code for a job it ended (1).
BOOST_AUTO_TEST_CASE(sigterm_to_mpirun_stops_both_ranks_cleanly) {
    ::setenv("OMPI_MCA_odls_base_sigkill_timeout", "5", 1);
    BOOST_TEST(stop_on_two_ranks("mpi-mpirun", false) != 0);
    ::unsetenv("OMPI_MCA_odls_base_sigkill_timeout");
}

BOOST_AUTO_TEST_SUITE_END()
#endif

struct CleanUp {
    ~CleanUp() {
        std::error_code ec;
        fs::remove_all(scratch(), ec);
    }
};
BOOST_TEST_GLOBAL_FIXTURE(CleanUp);
