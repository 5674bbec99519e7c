#pragma once
// The restart file of a DEM job, OUT.checkpoint (restart_path): a magic line, then the FNV-1a
// digest and size of the payload, then the payload: program version, engine, case file, seed,
// feed rate, time step, resolved case, materials file bytes, the run's state (our engine:
// dem/run; LIGGGHTS: dem/liggghts/checkpoint.h, whose own restart file lies beside it), our
// engine's charges (dem/charging) and contact events so far.
#include "dem/engine/contact_event.h"
#include "dem/engine/state_io.h"
#include "model/dem_case.h"

#include <cstdint>
#include <string>
#include <vector>

namespace tribo::study::detail {

struct Restart {
    std::string version, engine, case_path, resolved_case, materials, run_state, charges;
    std::uint64_t seed = 0;
    double feed_rate = 0.0, dt_s = 0.0;
    std::vector<engine::ContactEventRecord> events;
};

// What does not change during a run of `c` on `engine` at dt_s: the restart file's fixed part.
Restart restart_header(const model::DemCase& c, double dt_s, const std::string& engine);
// Refused (InputError naming the restart file of `out`) if the case, its materials file or the
// time step changed since `saved` was written.
void check_restart_matches(const Restart& saved, const model::DemCase& c, double dt_s, const std::string& out);

std::string restart_bytes(const Restart& s);
// The restart file of result folder `out`, written by `engine` ("tribo", "liggghts") with this
// program version; refused (InputError naming the file) otherwise, or if corrupt or truncated.
Restart read_restart(const std::string& out, const std::string& engine);
std::string read_bytes(const std::string& path);
// The restart file of `out` and any LIGGGHTS restart files beside it (a complete run: nothing to resume).
void remove_restart(const std::string& out);

}  // namespace tribo::study::detail
