// The restart file of a DEM job (study/dem_restart.h).
#include "study/dem_restart.h"

#include "cases/dem_case.h"
#include "model/input_error.h"
#include "study/dem_job.h"
#include "numerics/byte_digest.h"
#include "study/context.h"

#include <filesystem>
#include <fstream>
#include <sstream>
#include <string_view>

namespace tribo::study::detail {

namespace fs = std::filesystem;

namespace {
// 2: contact events carry their overlap; 3: the engine that wrote it.
constexpr std::string_view restart_magic = "tribo restart file, version 3\n";
}  // namespace

std::string read_bytes(const std::string& path) {
    std::ifstream in(path, std::ios::binary);
    std::stringstream s;
    s << in.rdbuf();
    return s.str();
}


std::string restart_bytes(const Restart& s) {
    engine::StateWriter w;
    w.str(s.version), w.str(s.engine), w.str(s.case_path), w.pod(s.seed), w.pod(s.feed_rate), w.pod(s.dt_s), w.str(s.resolved_case);
    w.str(s.materials), w.str(s.run_state), w.str(s.charges), w.vec(s.events);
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
        numerics::ByteDigest d;
        d.add(payload.data(), payload.size());
        if (d.h != digest) throw bad("fails its checksum (corrupted)");
        engine::StateReader r(payload);
        r.str(s.version), r.str(s.engine), r.str(s.case_path), r.pod(s.seed), r.pod(s.feed_rate), r.pod(s.dt_s), r.str(s.resolved_case);
        r.str(s.materials), r.str(s.run_state), r.str(s.charges), r.vec(s.events);
        if (!r.done()) throw bad("has trailing bytes");
    } catch (const std::runtime_error& e) {
        if (dynamic_cast<const InputError*>(&e)) throw;
        throw bad(e.what());
    }
    if (s.version != program_version())
        throw bad("was written by tribo " + s.version + ", this is " + program_version() + ": rerun from the start");
    if (!engine.empty() && s.engine != engine)
        throw bad("was written by the " + s.engine + " engine: resume it with --engine " + s.engine);
    return s;
}

Restart restart_header(const model::DemCase& c, double dt_s, const std::string& engine) {
    Restart r;
    r.version = program_version();
    r.engine = engine;
    r.case_path = c.path;
    r.seed = c.seed;
    r.feed_rate = c.feed.rate_per_s;
    r.dt_s = dt_s;
    r.resolved_case = cases::resolved_toml(c);
    r.materials = read_bytes(c.materials_path);
    return r;
}

void check_restart_matches(const Restart& saved, const model::DemCase& c, double dt_s, const std::string& out) {
    if (saved.resolved_case != cases::resolved_toml(c) || saved.materials != read_bytes(c.materials_path) || saved.dt_s != dt_s)
        throw InputError(restart_path(out), "(restart file)", saved.case_path,
                         "the case, its materials file or the time step changed since the checkpoint: rerun from the start");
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

}  // namespace tribo::study::detail
