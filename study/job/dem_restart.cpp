// The restart file of a DEM job (study/job/dem_restart.h).
#include "study/job/dem_restart.h"

#include "input/dem_case.h"
#include "model/input_error.h"
#include "numerics/byte_digest.h"
#include "study/core/context.h"
#include "study/job/dem_job.h"

#include <fmt/format.h>

#include <cmath>
#include <filesystem>
#include <fstream>
#include <sstream>
#include <string_view>

namespace tribo::study::job_steps {

namespace fs = std::filesystem;

namespace {
// 2: contact events carry their overlap; 3: the engine that wrote it; 4: the resolved run, the
// digests of the input files, the original command line and time-step rule.
constexpr std::string_view restart_magic = "tribo restart file, version 4\n";

std::string canonical(const std::string& path) {
    if (path.empty()) return path;
    std::error_code ec;
    const fs::path p = fs::weakly_canonical(fs::absolute(path, ec), ec);
    return ec ? fs::absolute(path).lexically_normal().string() : p.string();
}

// The resolved case with every file it names canonical: the same text whatever the working
// directory the case was loaded from.
std::string comparable_toml(model::DemCase c) {
    for (std::string* p : {&c.path, &c.materials_path, &c.unpublished_path, &c.charging.species_parameters,
                           &c.charging.pair_parameters})
        *p = canonical(*p);
    return input::resolved_toml(c);
}

std::uint64_t digest_of(const std::string& bytes) {
    numerics::ByteDigest d;
    d.add(bytes.data(), bytes.size());
    return d.h;
}

void write_inputs(engine::StateWriter& w, const std::vector<InputFileDigest>& inputs) {
    w.pod(static_cast<std::uint64_t>(inputs.size()));
    for (const InputFileDigest& f : inputs) w.str(f.role), w.str(f.path), w.pod(f.digest), w.pod(f.size);
}

void read_inputs(engine::StateReader& r, std::vector<InputFileDigest>& inputs) {
    std::uint64_t n = 0;
    r.pod(n);
    // A run reads at most five input files (input_file_digests), six with LIGGGHTS' restart file.
    if (n > 16) throw std::runtime_error(fmt::format("names {} input files (a run reads at most 6)", n));
    inputs.resize(static_cast<std::size_t>(n));
    for (InputFileDigest& f : inputs) r.str(f.role), r.str(f.path), r.pod(f.digest), r.pod(f.size);
}
}  // namespace

std::string read_bytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}

std::vector<InputFileDigest> input_file_digests(const model::DemCase& c) {
    std::vector<std::pair<std::string, std::string>> files = {{"case file", c.path}, {"materials", c.materials_path}};
    if (!c.unpublished_path.empty()) files.emplace_back("declared inputs", c.unpublished_path);
    if (c.charging.enabled) {
        files.emplace_back("charging.species_parameters", c.charging.species_parameters);
        if (!c.charging.pair_parameters.empty()) files.emplace_back("charging.pair_parameters", c.charging.pair_parameters);
    }
    std::vector<InputFileDigest> out;
    for (const auto& [role, path] : files) out.push_back(file_digest(role, path));
    return out;
}

InputFileDigest file_digest(const std::string& role, const std::string& path) {
    const std::string bytes = read_bytes(path);
    return {role, canonical(path), digest_of(bytes), bytes.size()};
}

std::string restart_bytes(const Restart& s) {
    engine::StateWriter w;
    w.str(s.version), w.str(s.engine), w.str(s.case_path), w.pod(s.seed), w.pod(s.feed_rate), w.pod(s.dt_s);
    w.pod(static_cast<char>(s.near_field)), w.str(s.resolved_case), w.str(s.case_toml);
    write_inputs(w, s.inputs);
    w.str(s.command_line), w.str(s.dt_rule), w.str(s.run_state), w.str(s.charges), w.vec(s.events);
    numerics::ByteDigest d;
    d.add(w.bytes().data(), w.bytes().size());
    engine::StateWriter head;
    head.pod(d.h), head.pod(static_cast<std::uint64_t>(w.bytes().size()));
    return std::string(restart_magic) + head.bytes() + w.bytes();
}

Restart read_restart(const std::string& out, const std::string& engine) {
    const std::string path = restart_path(out);
    std::error_code ec;
    if (!fs::is_regular_file(path, ec)) throw InputError(path, "--resume", out, "no restart file beside this result folder");
    const std::string bytes = read_bytes(path);
    const auto bad = [&](const std::string& why) { return InputError(path, "(restart file)", out, why); };
    if (bytes.compare(0, restart_magic.size(), restart_magic) != 0) throw bad("is not a tribo restart file of this version");
    const std::string rest = bytes.substr(restart_magic.size());
    Restart s;
    try {
        engine::StateReader head(rest);
        std::uint64_t digest = 0, size = 0;
        head.pod(digest), head.pod(size);
        const std::size_t at = 2 * sizeof(std::uint64_t);
        if (rest.size() - at != size) throw bad("is truncated or has trailing bytes");
        const std::string payload = rest.substr(at);
        if (digest_of(payload) != digest) throw bad("fails its checksum (corrupted)");
        engine::StateReader r(payload);
        char near_field = 1;
        r.str(s.version), r.str(s.engine), r.str(s.case_path), r.pod(s.seed), r.pod(s.feed_rate), r.pod(s.dt_s);
        r.pod(near_field), r.str(s.resolved_case), r.str(s.case_toml);
        s.near_field = near_field != 0;
        read_inputs(r, s.inputs);
        r.str(s.command_line), r.str(s.dt_rule), r.str(s.run_state), r.str(s.charges), r.vec(s.events);
        if (!r.done()) throw bad("has trailing bytes");
    } catch (const std::runtime_error& e) {
        if (dynamic_cast<const InputError*>(&e)) throw;
        throw bad(e.what());
    }
    if (s.version != program_version())
        throw bad("was written by tribo " + s.version + ", this is " + program_version() + ": rerun from the start");
    if (s.engine != "tribo" && s.engine != "liggghts") throw bad("names an unknown engine");
    if (!engine.empty() && s.engine != engine)
        throw bad("was written by the " + s.engine + " engine: resume it with --engine " + s.engine);
    // The overrides of the run, within the limits the command line puts on them (app/cli_dem.cpp).
    if (!(s.dt_s > 0.0 && std::isfinite(s.dt_s)) || !(s.feed_rate > 0.0 && std::isfinite(s.feed_rate)) ||
        s.seed > model::max_seed)
        throw bad(fmt::format("holds a time step, feed rate or seed no run has ({} s, {} /s, {})", s.dt_s, s.feed_rate, s.seed));
    if (s.inputs.empty() || s.inputs.front().role != "case file") throw bad("does not name its case file first");
    // Every input file as the run read it: a changed one is refused by name before anything is loaded.
    for (const InputFileDigest& f : s.inputs) {
        const std::string now = read_bytes(f.path);
        if (now.size() != f.size || digest_of(now) != f.digest)
            throw InputError(f.path, f.role, path,
                             fmt::format("this input file changed since the checkpoint was written ({} bytes then, {} now; "
                                         "FNV-1a digest differs): restore it or rerun from the start",
                                         f.size, now.size()));
    }
    return s;
}

Restart restart_header(const model::DemCase& c, double dt_s, const std::string& engine, const std::string& command_line,
                       const std::string& dt_rule) {
    Restart r;
    r.version = program_version();
    r.engine = engine;
    // Absolute, not canonical: the case's relative paths resolve as they did, through any symlink.
    r.case_path = fs::absolute(c.path).lexically_normal().string();
    r.seed = c.seed;
    r.feed_rate = c.feed.rate_per_s;
    r.dt_s = dt_s;
    r.near_field = c.charging.near_field;
    r.resolved_case = comparable_toml(c);
    r.case_toml = input::resolved_toml(c);
    r.inputs = input_file_digests(c);
    r.command_line = command_line;
    r.dt_rule = dt_rule;
    return r;
}

void check_restart_matches(const Restart& saved, const model::DemCase& c, double dt_s, const std::string& out) {
    const std::vector<InputFileDigest> now = input_file_digests(c);
    for (const InputFileDigest& f : now) {
        bool same = false;
        for (const InputFileDigest& g : saved.inputs) same = same || (g.path == f.path && g.digest == f.digest && g.size == f.size);
        if (!same)
            throw InputError(f.path, f.role, restart_path(out),
                             "this input file is not the one the checkpoint's run read (changed since the checkpoint): "
                             "restore it or rerun from the start");
    }
    if (saved.resolved_case != comparable_toml(c) || saved.dt_s != dt_s)
        throw InputError(restart_path(out), "(restart file)", saved.case_path,
                         "the resolved case or the time step changed since the checkpoint: rerun from the start");
}

void check_restart_events(const Restart& saved, const model::DemCase& c, int n_walls, const std::string& out) {
    const long long total = c.total_particles();
    const int ns = static_cast<int>(c.species.size());
    for (std::size_t k = 0; k < saved.events.size(); ++k) {
        const engine::ContactEventRecord& e = saved.events[k];
        const bool ok = engine::valid_bool(e.wall) && engine::valid_bool(e.isolated) && e.particle_i >= 0 && e.particle_i < total && e.species_i >= 0 && e.species_i < ns &&
                        (e.wall ? e.particle_j == -1 && e.species_j == -1 && e.wall_index >= 0 && e.wall_index < n_walls
                                : e.particle_j >= 0 && e.particle_j < total && e.species_j >= 0 && e.species_j < ns &&
                                      e.wall_index == -1);
        if (!ok)
            throw InputError(restart_path(out), "(restart file)", out,
                             fmt::format("contact event {} names a particle, species or wall this case does not have", k));
    }
}

void remove_restart(const std::string& out) {
    std::error_code ec;
    const fs::path file = restart_path(out);
    fs::remove(file, ec);
    // LIGGGHTS' restart files beside it (dem/liggghts/checkpoint.h), named FILE.liggghts-STEP.
    const std::string prefix = file.filename().string() + ".liggghts-";
    const fs::path parent = file.parent_path().empty() ? fs::path(".") : file.parent_path();
    for (const fs::directory_entry& e : fs::directory_iterator(parent, ec))
        if (e.path().filename().string().rfind(prefix, 0) == 0) fs::remove(e.path(), ec);
}

}  // namespace tribo::study::job_steps
