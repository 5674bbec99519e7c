#include "scenario.h"

#include <fstream>
#include <sys/stat.h>
#include <random>
#include <sstream>
#include <stdexcept>

namespace tribo::fuzz {

namespace fs = std::filesystem;

namespace {

std::string read_file(const fs::path& p) {
    std::ifstream in(p, std::ios::binary);
    if (!in) throw std::runtime_error("cannot read " + p.string());
    std::ostringstream s;
    s << in.rdbuf();
    return s.str();
}
void write_file(const fs::path& p, const std::string& bytes) {
    std::ofstream out(p, std::ios::binary);
    out << bytes;
    if (!out) throw std::runtime_error("cannot write " + p.string());
}
std::string replace_all(std::string s, const std::string& from, const std::string& to) {
    for (std::size_t at = s.find(from); at != std::string::npos; at = s.find(from, at + to.size())) s.replace(at, from.size(), to);
    return s;
}

// Two species (so that the pair table is read), every key of docs/formats.md written out (so
// that every key can be mutated), 4 particles fed at 400/s and falling in at 0.5 m/s: all four
// leave within 0.3 s simulated (0.1-0.2 s of CPU), so every statistic of the records is defined.
const char* kTinyCase = R"(# fuzz base case: a tiny charged run of the optimised charger
[case]
name = "fuzz"
seed = 11
materials = "materials.toml"

[[species]]
name = "PTFE-1.59"
material = "PTFE"
radius_mm = 1.59
count = 2
initial_charge_C = -1.98e-12

[[species]]
name = "PA66-1.59"
material = "PA66"
radius_mm = 1.59
count = 2

[charger]
baffle = true
pitch_angle_deg = 270
baffle_height_mm = 45
baffle_thickness_mm = 1.0
tube_inner_diameter_mm = 19
tube_length_below_baffle_mm = 0
inlet_height_above_baffle_mm = 10
collar_height_above_inlet_mm = 20
wall_material = "Aluminium"

[feed]
mode = "plane"
rate_per_s = 400
inlet_speed_m_s = 0.5
inlet_lateral_speed_m_s = 0
inlet_position = "uniform"
stream_height_mm = 20
target_holdup = 0
region_solid_fraction = 0.25

[charging]
species_parameters = "species_params.csv"
pair_parameters = "pair_params.csv"
channels = ["min", "avg", "max"]
near_field = true
near_field_cutoff_mm = 11.25
baffle_images = true
tube_images = false
electrostatic_forces = false
force_update_steps = 50

[run]
dt_s = 0
max_time_s = 0.3
holdup_interval_s = 0.001
vtk_every_steps = 0
impact_speed_bound_m_s = 2.0
stall_time_s = 2.0
)";

const char* kShippedRun = "dem-results/samples/ssss-ptfe-1.59-baffle";

}  // namespace

std::string Scenario::relative_path(InputFile f) {
    switch (f) {
        case InputFile::case_file: return "case.toml";
        case InputFile::materials: return "materials.toml";
        case InputFile::species_params: return "species_params.csv";
        case InputFile::pair_params: return "pair_params.csv";
        case InputFile::contact_stats: return "dem/contact_stats.csv";
        case InputFile::particles: return "dem/particles.csv";
        case InputFile::dA_distribution: return "dem/dA_distribution.csv";
    }
    return "";
}

Scenario::Scenario(Command command) : command_(command) {
    std::random_device rd;
    root_ = fs::temp_directory_path() / ("tribo-fuzz-" + std::to_string(rd()) + "-" + std::to_string(rd()));
    fs::create_directories(root_);
    const fs::path cases = TRIBO_TEST_CASES_DIR;
    base_[InputFile::materials] = read_file(cases / "materials.toml");
    base_[InputFile::species_params] = read_file(cases / "paper/species_params.csv");
    base_[InputFile::pair_params] = read_file(cases / "paper/pair_params.csv");
    if (command == Command::dem) {
        base_[InputFile::case_file] = kTinyCase;
    } else {
        // The shipped sample with its files next to it.
        std::string c = read_file(cases / "samples/ssss-ptfe-1.59.toml");
        c = replace_all(c, "\"../materials.toml\"", "\"materials.toml\"");
        c = replace_all(c, "\"../paper/", "\"");
        // The declared unpublished inputs stay the shipped file (test_unpublished covers its errors).
        c = replace_all(c, "\"../unpublished.toml\"", "\"" + (cases / "unpublished.toml").string() + "\"");
        base_[InputFile::case_file] = c;
        for (InputFile f : {InputFile::contact_stats, InputFile::particles, InputFile::dA_distribution})
            base_[f] = read_file(cases / kShippedRun / fs::path(relative_path(f)).filename());
        base_summary_ = read_file(cases / kShippedRun / "summary.csv");
        base_dem_case_ = read_file(cases / kShippedRun / "case.toml");
    }
    // The default of case.materials, "../materials.toml", seen from a run folder: a case without
    // that key must still find a materials file.
    write_file(root_ / "materials.toml", base_.at(InputFile::materials));
}

Scenario::~Scenario() {
    std::error_code ec;
    fs::remove_all(root_, ec);
}

RunOutcome Scenario::run(const Mutant* m, double timeout_s, double term_after_s) {
    RunOutcome o;
    o.dir = root_ / ("run-" + std::to_string(runs_++));
    fs::create_directories(o.dir / "dem");
    for (const auto& [f, bytes] : base_) write_file(o.dir / relative_path(f), bytes);
    if (command_ == Command::reduced) {
        write_file(o.dir / "dem/summary.csv", base_summary_);
        write_file(o.dir / "dem/case.toml", base_dem_case_);  // the run's resolved case, checked against case.toml
    }
    if (m) {
        const fs::path target = o.dir / relative_path(m->file);
        fs::remove(target);
        if (m->form == Form::bytes) write_file(target, m->bytes);
        if (m->form == Form::directory) fs::create_directory(target);
        if (m->form == Form::device) fs::create_symlink("/dev/zero", target);
        // Only created, never opened here: the test itself never waits for a writer.
        if (m->form == Form::fifo && ::mkfifo(target.c_str(), 0644) != 0)
            throw std::runtime_error("cannot create the FIFO " + target.string());
        if (m->form == Form::sparse) {
            write_file(target, "");
            fs::resize_file(target, m->sparse_bytes);
        }
    }
    std::vector<std::string> argv = {TRIBO_EXECUTABLE};
    const std::string case_path = (o.dir / "case.toml").string(), out = (o.dir / "out").string();
    if (command_ == Command::dem) {
        argv.insert(argv.end(), {"dem", case_path, "--out", out, "--quiet"});
    } else {
        // Two replicates and no prediction interval: the reading and one pass of the model.
        argv.insert(argv.end(), {"reduced", case_path, "--dem", (o.dir / "dem").string(), "--out", out, "--replicates", "2",
                                 "--interval-draws", "0"});
    }
    o.child = run_child(argv, (o.dir / "stdout.txt").string(), (o.dir / "stderr.txt").string(), timeout_s, term_after_s);
    o.out = read_file(o.dir / "stdout.txt");
    o.err = read_file(o.dir / "stderr.txt");
    return o;
}

}  // namespace tribo::fuzz
