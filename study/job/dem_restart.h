#pragma once
// The restart file of a DEM job, OUT.checkpoint (restart_path): a magic line, then the FNV-1a
// digest and size of the payload, then the payload: program version, engine, the resolved run
// (the case file's absolute path, the command line's overrides of seed, feed rate, time step
// and near field, the resolved case with canonical paths), the FNV-1a digest and size of every
// input file the run read, the original command line and time-step rule, then the run's state
// (our engine: dem/run; LIGGGHTS: dem/liggghts/checkpoint.h, whose own restart file lies beside
// it), our engine's charges (dem/charging) and contact events so far.
#include "dem/engine/contact_event.h"
#include "dem/engine/state_io.h"
#include "model/dem_case.h"

#include <cstdint>
#include <string>
#include <vector>

namespace tribo::study::job_steps {

// An input file of a run: what it is, its canonical path, and the FNV-1a digest and size of its bytes.
struct InputFileDigest {
    std::string role, path;
    std::uint64_t digest = 0, size = 0;
};

struct Restart {
    std::string version, engine;
    // The resolved run: the case file as loaded again on resuming, with these overrides applied.
    std::string case_path;  // absolute
    std::uint64_t seed = 0;
    double feed_rate = 0.0, dt_s = 0.0;
    bool near_field = true;
    std::string resolved_case;  // resolved_toml with canonical paths: compared on resuming
    std::string case_toml;      // resolved_toml as the run wrote it (case.toml of the resumed run)
    std::vector<InputFileDigest> inputs;
    std::string command_line, dt_rule;  // of the run that began, for the resumed run's run.toml
    std::string run_state, charges;
    std::vector<engine::ContactEventRecord> events;
};

// Every input file a run of `c` reads (case file, materials, declared unpublished inputs,
// charging parameter tables), with canonical paths and the digests of their bytes now.
std::vector<InputFileDigest> input_file_digests(const model::DemCase& c);
InputFileDigest file_digest(const std::string& role, const std::string& path);

// What does not change during a run of `c` on `engine` at dt_s: the restart file's fixed part.
Restart restart_header(const model::DemCase& c, double dt_s, const std::string& engine, const std::string& command_line,
                       const std::string& dt_rule);
// Refused (InputError naming the restart file of `out`, or the changed input file) if the
// resolved case, an input file or the time step changed since `saved` was written.
void check_restart_matches(const Restart& saved, const model::DemCase& c, double dt_s, const std::string& out);
// Refused (InputError naming the restart file) if a contact event of `saved` names a particle,
// species or wall the case does not have (n_walls: the charger's walls).
void check_restart_events(const Restart& saved, const model::DemCase& c, int n_walls, const std::string& out);

std::string restart_bytes(const Restart& s);
// The restart file of result folder `out`, written by `engine` ("tribo", "liggghts") with this
// program version; refused (InputError naming the file) otherwise, or if corrupt or truncated.
Restart read_restart(const std::string& out, const std::string& engine);
std::string read_bytes(const std::string& path);
// The restart file of `out` and any LIGGGHTS restart files beside it (a complete run: nothing to resume).
void remove_restart(const std::string& out);

}  // namespace tribo::study::job_steps
