// Result folders under attack: cleanup that removes only tribo's own staging of a writer that is
// gone, one writer per destination name for the whole run, staging names that are never followed
// through a planted link, and kills at random moments that leave the destination absent, the
// previous complete result or the new one, and no debris once the next run is done.
#define BOOST_TEST_MODULE result_folders
#include <boost/test/unit_test.hpp>
#include "tests/support/run_tribo.h"
#include "tests/support/scratch.h"

#include "io/destination_lock.h"
#include "io/result_folder.h"
#include "io/table.h"
#include "model/input_error.h"

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <random>
#include <sstream>
#include <string>
#include <thread>
#include <vector>
#include <unistd.h>

namespace fs = std::filesystem;
using namespace tribo;

namespace {

const std::string cases_dir = TRIBO_TEST_CASES_DIR;

fs::path scratch() {
    static const fs::path p = test::scratch_dir("tribo-result-folders");
    return p;
}

std::string write_file(const fs::path& p, const std::string& text) {
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
}

using test::read_file;

bool has(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

// A case of `count` PTFE spheres fed at `rate` per second (6 at 500/s: well under a second).
std::string small_case(const std::string& name, int count = 6, const std::string& rate = "500", const std::string& extra = "") {
    return write_file(scratch() / (name + ".toml"),
                      "[case]\nname = \"small\"\nseed = 3\nmaterials = \"" + cases_dir + "/materials.toml\"\n" +
                          "[[species]]\nmaterial = \"PTFE\"\nradius_mm = 1.59\ncount = " + std::to_string(count) + "\n" +
                          "[feed]\nrate_per_s = " + rate + "\n" + extra);
}

test::TriboRun run(const std::vector<std::string>& args) { return test::run_tribo(args, scratch().string()); }

// Everything beside `folder` that a writer to it may leave: staging, moved-aside and refused
// results, temporary files and the lock.
std::vector<std::string> debris(const fs::path& folder) {
    std::vector<std::string> found;
    const std::string leaf = folder.filename().string();
    for (const auto& e : fs::directory_iterator(folder.parent_path())) {
        const std::string n = e.path().filename().string();
        for (const std::string pattern : {".partial-", ".old-", ".tmp-", ".tribo-lock", ".new-"})
            if (n.rfind(leaf + ".", 0) == 0 && has(n, pattern)) found.push_back(n);
    }
    return found;
}

// A folder as tribo marks it, with a state of `state`.
void mark(const fs::path& folder, const std::string& state, const std::string& extra = "") {
    fs::create_directories(folder);
    write_file(folder / ".tribo-result",
               "# tribo result folder: written by tribo, replaced by tribo only with --overwrite\nrun_id = \"x\"\nstate = \"" +
                   state + "\"\n" + extra);
}

}  // namespace

BOOST_AUTO_TEST_SUITE(cleanup_is_by_state_and_writer)

BOOST_AUTO_TEST_CASE(complete_results_named_like_staging_folders_are_never_touched) {
    // The tester's commands: results the user named exp.partial-2024 and exp.old-2023, then exp.
    const std::string c = small_case("cleanup");
    const fs::path exp = scratch() / "exp", partial = scratch() / "exp.partial-2024", old = scratch() / "exp.old-2023";
    BOOST_TEST_REQUIRE(run({"dem", c, "--out", partial.string(), "--quiet"}).exit_code == 0);
    BOOST_TEST_REQUIRE(run({"dem", c, "--out", old.string(), "--quiet"}).exit_code == 0);
    const std::string partial_result = read_file(partial / "particles.csv"), old_result = read_file(old / "particles.csv");
    // And one named after a process that is gone (pid 999999999 does not exist).
    const fs::path dead = scratch() / "exp.partial-999999999";
    BOOST_TEST_REQUIRE(run({"dem", c, "--out", dead.string(), "--quiet"}).exit_code == 0);
    const test::TriboRun r = run({"dem", c, "--out", exp.string(), "--quiet"});
    BOOST_TEST_REQUIRE(r.exit_code == 0, r.output);
    BOOST_TEST(read_file(partial / "particles.csv") == partial_result);
    BOOST_TEST(read_file(old / "particles.csv") == old_result);
    BOOST_TEST(fs::exists(dead / "particles.csv"));
    BOOST_TEST(io::holds_result_marker(exp));
}

BOOST_AUTO_TEST_CASE(a_dead_writers_staging_and_temporary_files_are_removed_and_nothing_else) {
    const fs::path out = scratch() / "dead";
    // Staging of a process that is gone, as this version marks it (pid and start time) ...
    mark(scratch() / "dead.partial-999999997", "staging", "pid = 999999997\nstarted = \"1\"\n");
    write_file(scratch() / "dead.partial-999999997" / "particles.csv", "half");
    // ... an interrupted result and a staging-named folder marked by another pid than its name's ...
    mark(scratch() / "dead.partial-999999996", "interrupted");
    mark(scratch() / "dead.partial-999999995", "staging", "pid = 1\n");
    // ... a checkpoint write cut short, and a file of the user's with a similar name.
    write_file(scratch() / "dead.checkpoint.tmp-999999994", "half a checkpoint");
    write_file(scratch() / "dead.notes.tmp-draft", "mine");
    const test::TriboRun r = run({"dem", small_case("dead"), "--out", out.string(), "--quiet"});
    BOOST_TEST_REQUIRE(r.exit_code == 0, r.output);
    BOOST_TEST(!fs::exists(scratch() / "dead.partial-999999997"));
    BOOST_TEST(!fs::exists(scratch() / "dead.checkpoint.tmp-999999994"));
    BOOST_TEST(fs::exists(scratch() / "dead.partial-999999996"));  // interrupted: kept
    BOOST_TEST(fs::exists(scratch() / "dead.partial-999999995"));  // not that process's staging: kept
    BOOST_TEST(fs::exists(scratch() / "dead.notes.tmp-draft"));
}

BOOST_AUTO_TEST_CASE(the_lock_journal_of_a_killed_writer_names_what_was_its_own) {
    // A writer killed while removing the result it displaced: that folder holds the old result's
    // marker (another run id, state complete), so only the journal says it is debris.
    const fs::path out = scratch() / "journal";
    const std::string c = small_case("journal");
    BOOST_TEST_REQUIRE(run({"dem", c, "--out", out.string(), "--quiet"}).exit_code == 0);
    mark(scratch() / "journal.partial-999999993", "complete");
    write_file(io::DestinationLock::lock_path(out),
               "# tribo lock: the writer of this result folder and the folders it made\nrun_id = y\npid = 999999993\n"
               "started = 1\nstaging = journal.partial-999999993\ndisplaced = journal.partial-999999993\n"
               "staging = ../elsewhere\n");
    fs::create_directories(scratch() / "elsewhere");
    const test::TriboRun r = run({"dem", c, "--out", out.string(), "--quiet", "--overwrite"});
    BOOST_TEST_REQUIRE(r.exit_code == 0, r.output);
    BOOST_TEST(debris(out).empty());
    BOOST_TEST(fs::exists(scratch() / "elsewhere"));  // a journal names siblings only
    // A displaced result whose replacement never arrived goes back to its name.
    fs::rename(out, scratch() / "journal.old-999999992");
    write_file(io::DestinationLock::lock_path(out),
               "# tribo lock: the writer of this result folder and the folders it made\nrun_id = z\npid = 999999992\n"
               "started = 1\ndisplaced = journal.old-999999992\n");
    const test::TriboRun again = run({"dem", c, "--out", out.string(), "--quiet"});
    BOOST_TEST(again.exit_code == 2, again.output);  // restored, so it is a complete result again
    BOOST_TEST(has(again.output, "--overwrite"));
    BOOST_TEST(fs::exists(out / "particles.csv"));
    BOOST_TEST(debris(out).empty());
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(one_writer_per_destination)

BOOST_AUTO_TEST_CASE(a_second_writer_is_refused_at_once_and_the_first_result_stands) {
    const fs::path out = scratch() / "D";
    // 300 spheres at 46/s: tens of seconds of work, still running when the second writer starts.
    const test::Started first = test::start_tribo(
        {"dem", small_case("slow", 300, "46", "[run]\nmax_time_s = 200\n"), "--out", out.string(), "--quiet"},
        (scratch() / "first.log").string());
    std::this_thread::sleep_for(std::chrono::milliseconds(500));
    const test::TriboRun second = run({"dem", small_case("short"), "--out", out.string(), "--quiet"});
    BOOST_TEST(second.exit_code == 2, second.output);
    BOOST_TEST(has(second.output, "another tribo run"), second.output);
    BOOST_TEST(!fs::exists(out));  // the second wrote nothing
    // Even with --overwrite, and for tribo paper on the same name.
    BOOST_TEST(run({"dem", small_case("short"), "--out", out.string(), "--quiet", "--overwrite"}).exit_code == 2);
    BOOST_TEST(run({"paper", "--out", out.string()}).exit_code == 2);
    const test::TriboRun stopped = test::finish_tribo(first, SIGTERM);
    BOOST_TEST(stopped.exit_code == 128 + SIGTERM, stopped.output);
    BOOST_TEST(fs::exists(out.string() + ".interrupted/summary.csv"));
    BOOST_TEST(debris(out).empty());
}

BOOST_AUTO_TEST_CASE(a_folder_that_appears_during_the_run_is_not_replaced) {
    const fs::path out = scratch() / "appeared";
    const test::Started job = test::start_tribo(
        {"dem", small_case("medium", 60, "200"), "--out", out.string(), "--quiet"}, (scratch() / "appeared.log").string());
    // Once its staging folder exists, the run has checked the name and works.
    const fs::path staging = out.string() + ".partial-" + std::to_string(job.pid);
    for (int i = 0; i < 3000 && !fs::exists(staging / ".tribo-result"); ++i)
        std::this_thread::sleep_for(std::chrono::milliseconds(2));
    BOOST_TEST_REQUIRE(fs::exists(staging));
    fs::create_directories(out);
    write_file(out / "thesis.tex", "x");  // another program's folder, made while tribo worked
    const test::TriboRun r = test::finish_tribo(job);
    BOOST_TEST(r.exit_code == 1, r.output);
    BOOST_TEST(read_file(out / "thesis.tex") == "x");
    const fs::path kept = out.string() + ".new-" + std::to_string(job.pid);
    BOOST_TEST(has(r.output, kept.string()), r.output);
    BOOST_TEST(fs::exists(kept / "particles.csv"));  // the run's complete result is not lost either
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(staging_names)

BOOST_AUTO_TEST_CASE(a_planted_link_at_the_staging_name_is_refused_not_followed) {
    const fs::path out = scratch() / "V", victim = scratch() / "victim";
    fs::create_directories(victim);
    fs::create_symlink(victim, out.string() + ".partial-" + std::to_string(::getpid()));
    bool refused = false;
    try {
        io::StagedDirectory dir(out);
        dir.write("records.csv", "x");
        dir.commit();
    } catch (const InputError& e) {
        refused = has(e.what(), ".partial-");
    }
    BOOST_TEST(refused);
    BOOST_TEST(fs::is_empty(victim));  // nothing written through the link
    BOOST_TEST(!fs::exists(out));
}

BOOST_AUTO_TEST_CASE(a_planted_link_at_the_lock_name_is_refused) {
    const fs::path out = scratch() / "L", victim = scratch() / "victim-file";
    write_file(victim, "keep");
    fs::create_symlink(victim, io::DestinationLock::lock_path(out));
    BOOST_CHECK_THROW(io::StagedDirectory{out}, InputError);
    BOOST_TEST(read_file(victim) == "keep");
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(kills_at_random_moments)

BOOST_AUTO_TEST_CASE(the_destination_is_always_absent_the_previous_or_the_new_result) {
    // Two seeds give two distinguishable complete results; each kill lands at a random moment of
    // a replacing run (fixed seed for the moments), including the final exchange.
    const fs::path out = scratch() / "killed";
    const std::string c = small_case("killed", 20, "500");
    std::string result_of[2];
    for (int s = 0; s < 2; ++s) {
        const fs::path ref = scratch() / ("ref-" + std::to_string(s));
        BOOST_TEST_REQUIRE(run({"dem", c, "--out", ref.string(), "--quiet", "--seed", std::to_string(11 + s)}).exit_code == 0);
        result_of[s] = read_file(ref / "particles.csv");
    }
    BOOST_TEST_REQUIRE(result_of[0] != result_of[1]);
    const auto t0 = std::chrono::steady_clock::now();
    BOOST_TEST_REQUIRE(run({"dem", c, "--out", out.string(), "--quiet", "--seed", "11"}).exit_code == 0);
    const double run_s = std::chrono::duration<double>(std::chrono::steady_clock::now() - t0).count();
    std::mt19937 rng(20261222);
    std::uniform_real_distribution<double> when(0.0, 1.2 * run_s);
    std::string previous = result_of[0];
    int killed = 0;
    for (int k = 0; k < 40; ++k) {
        const int s = k % 2 == 0 ? 1 : 0;
        const test::Started job = test::start_tribo(
            {"dem", c, "--out", out.string(), "--quiet", "--overwrite", "--seed", std::to_string(11 + s)},
            (scratch() / "kill.log").string());
        std::this_thread::sleep_for(std::chrono::duration<double>(when(rng)));
        const test::TriboRun r = test::finish_tribo(job, SIGKILL);
        killed += r.exit_code == 128 + SIGKILL;
        // Never absent: a complete result was there before the first kill.
        const std::string now = fs::exists(out) ? read_file(out / "particles.csv") : std::string("absent");
        BOOST_TEST((now == previous || now == result_of[s]), "kill " << k << ": the destination holds neither result");
        previous = now;
    }
    BOOST_TEST(killed > 10);  // most kills land while the run works
    // The next run to the name leaves nothing but its result.
    BOOST_TEST_REQUIRE(run({"dem", c, "--out", out.string(), "--quiet", "--overwrite"}).exit_code == 0);
    std::string left;
    for (const std::string& d : debris(out)) {
        left += d + " [";
        if (fs::is_directory(scratch() / d))
            for (const auto& e : fs::directory_iterator(scratch() / d)) left += e.path().filename().string() + " ";
        left += "] " + read_file(scratch() / d / ".tribo-result");
    }
    BOOST_TEST(left.empty(), "debris after the next run: " << left);
}

BOOST_AUTO_TEST_SUITE_END()

// The scratch folder goes with the test process.
struct RemoveScratch {
    ~RemoveScratch() {
        std::error_code ec;
        fs::remove_all(scratch(), ec);
    }
};
BOOST_TEST_GLOBAL_FIXTURE(RemoveScratch);
