#pragma once
// A LIGGGHTS run's checkpoint: LIGGGHTS' own restart file (the atoms, our per-atom properties and
// the pair and mesh contact histories, which hold our pair bookkeeping) plus this driver's state:
// the counts, the hold-up samples, the feed's position and generator, and every rank's records so
// far (finished particles, contact events, counters), which rank 0 takes back on resuming.
#include "dem/engine/state_io.h"
#include "dem/liggghts/run_state.h"
#include "dem/run/charger_run.h"

#include <string>
#include <vector>

namespace tribo::liggghts {

struct DriverState {
    long long step = 0;               // the step LIGGGHTS' restart file was written at
    int inserted = 0, exited = 0, escaped = 0;
    long delayed_insertions = 0;
    double last_exit_s = 0.0;
    std::vector<run::HoldupSample> holdup;
    std::string feed;                 // FeedFix::save_state
    std::vector<std::string> records; // pack_records of every rank
    std::string bytes() const;
    static DriverState from_bytes(const std::string& bytes);  // throws std::runtime_error if malformed
    // Throws std::runtime_error unless every count and index fits a case of `total` particles,
    // `species` species, `channels` charge channels and `walls` walls (the records' ids,
    // species and walls, the counts of inserted, exited and escaped particles).
    void check_fits(int total, int species, int channels, int walls) const;
};

// LIGGGHTS' restart file of a checkpoint at `step`, beside our restart file RESTART_BASE
// (LiggghtsOptions::restart_base): derived, never stored, so a run resumes from any working directory.
std::string liggghts_restart_file(const std::string& restart_base, long long step);

// This rank's finished particles, contact events and counters as bytes; appended back to a
// RunState by unpack_records (every rank's, on rank 0: at the end of a run and on resuming).
std::string pack_records(const RunState& s);
void unpack_records(const std::string& bytes, RunState& s);

}  // namespace tribo::liggghts
