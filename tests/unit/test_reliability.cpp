// Reliability: validity limits of a case (every number finite and in range, named in the error),
// loaders that refuse what is not a TOML file, provenance that reads back as written, result
// folders that are replaced only when tribo wrote them and --overwrite says so, and signals that
// stop a run without touching a complete result. The program is run as a user would run it.
#define BOOST_TEST_MODULE reliability
#include <boost/test/unit_test.hpp>
#include "tests/support/run_tribo.h"

#include "input/dem_case.h"
#include "input/toml_lines.h"
#include "model/input_error.h"

#include <toml.hpp>

#include <chrono>
#include <csignal>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string>
#include <thread>
#include <vector>
#include <fcntl.h>
#include <sys/wait.h>
#include <unistd.h>

namespace fs = std::filesystem;
using namespace tribo;

namespace {

const std::string cases_dir = TRIBO_TEST_CASES_DIR;

fs::path scratch() {
    static const fs::path p = [] {
        const fs::path d = fs::temp_directory_path() / ("tribo-reliability-" + std::to_string(::getpid()));
        fs::create_directories(d);
        return d;
    }();
    return p;
}

std::string write_file(const std::string& name, const std::string& text) {
    const fs::path p = scratch() / name;
    std::ofstream(p, std::ios::binary) << text;
    return p.string();
}

std::string read_file(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

bool has(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

// A small case that runs in well under a second: 6 PTFE spheres fed quickly.
std::string small_case(const std::string& extra = "", int count = 6, const std::string& rate = "500") {
    return "[case]\nname = \"small\"\nseed = 3\nmaterials = \"" + cases_dir + "/materials.toml\"\n" +
           "[[species]]\nmaterial = \"PTFE\"\nradius_mm = 1.59\ncount = " + std::to_string(count) + "\n" +
           "[feed]\nrate_per_s = " + rate + "\n" + extra;
}

// The InputError of loading `text` as a case (what() is empty if it loaded).
struct Refusal {
    std::string key, value, what;
};
Refusal case_refusal(const std::string& text) {
    const std::string path = write_file("case.toml", text);
    try {
        input::load_dem_case(path);
    } catch (const InputError& e) {
        return {e.key(), e.value(), e.what()};
    }
    return {};
}

using Run = test::TriboRun;

// Runs tribo with `args`; if `signal_after_s` >= 0, sends `sig` that long after the start.
Run run_tribo(const std::vector<std::string>& args, double signal_after_s = -1.0, int sig = SIGTERM) {
    return test::run_tribo(args, scratch().string(), signal_after_s, sig);
}

std::vector<std::string> staging_debris(const fs::path& folder) {
    std::vector<std::string> found;
    for (const auto& e : fs::directory_iterator(folder.parent_path())) {
        const std::string n = e.path().filename().string();
        const std::string leaf = folder.filename().string();
        if (n.rfind(leaf + ".partial-", 0) == 0 || n.rfind(leaf + ".old-", 0) == 0) found.push_back(n);
    }
    return found;
}

}  // namespace

BOOST_AUTO_TEST_SUITE(case_limits)

BOOST_AUTO_TEST_CASE(the_small_case_loads) { BOOST_TEST(case_refusal(small_case()).what.empty()); }

BOOST_AUTO_TEST_CASE(seeds_are_integers_in_range_never_read_through_a_double) {
    for (const char* seed : {"1e30", "inf", "nan", "3.0", "-1", "\"7\""}) {
        std::string text = small_case();
        text.replace(text.find("seed = 3"), 8, std::string("seed = ") + seed);
        const Refusal r = case_refusal(text);
        BOOST_TEST(r.key == "case.seed", "seed = " << seed << ": " << r.what);
    }
    // 2^63 is outside TOML's integer range (toml11 saturates it silently): refused, never rounded.
    std::string text = small_case();
    text.replace(text.find("seed = 3"), 8, "seed = 9223372036854775808");
    const Refusal over = case_refusal(text);
    BOOST_TEST(over.key == "case.seed", over.what);
    // The largest seed is kept exactly and written back within TOML's range.
    text.replace(text.find("9223372036854775808"), 19, "9223372036854775807");
    const std::string path = write_file("max-seed.toml", text);
    const model::DemCase c = input::load_dem_case(path);
    BOOST_TEST(c.seed == 9223372036854775807ULL);
    std::istringstream back(input::resolved_toml(c));
    BOOST_TEST(toml::find<std::int64_t>(toml::parse(back, "resolved"), "case", "seed") == 9223372036854775807LL);
}

BOOST_AUTO_TEST_CASE(particle_counts_are_bounded_in_all) {
    // 215 species of 10^7 each overflowed an int sum before; the total is now bounded at 10^7.
    std::string text = "[case]\nname = \"many\"\nseed = 1\nmaterials = \"" + cases_dir + "/materials.toml\"\n";
    for (int k = 0; k < 215; ++k)
        text += "[[species]]\nname = \"s" + std::to_string(k) + "\"\nmaterial = \"PTFE\"\nradius_mm = 1\ncount = 10000000\n";
    const Refusal r = case_refusal(text + "[run]\nmax_time_s = 1e6\n[feed]\nrate_per_s = 1e9\n");
    BOOST_TEST(r.key == "species.count", r.what);
    BOOST_TEST(has(r.value, "2150000000"), r.value);
    BOOST_TEST(case_refusal(small_case("", 3).replace(small_case("", 3).find("count = 3"), 9, "count = 2.5")).key ==
               "species[0].count");
}

BOOST_AUTO_TEST_CASE(nan_and_inf_never_pass_a_check) {
    // Each key with a value that `x < 0` checks let through before.
    const std::vector<std::pair<std::string, std::string>> bad = {
        {"[charger]\ntube_length_below_baffle_mm = nan\n", "charger.tube_length_below_baffle_mm"},
        {"[charger]\ncollar_height_above_inlet_mm = inf\n", "charger.collar_height_above_inlet_mm"},
        {"[charger]\ntube_length_below_baffle_mm = 1e6\n", "charger.tube_length_below_baffle_mm"},  // a 1 km tube
        {"[charger]\npitch_angle_deg = inf\n", "charger.pitch_angle_deg"},
        {"[run]\ndt_s = nan\n", "run.dt_s"},
        {"[run]\ndt_s = -1e-6\n", "run.dt_s"},
        {"[run]\nmax_time_s = inf\n", "run.max_time_s"},
        {"[run]\nvtk_every_steps = 1.5\n", "run.vtk_every_steps"},
        {"[run]\nvtk_every_steps = nan\n", "run.vtk_every_steps"},
        {"[run]\nholdup_interval_s = 100\n", "run.holdup_interval_s"},  // longer than max_time_s = 60
    };
    for (const auto& [extra, key] : bad) {
        const Refusal r = case_refusal(small_case(extra));
        BOOST_TEST(r.key == key, extra << " -> " << r.what);
    }
    const Refusal inlet = case_refusal(small_case().replace(small_case().find("[feed]\n"), 7, "[feed]\ninlet_speed_m_s = nan\n"));
    BOOST_TEST(inlet.key == "feed.inlet_speed_m_s", inlet.what);
}

BOOST_AUTO_TEST_CASE(initial_charge_must_be_finite_and_below_air_breakdown) {
    auto with_charge = [](const std::string& q) {
        std::string t = small_case();
        t.replace(t.find("count = 6\n"), 10, "count = 6\ninitial_charge_C = " + q + "\n");
        return case_refusal(t);
    };
    BOOST_TEST(with_charge("nan").key == "species[0].initial_charge_C");
    BOOST_TEST(with_charge("inf").key == "species[0].initial_charge_C");
    // 4 pi eps0 r^2 E_b = 8.4e-10 C for r = 1.59 mm at 3 MV/m: 1e-9 C is beyond, 1e-11 C (paper's order) is fine.
    BOOST_TEST(with_charge("1e-9").key == "species[0].initial_charge_C");
    BOOST_TEST(with_charge("-1e-11").what.empty());
}

BOOST_AUTO_TEST_CASE(a_feed_that_cannot_insert_the_sample_in_time_is_refused) {
    const Refusal r = case_refusal(small_case("", 6, "1e-9"));
    BOOST_TEST(r.key == "feed.rate_per_s", r.what);
    BOOST_TEST(r.value == "1e-09");
}

BOOST_AUTO_TEST_CASE(channels_are_named_once) {
    const Refusal r = case_refusal(small_case("[charging]\nspecies_parameters = \"x.csv\"\nchannels = [\"avg\", \"avg\"]\n"));
    BOOST_TEST(r.key == "charging.channels", r.what);
    BOOST_TEST(r.value == "avg");
}

BOOST_AUTO_TEST_CASE(loaders_refuse_folders_deep_nesting_and_tolerate_bom_and_crlf) {
    // A folder named as the materials file: refused by name, not std::bad_alloc.
    fs::create_directories(scratch() / "a-folder");
    std::string text = small_case();
    text.replace(text.find(cases_dir + "/materials.toml"), cases_dir.size() + 15, (scratch() / "a-folder").string());
    const Refusal folder = case_refusal(text);
    BOOST_TEST(has(folder.what, "a-folder"), folder.what);
    BOOST_TEST(has(folder.what, "is a folder"), folder.what);
    // 300 000 nested brackets overflowed toml11's stack; refused before parsing.
    const Refusal deep = case_refusal(small_case("[run]\nx = " + std::string(300000, '[') + std::string(300000, ']') + "\n"));
    // 600 kB: over the TOML size limit ("(file)"); a shorter one names the line where its nesting passes the bound.
    BOOST_TEST((deep.key == "(file)" || deep.key.rfind("line ", 0) == 0), deep.what);
    // Byte-order mark and CRLF line ends: the same case as the plain file.
    std::string crlf;
    for (const char c : small_case()) crlf += c == '\n' ? std::string("\r\n") : std::string(1, c);
    const std::string plain = write_file("plain.toml", small_case());
    const std::string marked = write_file("bom-crlf.toml", "\xEF\xBB\xBF" + crlf);
    const model::DemCase a = input::load_dem_case(plain), b = input::load_dem_case(marked);
    BOOST_TEST(a.seed == b.seed);
    BOOST_TEST(a.total_particles() == b.total_particles());
    BOOST_TEST(a.feed.rate_per_s == b.feed.rate_per_s);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(provenance_toml)

BOOST_AUTO_TEST_CASE(strings_with_quotes_and_newlines_read_back_as_written) {
    const std::string nasty = "tribo dem \"x\"\n[injected]\nkey = 1\n\\ `touch /tmp/x`";
    std::istringstream in(input::TomlLines().comment("a comment\nover two lines").add("command_line", nasty).add("n", 5).str());
    const toml::value v = toml::parse(in, "run.toml");
    BOOST_TEST(toml::find<std::string>(v, "command_line") == nasty);
    BOOST_TEST(!v.contains("injected"));  // no table was added
    BOOST_TEST(toml::find<std::int64_t>(v, "n") == 5);
}

BOOST_AUTO_TEST_CASE(a_resolved_case_is_valid_toml_whatever_its_paths_and_names_hold) {
    model::DemCase c = input::load_dem_case(write_file("named.toml", small_case()));
    c.name = "a \"quoted\" name = [x]";
    c.path = "folder \"q\"\n[injected]\n.toml";
    std::istringstream in(input::resolved_toml(c));
    const toml::value v = toml::parse(in, "case.toml");
    BOOST_TEST(toml::find<std::string>(v, "case", "name") == c.name);
    BOOST_TEST(toml::find<std::string>(v, "case", "source_file") == c.path);
    BOOST_TEST(!v.contains("injected"));
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(result_folders)

BOOST_AUTO_TEST_CASE(a_folder_of_the_users_is_never_deleted) {
    // Before: a folder holding any file named run.toml was replaced wholesale.
    const fs::path v = scratch() / "thesis";
    fs::create_directories(v);
    std::ofstream(v / "thesis.tex") << "x";
    std::ofstream(v / "run.toml") << "";
    const Run r = run_tribo({"dem", write_file("c1.toml", small_case()), "--out", v.string(), "--quiet", "--overwrite"});
    BOOST_TEST(r.exit_code == 2, r.output);
    BOOST_TEST(has(r.output, v.string()));
    BOOST_TEST(read_file(v / "thesis.tex") == "x");
}

BOOST_AUTO_TEST_CASE(a_complete_result_is_replaced_only_with_overwrite) {
    const fs::path out = scratch() / "result";
    const std::string c = write_file("c2.toml", small_case());
    BOOST_TEST_REQUIRE(run_tribo({"dem", c, "--out", out.string(), "--quiet"}).exit_code == 0);
    const std::string first = read_file(out / "particles.csv");
    const Run again = run_tribo({"dem", c, "--out", out.string(), "--quiet", "--seed", "4"});
    BOOST_TEST(again.exit_code == 2, again.output);
    BOOST_TEST(has(again.output, "--overwrite"));
    BOOST_TEST(read_file(out / "particles.csv") == first);
    const Run replaced = run_tribo({"dem", c, "--out", out.string(), "--quiet", "--seed", "4", "--overwrite"});
    BOOST_TEST(replaced.exit_code == 0, replaced.output);
    BOOST_TEST(read_file(out / "particles.csv") != first);  // another seed, other particles
    BOOST_TEST(staging_debris(out).empty());
}

BOOST_AUTO_TEST_CASE(staging_left_by_a_killed_run_is_removed_by_the_next) {
    const fs::path out = scratch() / "after-kill";
    // What a SIGKILLed tribo leaves: its staging folder, marked, named after a process that is gone.
    const fs::path debris = scratch() / "after-kill.partial-999999999";
    fs::create_directories(debris);
    std::ofstream(debris / ".tribo-result")
        << "# tribo result folder: written by tribo, replaced by tribo only with --overwrite\nstate = \"staging\"\n";
    // A folder of the same pattern that tribo did not write stays.
    const fs::path foreign = scratch() / "after-kill.partial-999999998";
    fs::create_directories(foreign);
    BOOST_TEST_REQUIRE(run_tribo({"dem", write_file("c3.toml", small_case()), "--out", out.string(), "--quiet"}).exit_code == 0);
    BOOST_TEST(!fs::exists(debris));
    BOOST_TEST(fs::exists(foreign));
}

BOOST_AUTO_TEST_CASE(a_time_step_far_above_the_rule_is_refused_and_a_forced_one_is_flagged) {
    const fs::path out = scratch() / "big-dt";
    const std::string c = write_file("c4.toml", small_case("[run]\nmax_time_s = 2\nstall_time_s = 0.5\n"));
    const Run refused = run_tribo({"dem", c, "--out", out.string(), "--quiet", "--dt-s", "1e-3"});
    BOOST_TEST(refused.exit_code == 2, refused.output);
    BOOST_TEST(has(refused.output, "--dt-s = '0.001'"), refused.output);
    BOOST_TEST(!fs::exists(out));
    // Forced: at 430 times the rule the spheres pass through the walls; the run says so and exits 3.
    const Run forced = run_tribo({"dem", c, "--out", out.string(), "--quiet", "--dt-s", "1e-3", "--force-dt"});
    BOOST_TEST(forced.exit_code == 3, forced.output);
    BOOST_TEST(has(read_file(out / "summary.txt"), "PHYSICAL CHECK FAILED"));
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(interruption)

BOOST_AUTO_TEST_CASE(sigterm_and_sighup_keep_the_complete_result_and_leave_no_debris) {
    const fs::path out = scratch() / "kept";
    const std::string quick = write_file("c5.toml", small_case());
    BOOST_TEST_REQUIRE(run_tribo({"dem", quick, "--out", out.string(), "--quiet"}).exit_code == 0);
    const std::string complete = read_file(out / "particles.csv");
    // 3000 particles at 46/s take about a minute of simulated time: still running after 1.5 s.
    const std::string slow = write_file("c6.toml", small_case("", 3000, "46") + "[run]\nmax_time_s = 200\n");
    for (const int sig : {SIGTERM, SIGHUP, SIGINT}) {
        const Run r = run_tribo({"dem", slow, "--out", out.string(), "--quiet", "--overwrite"}, 1.5, sig);
        BOOST_TEST(r.exit_code == 128 + sig, "signal " << sig << ": " << r.output);
        BOOST_TEST(read_file(out / "particles.csv") == complete);  // the complete result untouched
        BOOST_TEST(staging_debris(out).empty());
        // What was computed is kept under a name that says so.
        const fs::path partial = out.string() + ".interrupted";
        BOOST_TEST(fs::exists(partial / "summary.csv"));
        BOOST_TEST(has(read_file(partial / ".tribo-result"), "state = \"interrupted\""));
    }
}

BOOST_AUTO_TEST_CASE(a_resumed_run_gives_the_records_of_an_uninterrupted_one_bit_for_bit) {
    // 150 charged spheres: about 1.7 s of simulated time, several seconds of wall time; SIGTERM
    // after 0.5 s stops it part-way (a signal during the set-up stops it after its first step),
    // with a checkpoint; --resume finishes it.
    const std::string c = write_file("c7.toml", small_case("[charging]\nspecies_parameters = \"" + cases_dir +
                                                               "/paper/species_params.csv\"\n",
                                                           150, "100"));
    const fs::path full = scratch() / "full", part = scratch() / "part";
    BOOST_TEST_REQUIRE(run_tribo({"dem", c, "--out", full.string(), "--quiet"}).exit_code == 0);
    const Run stopped = run_tribo({"dem", c, "--out", part.string(), "--quiet", "--checkpoint-every-s", "0.2"}, 0.5, SIGTERM);
    BOOST_TEST_REQUIRE(stopped.exit_code == 128 + SIGTERM, stopped.output);
    const fs::path restart = part.string() + ".checkpoint";
    BOOST_TEST_REQUIRE(fs::exists(restart));
    // A corrupted restart file is refused by its checksum, naming the file.
    const std::string good = read_file(restart);
    std::string bad = good;
    bad[bad.size() / 2] ^= 0x5a;
    std::ofstream(restart, std::ios::binary) << bad;
    const Run corrupt = run_tribo({"dem", "--resume", part.string(), "--quiet"});
    BOOST_TEST(corrupt.exit_code == 2, corrupt.output);
    BOOST_TEST(has(corrupt.output, restart.string()));
    BOOST_TEST(has(corrupt.output, "checksum"));
    std::ofstream(restart, std::ios::binary) << good;
    // A case changed since the checkpoint is refused: the run would not be the same run.
    const std::string original = read_file(c);
    std::ofstream(c) << original << "[run]\nmax_time_s = 59\n";
    const Run changed = run_tribo({"dem", "--resume", part.string(), "--quiet"});
    BOOST_TEST(changed.exit_code == 2, changed.output);
    BOOST_TEST(has(changed.output, "changed since the checkpoint"));
    std::ofstream(c) << original;
    const Run resumed = run_tribo({"dem", "--resume", part.string(), "--quiet"});
    BOOST_TEST_REQUIRE(resumed.exit_code == 0, resumed.output);
    for (const char* f : {"events.csv", "particles.csv", "contact_stats.csv", "dA_distribution.csv", "holdup.csv", "charge.txt"})
        BOOST_TEST(read_file(part / f) == read_file(full / f), f);
    auto without_wall_time = [](const std::string& text) {
        std::istringstream in(text);
        std::string line, kept;
        while (std::getline(in, line))
            if (line.rfind("wall_time_s,", 0) != 0) kept += line + "\n";
        return kept;
    };
    BOOST_TEST(without_wall_time(read_file(part / "summary.csv")) == without_wall_time(read_file(full / "summary.csv")));
    BOOST_TEST(!fs::exists(restart));  // the run is complete: nothing left to resume
}

BOOST_AUTO_TEST_SUITE_END()

struct CleanUp {
    ~CleanUp() {
        std::error_code ec;
        fs::remove_all(scratch(), ec);
    }
};
BOOST_TEST_GLOBAL_FIXTURE(CleanUp);
