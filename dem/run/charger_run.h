#pragma once
// One charger run: particles fed as the case's [feed] says (insertion.h: a stream at the inlet
// plane, falling back to the slab above it when the plane is full; the whole sample generated
// above the baffle at t = 0; or a target hold-up kept inside), the engine stepped until
// every particle has dropped out of the tube's open bottom (or the time limit), with the hold-up
// sampled and progress reported. Deterministic for a given seed.
#include "dem/engine/engine.h"
#include "dem/run/charger_setup.h"

#include <atomic>
#include <cstdint>
#include <functional>
#include <string>
#include <vector>

namespace tribo::run {

struct HoldupSample {
    double t_s;
    int particles;
};

struct RunProgress {
    double sim_time_s;
    int inserted, exited, total;
    double wall_seconds;
};

struct RunOptions {
    std::uint64_t seed = 1;
    const std::atomic<bool>* stop = nullptr;                // set (e.g. by SIGINT) to end the run early
    std::function<void(const RunProgress&)> progress;        // called about twice a second
    std::function<void(const engine::Engine&)> snapshot;     // called every `snapshot_every` steps
    long snapshot_every = 0;
    // Restart files: every `checkpoint_every_s` seconds of wall time, and once more when `stop`
    // ends the run, `checkpoint` receives the run's whole state (engine, random generator, feed
    // and records so far). `resume`, if set, is such a state: the run continues from it and gives,
    // bit for bit, what the uninterrupted run gives.
    double checkpoint_every_s = 0.0;
    std::function<void(const std::string& state)> checkpoint;
    const std::string* resume = nullptr;
    // Body forces beyond gravity and the contacts (the charge tracker's electrostatic forces).
    engine::BodyForces* body_forces = nullptr;
};

struct RunResult {
    std::vector<engine::ParticleStats> particles;  // every inserted particle, by id
    std::vector<HoldupSample> holdup;
    engine::EnergyAccount energy_start, energy_end;
    long steps = 0;
    double dt_s = 0.0, sim_time_s = 0.0, wall_seconds = 0.0;
    int total = 0;                              // particles the case feeds
    int inserted = 0, exited = 0, escaped = 0;  // escaped: left other than through the bottom
    std::vector<int> escaped_ids;               // ids of the escaped particles (their t_exit stays < 0)
    long delayed_insertions = 0;                // steps at which a due particle found no room (plane and slab)
    bool interrupted = false, time_limit_reached = false;
    bool clogged = false;  // particles inside, none left for the case's stall time
    long contact_evaluations = 0, wall_queries = 0, neighbour_builds = 0;
    double worst_overlap_ratio = 0.0;        // over isolated contacts (overlap_check.h)
    long isolated_contacts = 0, shared_contacts = 0;
    // The energy account and the overlap check above are our engine's; false for a run on
    // another engine (LIGGGHTS), whose records then leave them empty rather than show zeros.
    bool engine_diagnostics = true;
};

// Why a run gives no complete record, or "" when every particle the case feeds was inserted and
// left (through the bottom, or escaped: that is a failed physical check, not an incomplete run).
// "clogged", "time limit", "interrupted" or "incomplete", each with its counts: such a run is
// written and reported, but its figures cover only the particles that left early, so no study
// averages it (study/campaigns/sweep.h, fit_study.h, sensitivity.h) and tribo exits with
// io::exit_run_incomplete.
std::string incomplete_reason(const RunResult& r);

RunResult run_charger(const model::DemCase& c, const ChargerModel& m, const engine::EngineSettings& settings,
                      engine::EngineObserver* observer, const RunOptions& options);

}  // namespace tribo::run
