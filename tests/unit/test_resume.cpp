// Resuming a DEM run from its restart file (study/job/dem_restart.h): the resolved run (command-line
// overrides included) and every input file it read are bound to the checkpoint; a resumed run
// gives the records of an uninterrupted one bit for bit, from any working directory, and says in
// run.toml that it was resumed; a restart file with a valid checksum whose counts or indices do
// not fit the case is refused (exit 2, naming the file), never used. `tribo dem --all` honours
// or refuses each option of a single run. The program is run as a user would run it.
#define BOOST_TEST_MODULE resume
#include <boost/test/unit_test.hpp>
#include "tests/support/run_tribo.h"
#include "tests/support/scratch.h"

#include "dem/engine/engine.h"
#include "dem/run/charger_run.h"
#include "numerics/byte_digest.h"

#include <toml.hpp>

#include <csignal>
#include <cstdint>
#include <cstring>
#include <filesystem>
#include <fstream>
#include <functional>
#include <limits>
#include <map>
#include <sstream>
#include <string>
#include <vector>
#include <unistd.h>

namespace fs = std::filesystem;
using namespace tribo;

namespace {

const std::string cases_dir = TRIBO_TEST_CASES_DIR;

fs::path scratch() {
    static const fs::path p = test::scratch_dir("tribo-resume");
    return p;
}

using test::read_file;

using test::write_file;

bool has(const std::string& s, const std::string& part) { return s.find(part) != std::string::npos; }

using Run = test::TriboRun;
Run run_tribo(const std::vector<std::string>& args, double signal_after_s = -1.0) {
    return test::run_tribo(args, scratch().string(), signal_after_s, SIGTERM);
}

// Runs in `dir` (the child inherits the working directory).
Run run_in(const fs::path& dir, const std::vector<std::string>& args, double signal_after_s = -1.0) {
    const fs::path before = fs::current_path();
    fs::current_path(dir);
    Run r = run_tribo(args, signal_after_s);
    fs::current_path(before);
    return r;
}

// A charged case of `count` PTFE spheres fed at `rate` per second, its species parameters read
// from `species_csv`: 150 spheres at 100/s take about 1.7 s of simulated time and several
// seconds of wall time, so a SIGTERM after 0.5 s stops the run part-way.
std::string charged_case(const std::string& species_csv, int count = 150, const std::string& rate = "100") {
    return "[case]\nname = \"resume\"\nseed = 3\nmaterials = \"" + cases_dir + "/materials.toml\"\n" +
           "[[species]]\nmaterial = \"PTFE\"\nradius_mm = 1.59\ncount = " + std::to_string(count) + "\n" +
           "[feed]\nrate_per_s = " + rate + "\n[charging]\nspecies_parameters = \"" + species_csv + "\"\n";
}

std::string without_wall_time(const std::string& text) {
    std::istringstream in(text);
    std::string line, kept;
    while (std::getline(in, line))
        if (line.rfind("wall_time_s,", 0) != 0) kept += line + "\n";
    return kept;
}

toml::value parse_toml(const fs::path& p) {
    std::istringstream in(read_file(p));
    return toml::parse(in, p.string());
}

// A run stopped part-way by SIGTERM with a checkpoint, and the same run uninterrupted, in folder
// `work` (relative paths: the case is "case.toml", the results "full" and "part").
struct Interrupted {
    fs::path work, full, part, restart;
};
Interrupted interrupted_run(const std::string& name, const std::vector<std::string>& flags, const std::string& case_text,
                            double signal_after_s = 0.5) {
    Interrupted r;
    r.work = scratch() / name;
    write_file(r.work / "case.toml", case_text);
    std::vector<std::string> full = {"dem", "case.toml", "--out", "full", "--quiet"};
    full.insert(full.end(), flags.begin(), flags.end());
    const Run done = run_in(r.work, full);
    BOOST_TEST_REQUIRE(done.exit_code == 0, done.output);
    std::vector<std::string> part = {"dem", "case.toml", "--out", "part", "--quiet", "--checkpoint-every-s", "0.2"};
    part.insert(part.end(), flags.begin(), flags.end());
    const Run stopped = run_in(r.work, part, signal_after_s);
    BOOST_TEST_REQUIRE(stopped.exit_code == 128 + SIGTERM, stopped.output);
    r.full = r.work / "full", r.part = r.work / "part", r.restart = r.work / "part.checkpoint";
    BOOST_TEST_REQUIRE(fs::exists(r.restart));
    return r;
}

// The records of two result folders are the same bits (summary.csv apart from the wall time).
void require_same_records(const fs::path& a, const fs::path& b) {
    for (const char* f : {"events.csv", "particles.csv", "contact_stats.csv", "dA_distribution.csv", "holdup.csv", "charge.txt",
                          "case.toml"})
        BOOST_TEST(read_file(a / f) == read_file(b / f), f);
    BOOST_TEST(without_wall_time(read_file(a / "summary.csv")) == without_wall_time(read_file(b / "summary.csv")));
}

// --- The layout of a restart file (study/job/dem_restart.cpp, dem/run/charger_run.cpp,
// dem/engine/engine.cpp): where each field lies, to change one and recompute the checksum.
constexpr std::size_t magic_size = std::string_view("tribo restart file, version 4\n").size();

struct Field {
    std::size_t at = 0;    // offset of the first element (of the value, for a plain field) in the file
    std::size_t elem = 0;  // element size [bytes]
    std::uint64_t n = 1;   // elements (a vector's count, which lies at at - 8)
};

class Layout {
public:
    explicit Layout(const std::string& bytes) : b_(bytes) {}
    std::map<std::string, Field> fields;
    std::size_t at = magic_size + 16;  // after the magic line, the digest and the size

    void pod(const std::string& name, std::size_t size) {
        fields[name] = {at, size, 1};
        at += size;
    }
    void vec(const std::string& name, std::size_t elem) {
        std::uint64_t n = 0;
        std::memcpy(&n, b_.data() + at, 8);
        fields[name] = {at + 8, elem, n};
        at += 8 + n * elem;
    }
    void str(const std::string& name) { vec(name, 1); }

private:
    const std::string& b_;
};

// Our engine's restart file, field by field; BOOST_TEST_REQUIREs that the walk ends where the file does.
Layout tribo_layout(const std::string& bytes) {
    using Vec3 = Eigen::Vector3d;
    Layout l(bytes);
    l.str("version"), l.str("engine"), l.str("case_path"), l.pod("seed", 8), l.pod("feed_rate", 8), l.pod("dt_s", 8);
    l.pod("near_field", 1), l.str("resolved_case"), l.str("case_toml");
    std::uint64_t inputs = 0;
    std::memcpy(&inputs, bytes.data() + l.at, 8);
    l.pod("inputs", 8);
    for (std::uint64_t k = 0; k < inputs; ++k) l.str("role"), l.str("path"), l.pod("digest", 8), l.pod("size", 8);
    l.str("command_line"), l.str("dt_rule");
    l.str("run_state");
    const std::size_t after_state = l.at;
    l.at = l.fields["run_state"].at;
    l.str("rng");
    l.vec("motion", sizeof(engine::SphereMotion)), l.vec("force", sizeof(Vec3)), l.vec("torque", sizeof(Vec3));
    l.vec("species", sizeof(int)), l.vec("radius", 8), l.vec("inv_mass", 8), l.vec("inv_inertia", 8);
    l.vec("weight", sizeof(Vec3)), l.vec("position_at_build", sizeof(Vec3)), l.vec("wall_contact", sizeof(engine::ContactState));
    l.vec("wall_check", sizeof(engine::ParticleStore::WallCheck)), l.vec("stats", sizeof(engine::ParticleStats));
    l.vec("contacts_now", sizeof(int)), l.vec("active", 1), l.vec("active_slots", sizeof(int)), l.vec("free_slots", sizeof(int));
    l.vec("pairs", sizeof(engine::PairIndex)), l.vec("previous_pairs", sizeof(engine::PairIndex));
    l.vec("states", sizeof(engine::ContactState)), l.vec("previous_states", sizeof(engine::ContactState));
    l.vec("free_states", sizeof(int)), l.vec("cell_start", sizeof(int)), l.vec("cell_particles", sizeof(int));
    l.vec("particle_cell", sizeof(int)), l.pod("builds", sizeof(long));
    l.pod("time", 8), l.pod("steps", sizeof(long)), l.pod("max_radius", 8), l.pod("rebuild", 1);
    l.vec("wall_part_at_touch", sizeof(int)), l.pod("contact_evaluations", sizeof(long)), l.pod("wall_queries", sizeof(long));
    l.pod("work", 3 * 8), l.pod("inflow", 8), l.pod("outflow", 8);
    l.pod("overlap_worst", 8), l.pod("overlap_isolated", sizeof(long)), l.pod("overlap_shared", sizeof(long));
    l.vec("particles", sizeof(engine::ParticleStats)), l.vec("holdup", sizeof(run::HoldupSample));
    l.pod("energy_start", sizeof(engine::EnergyAccount)), l.pod("inserted", sizeof(int)), l.pod("exited", sizeof(int));
    l.pod("escaped", sizeof(int)), l.vec("escaped_ids", sizeof(int)), l.pod("delayed", sizeof(long));
    l.vec("slot_of_id", sizeof(int)), l.pod("next", sizeof(int)), l.pod("last_exit", 8), l.pod("next_holdup", 8);
    l.pod("wall_before", 8);
    BOOST_TEST_REQUIRE(l.at == after_state);  // the layout above is the one the program writes
    l.str("charges");
    const std::size_t after_charges = l.at;
    l.at = l.fields["charges"].at;
    l.pod("channels", 8), l.vec("q0", 8), l.vec("exit0", 8);
    l.at = after_charges;
    l.vec("events", sizeof(engine::ContactEventRecord));
    BOOST_TEST_REQUIRE(l.at == bytes.size());
    return l;
}

// A LIGGGHTS run's restart file (dem/liggghts/checkpoint.cpp): the same header, the driver's state.
Layout liggghts_layout(const std::string& bytes) {
    Layout l(bytes);
    l.str("version"), l.str("engine"), l.str("case_path"), l.pod("seed", 8), l.pod("feed_rate", 8), l.pod("dt_s", 8);
    l.pod("near_field", 1), l.str("resolved_case"), l.str("case_toml");
    std::uint64_t inputs = 0;
    std::memcpy(&inputs, bytes.data() + l.at, 8);
    l.pod("inputs", 8);
    for (std::uint64_t k = 0; k < inputs; ++k) l.str("role"), l.str("path"), l.pod("digest", 8), l.pod("size", 8);
    l.str("command_line"), l.str("dt_rule");
    l.str("run_state");
    const std::size_t after_state = l.at;
    l.at = l.fields["run_state"].at;
    l.str("magic"), l.pod("step", 8), l.pod("inserted", sizeof(int)), l.pod("exited", sizeof(int)), l.pod("escaped", sizeof(int));
    l.pod("delayed", sizeof(long)), l.pod("last_exit", 8), l.vec("holdup", sizeof(run::HoldupSample)), l.str("feed");
    l.pod("ranks", 8), l.str("records0");
    l.at = l.fields["records0"].at;
    l.vec("finished0", sizeof(engine::ParticleStats));
    l.at = after_state;
    l.str("charges"), l.vec("events", sizeof(engine::ContactEventRecord));
    BOOST_TEST_REQUIRE(l.at == bytes.size());
    return l;
}

// `bytes` with the payload's checksum recomputed (a restart file that passes its checksum).
std::string with_valid_digest(std::string bytes) {
    numerics::ByteDigest d;
    d.add(bytes.data() + magic_size + 16, bytes.size() - magic_size - 16);
    std::memcpy(bytes.data() + magic_size, &d.h, 8);
    return bytes;
}

template <class T>
void put(std::string& bytes, std::size_t at, T v) {
    std::memcpy(bytes.data() + at, &v, sizeof(T));
}
template <class T>
T get(const std::string& bytes, std::size_t at) {
    T v;
    std::memcpy(&v, bytes.data() + at, sizeof(T));
    return v;
}

// One hostile change of a restart file: its name, and the change (false: not applicable to this file).
struct Hostile {
    std::string name;
    std::function<bool(std::string&, const Layout&)> apply;
};

// The mutations of counts, indices, species ids, slot numbers and flags the engine, the loop, the
// charges and the event records read.
std::vector<Hostile> hostile_changes() {
    const auto f = [](const Layout& l, const std::string& n) { return l.fields.at(n); };
    const auto set_int = [f](const std::string& field, std::size_t k, std::size_t offset, int v) {
        return [=](std::string& b, const Layout& l) {
            const Field x = f(l, field);
            if (k >= x.n) return false;
            put<int>(b, x.at + k * x.elem + offset, v);
            return true;
        };
    };
    const auto set_count = [f](const std::string& field, std::int64_t delta, std::uint64_t absolute = 0) {
        return [=](std::string& b, const Layout& l) {
            const Field x = f(l, field);
            put<std::uint64_t>(b, x.at - 8, absolute ? absolute : x.n + delta);
            return true;
        };
    };
    const auto set_byte = [f](const std::string& field, std::size_t k, std::size_t offset, unsigned char v) {
        return [=](std::string& b, const Layout& l) {
            const Field x = f(l, field);
            if (k >= x.n) return false;
            b[x.at + k * x.elem + offset] = static_cast<char>(v);
            return true;
        };
    };
    const auto stats_id = offsetof(engine::ParticleStats, id), stats_species = offsetof(engine::ParticleStats, species);
    const int big = 1 << 24;
    const engine::ContactState state;
    const std::size_t touching = static_cast<std::size_t>(reinterpret_cast<const char*>(&state.touching) -
                                                          reinterpret_cast<const char*>(&state));
    // An exited particle's entry in the loop's records (the one collect_charges sums by species).
    const auto exited_particle = [f](int what, int v) {
        return [=](std::string& b, const Layout& l) {
            const Field x = f(l, "particles");
            for (std::uint64_t k = 0; k < x.n; ++k)
                if (get<int>(b, x.at + k * x.elem) == static_cast<int>(k)) {
                    put<int>(b, x.at + k * x.elem + what, v);
                    return true;
                }
            return false;
        };
    };
    return {
        {"inputs count 2^62", [f](std::string& b, const Layout& l) { put<std::uint64_t>(b, f(l, "inputs").at, 1ull << 62); return true; }},
        {"slot 0's species out of range", set_int("species", 0, 0, 7)},
        {"slot 0's species negative", set_int("species", 0, 0, -1)},
        {"slot 0's particle id huge", set_int("stats", 0, stats_id, big)},
        {"slot 0's stats species out of range", set_int("stats", 0, stats_species, 5)},
        {"an active slot out of range", set_int("active_slots", 0, 0, big)},
        {"an active slot negative", set_int("active_slots", 0, 0, -3)},
        {"a free slot out of range", set_int("free_slots", 0, 0, big)},
        {"a pair's slot out of range", set_int("pairs", 0, offsetof(engine::PairIndex, j), big)},
        {"a pair's state out of range", set_int("pairs", 0, offsetof(engine::PairIndex, state), big)},
        {"a free contact state out of range", set_int("free_states", 0, 0, big)},
        {"a slot neither active nor free", set_byte("active", 0, 0, 5)},
        {"a wall contact's flag not a bool", set_byte("wall_contact", 0, touching, 7)},
        {"the rebuild flag not a bool", set_byte("rebuild", 0, 0, 9)},
        {"one slot fewer in the species", set_count("species", -1)},
        {"motion count huge", set_count("motion", 0, 1ull << 40)},
        {"the position of slot 0 NaN",
         [f](std::string& b, const Layout& l) {
             put<double>(b, f(l, "motion").at, std::numeric_limits<double>::quiet_NaN());
             return f(l, "motion").n > 0;
         }},
        {"an exited particle's species out of range", exited_particle(static_cast<int>(stats_species), big)},
        {"an exited particle's id another", exited_particle(static_cast<int>(stats_id), 1)},
        {"an exited particle's record erased (no record, no slot)",
         [f](std::string& b, const Layout& l) {
             const Field x = f(l, "particles");
             for (std::uint64_t k = 0; k < x.n; ++k)
                 if (get<int>(b, x.at + k * x.elem) == static_cast<int>(k)) {
                     const std::size_t at = x.at + k * x.elem;
                     put<int>(b, at + offsetof(engine::ParticleStats, id), -1);
                     put<int>(b, at + offsetof(engine::ParticleStats, species), -1);
                     put<double>(b, at + offsetof(engine::ParticleStats, t_exit), -1.0);
                     return true;
                 }
             return false;
         }},
        {"slot_of_id out of range", set_int("slot_of_id", 0, 0, big)},
        {"slot_of_id below -1", set_int("slot_of_id", 0, 0, -9)},
        {"next beyond the case", set_int("next", 0, 0, big)},
        {"next negative", set_int("next", 0, 0, -2)},
        {"inserted beyond the case", set_int("inserted", 0, 0, big)},
        {"escaped without ids", set_int("escaped", 0, 0, 3)},
        {"charge channels 2^40", [f](std::string& b, const Layout& l) { put<std::uint64_t>(b, f(l, "channels").at, 1ull << 40); return true; }},
        {"charges of one slot fewer", set_count("q0", -1)},
        {"an event's species out of range", set_int("events", 0, offsetof(engine::ContactEventRecord, species_i), 99)},
        {"an event's particle negative", set_int("events", 0, offsetof(engine::ContactEventRecord, particle_i), -5)},
        {"an event's wall out of range", set_int("events", 0, offsetof(engine::ContactEventRecord, wall_index), 42)},
        {"an event's kind not a bool", set_byte("events", 0, offsetof(engine::ContactEventRecord, wall), 3)},
    };
}

}  // namespace

BOOST_AUTO_TEST_SUITE(resume)

// Items: a run with --no-near-field resumes (its override is stored with it), from another
// working directory, with the records of the uninterrupted run; run.toml keeps the original
// command line and dt rule and says it was resumed, from which restart file.
BOOST_AUTO_TEST_CASE(a_run_without_the_near_field_resumes_bit_for_bit_from_another_directory) {
    const Interrupted r =
        interrupted_run("no-near-field", {"--no-near-field"}, charged_case(cases_dir + "/paper/species_params.csv"));
    const fs::path elsewhere = scratch() / "elsewhere";
    fs::create_directories(elsewhere);
    const std::string part = fs::relative(r.part, elsewhere).string();  // ../no-near-field/part
    // VTK snapshots would cover only the steps after the checkpoint: refused, the restart file kept.
    const Run vtk = run_in(elsewhere, {"dem", "--resume", part, "--quiet", "--vtk-every", "10"});
    BOOST_TEST(vtk.exit_code == 2, vtk.output);
    BOOST_TEST(has(vtk.output, "--vtk-every"));
    BOOST_TEST(fs::exists(r.restart));
    const Run resumed = run_in(elsewhere, {"dem", "--resume", part, "--quiet"});
    BOOST_TEST_REQUIRE(resumed.exit_code == 0, resumed.output);
    require_same_records(r.part, r.full);
    BOOST_TEST(has(read_file(r.part / "case.toml"), "near_field = false"));
    const toml::value full = parse_toml(r.full / "run.toml"), resumed_toml = parse_toml(r.part / "run.toml");
    // The command line that began the run (its overrides, its checkpoints), not the --resume one.
    const std::string began = toml::find<std::string>(resumed_toml, "command_line");
    BOOST_TEST(has(began, "--no-near-field"));
    BOOST_TEST(has(began, "--checkpoint-every-s"));
    BOOST_TEST(!has(began, "--resume"));
    BOOST_TEST(has(toml::find<std::string>(resumed_toml, "resume_command_line"), "--resume"));
    BOOST_TEST(toml::find<std::string>(resumed_toml, "dt_rule") == toml::find<std::string>(full, "dt_rule"));
    BOOST_TEST(toml::find<bool>(resumed_toml, "resumed"));
    BOOST_TEST(toml::find<std::string>(resumed_toml, "resumed_from") == r.restart.string());
    BOOST_TEST(!fs::exists(r.restart));  // complete: nothing left to resume
}

// An input file edited after the checkpoint (here the species parameters) is refused by name;
// restored, the run resumes.
BOOST_AUTO_TEST_CASE(an_input_file_changed_since_the_checkpoint_is_refused_by_name) {
    const fs::path csv = scratch() / "tables" / "species_params.csv";
    write_file(csv, read_file(cases_dir + "/paper/species_params.csv"));
    const Interrupted r = interrupted_run("edited-table", {}, charged_case(csv.string()));
    const std::string original = read_file(csv);
    std::string edited = original;
    edited.insert(edited.find('\n') + 1, "# an edit after the checkpoint\n");
    write_file(csv, edited);
    const Run refused = run_tribo({"dem", "--resume", r.part.string(), "--quiet"});
    BOOST_TEST(refused.exit_code == 2, refused.output);
    BOOST_TEST(has(refused.output, csv.string()));
    BOOST_TEST(has(refused.output, "changed since the checkpoint"));
    BOOST_TEST(!fs::exists(r.part));  // nothing written
    write_file(csv, original);
    const Run resumed = run_tribo({"dem", "--resume", r.part.string(), "--quiet"});
    BOOST_TEST_REQUIRE(resumed.exit_code == 0, resumed.output);
    require_same_records(r.part, r.full);
}

// A restart file with a valid checksum whose counts or indices do not fit the case: refused with
// exit 2 naming the restart file, never a crash (exit >= 128) and never a result.
BOOST_AUTO_TEST_CASE(hostile_restart_files_with_valid_checksums_are_refused_cleanly) {
    // The checkpoint must hold particles and finished contact events, so that every hostile change
    // has a field to act on: a machine too busy to end a contact before the first checkpoint
    // (the signal comes after a wall time) gets a later signal.
    Interrupted r;
    std::string good;
    for (const double after_s : {0.5, 1.5, 4.0}) {
        r = interrupted_run("hostile-" + std::to_string(static_cast<int>(after_s * 10)), {},
                            charged_case(cases_dir + "/paper/species_params.csv"), after_s);
        good = read_file(r.restart);
        if (tribo_layout(good).fields.at("events").n > 0) break;
    }
    const Layout layout = tribo_layout(good);
    BOOST_TEST_REQUIRE(layout.fields.at("active_slots").n > 0);  // particles inside at the checkpoint
    BOOST_TEST_REQUIRE(layout.fields.at("events").n > 0);
    int applied = 0;
    for (const Hostile& h : hostile_changes()) {
        std::string bad = good;
        if (!h.apply(bad, layout)) continue;
        ++applied;
        write_file(r.restart, with_valid_digest(bad));
        const Run run = run_tribo({"dem", "--resume", r.part.string(), "--quiet"});
        BOOST_TEST(run.exit_code == 2, h.name << ": " << run.output);
        BOOST_TEST(has(run.output, r.restart.string()), h.name << ": " << run.output);
        BOOST_TEST(!fs::exists(r.part), h.name);
    }
    BOOST_TEST(applied >= 27);  // the few that need a free slot or a pair may not apply to this state
    write_file(r.restart, good);
    const Run resumed = run_tribo({"dem", "--resume", r.part.string(), "--quiet"});
    BOOST_TEST_REQUIRE(resumed.exit_code == 0, resumed.output);
    require_same_records(r.part, r.full);
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(resume_liggghts)

// The LIGGGHTS engine refuses the near field, so its every run has --no-near-field: such a run
// resumes (without the flag, from another directory), and a hostile driver state or an edited
// LIGGGHTS restart file is refused cleanly. 6 spheres: about 0.2 s simulated, some seconds of wall time.
BOOST_AUTO_TEST_CASE(a_liggghts_run_without_the_near_field_resumes_and_hostile_states_are_refused) {
    const fs::path work = scratch() / "liggghts";
    write_file(work / "case.toml", charged_case(cases_dir + "/paper/species_params.csv", 6, "500"));
    const Run stopped = run_in(work, {"dem", "case.toml", "--out", "part", "--quiet", "--engine", "liggghts", "--no-near-field",
                                      "--checkpoint-every-s", "0.5"},
                               3.0);
    if (has(stopped.output, "built without the LIGGGHTS engine")) {
        BOOST_TEST_MESSAGE("tribo was built without the LIGGGHTS engine: nothing to resume");
        return;
    }
    BOOST_TEST_REQUIRE(stopped.exit_code == 128 + SIGTERM, stopped.output);
    const fs::path part = work / "part", restart = work / "part.checkpoint";
    BOOST_TEST_REQUIRE(fs::exists(restart));
    const std::string good = read_file(restart);
    const Layout l = liggghts_layout(good);
    const auto at = [&](const std::string& n) { return l.fields.at(n).at; };
    std::vector<std::pair<std::string, std::function<void(std::string&)>>> changes = {
        {"inserted beyond the case", [&](std::string& b) { put<int>(b, at("inserted"), 1 << 24); }},
        {"exited negative", [&](std::string& b) { put<int>(b, at("exited"), -1); }},
        {"the feed's next particle beyond the case", [&](std::string& b) { put<int>(b, at("feed"), 1 << 24); }},
        {"ranks 2^40", [&](std::string& b) { put<std::uint64_t>(b, at("ranks"), 1ull << 40); }},
    };
    if (l.fields.at("finished0").n > 0)
        changes.push_back({"a finished particle's id beyond the case", [&](std::string& b) { put<int>(b, at("finished0"), 1 << 24); }});
    for (const auto& [name, change] : changes) {
        std::string bad = good;
        change(bad);
        write_file(restart, with_valid_digest(bad));
        const Run run = run_tribo({"dem", "--resume", part.string(), "--quiet", "--engine", "liggghts"});
        BOOST_TEST(run.exit_code == 2, name << ": " << run.output);
        BOOST_TEST(has(run.output, restart.string()), name << ": " << run.output);
        BOOST_TEST(!fs::exists(part), name);
    }
    write_file(restart, good);
    // LIGGGHTS' own restart file beside it is bound to the checkpoint like an input file.
    fs::path liggghts_file;
    for (const auto& e : fs::directory_iterator(work))
        if (has(e.path().filename().string(), "part.checkpoint.liggghts-")) liggghts_file = e.path();
    BOOST_TEST_REQUIRE(!liggghts_file.empty());
    const std::string liggghts_bytes = read_file(liggghts_file);
    write_file(liggghts_file, liggghts_bytes + "x");
    const Run edited = run_tribo({"dem", "--resume", part.string(), "--quiet", "--engine", "liggghts"});
    BOOST_TEST(edited.exit_code == 2, edited.output);
    BOOST_TEST(has(edited.output, liggghts_file.string()), edited.output);
    write_file(liggghts_file, liggghts_bytes);
    const fs::path elsewhere = scratch() / "liggghts-elsewhere";
    fs::create_directories(elsewhere);
    const Run resumed = run_in(elsewhere, {"dem", "--resume", fs::relative(part, elsewhere).string(), "--quiet", "--engine", "liggghts"});
    BOOST_TEST_REQUIRE(resumed.exit_code == 0, resumed.output);
    BOOST_TEST(has(read_file(part / "summary.csv"), "particles_exited,6\n"));  // every sphere left
    BOOST_TEST(has(read_file(part / "case.toml"), "near_field = false"));
    BOOST_TEST(toml::find<bool>(parse_toml(part / "run.toml"), "resumed"));
    BOOST_TEST(!fs::exists(restart));
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(dem_all)

// `tribo dem --all` runs every sample as its case says: each single-run option is refused before
// anything runs, and two samples of one name are refused up front, naming the files.
BOOST_AUTO_TEST_CASE(single_run_options_and_duplicate_names_are_refused) {
    const fs::path cases = scratch() / "all-cases";
    write_file(cases / "paper" / "experiments.csv", read_file(cases_dir + "/paper/experiments.csv"));
    const std::string sample = "[case]\nname = \"twin\"\nseed = 1\nmaterials = \"" + cases_dir + "/materials.toml\"\n" +
                               "[[species]]\nmaterial = \"PTFE\"\nradius_mm = 1.59\ncount = 3\n[feed]\nrate_per_s = 500\n";
    write_file(cases / "samples" / "a.toml", sample);
    for (const std::vector<std::string>& flag : std::vector<std::vector<std::string>>{
             {"--seed", "5"}, {"--dt-s", "1e-6"}, {"--checkpoint-every-s", "1"}, {"--vtk-every", "10"}, {"--feed-rate", "50"}}) {
        std::vector<std::string> args = {"--cases", cases.string(), "dem", "--all", "--out", (scratch() / "all-out").string(), "--quiet"};
        args.insert(args.end(), flag.begin(), flag.end());
        const Run run = run_tribo(args);
        BOOST_TEST(run.exit_code == 2, flag[0] << ": " << run.output);
        BOOST_TEST(has(run.output, flag[0]), run.output);
        BOOST_TEST(!fs::exists(scratch() / "all-out"));
    }
    // --no-near-field is honoured: the sample's resolved case and run.toml say so.
    std::string charged = sample;
    charged += "[charging]\nspecies_parameters = \"" + cases_dir + "/paper/species_params.csv\"\n";
    write_file(cases / "samples" / "a.toml", charged);
    const fs::path out = scratch() / "all-nf";
    const Run nf = run_tribo({"--cases", cases.string(), "dem", "--all", "--out", out.string(), "--quiet", "--no-near-field"});
    BOOST_TEST_REQUIRE(nf.exit_code == 0, nf.output);
    BOOST_TEST(!toml::find<bool>(parse_toml(out / "run.toml"), "near_field"));
    for (const auto& e : fs::directory_iterator(out))
        if (e.is_directory()) BOOST_TEST(has(read_file(e.path() / "case.toml"), "near_field = false"), e.path());
    write_file(cases / "samples" / "b.toml", charged);
    const Run twins = run_tribo({"--cases", cases.string(), "dem", "--all", "--out", (scratch() / "all-twins").string(), "--quiet"});
    BOOST_TEST(twins.exit_code == 2, twins.output);
    BOOST_TEST(has(twins.output, (cases / "samples" / "a.toml").string()));
    BOOST_TEST(has(twins.output, (cases / "samples" / "b.toml").string()));
    BOOST_TEST(!fs::exists(scratch() / "all-twins"));
}

BOOST_AUTO_TEST_SUITE_END()

struct CleanUp {
    ~CleanUp() {
        std::error_code ec;
        fs::remove_all(scratch(), ec);
    }
};
BOOST_TEST_GLOBAL_FIXTURE(CleanUp);
