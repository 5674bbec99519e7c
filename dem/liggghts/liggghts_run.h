#pragma once
// One charger run on LIGGGHTS, in-process through its library interface, on an MPI
// communicator: the deck of deck.h, our two fixes (contact_fix.h, feed_fix.h), and a
// driver that runs LIGGGHTS in chunks from one hold-up sample to the next (on our engine's
// steps), samples the hold-up, reports
// progress, and stops as our engine's run does (all left, clogged, time limit, a signal). The
// records made on each rank are gathered on rank 0, which alone gets a complete result.
#include "dem/engine/contact_event.h"
#include "dem/liggghts/deck.h"
#include "dem/run/charger_run.h"
#include "input/material_library.h"
#include "model/charge_channel.h"

#include <mpi.h>

#include "dem/records/vtu_writer.h"

#include <atomic>
#include <functional>
#include <string>
#include <vector>

namespace tribo::liggghts {

struct LiggghtsOptions {
    MPI_Comm comm = MPI_COMM_WORLD;
    double dt_s = 0.0;
    std::string work_dir;   // where the baffle mesh and LIGGGHTS' log go (rank 0 writes the mesh)
    const std::atomic<bool>* stop = nullptr;  // this rank's flag; a signal to any rank stops every rank at one step
    std::function<void(const run::RunProgress&)> progress;  // rank 0 only
    std::vector<model::ChargeChannel> channels;              // empty: no charging
    long max_steps = 0;         // > 0: stop after this many steps (benchmarks), as at the time limit
    bool walls_charge = true;   // false: the walls move no charge (checks of particle-particle exchange)
    // > 0: every this many steps the particles inside, gathered from every rank in id order, go to
    // `snapshot` on rank 0 with the step (the VTU series of our engine, dem/records/vtu_writer.h).
    long snapshot_every = 0;
    // Checkpoints (dem/liggghts/checkpoint.h): at a hold-up sample once `checkpoint_every_s` wall
    // seconds (rank 0's clock) have passed since the last, and when stopped. LIGGGHTS writes its
    // restart file as RESTART_BASE.liggghts-STEP (the one before is removed once the next state
    // has been handed over); `checkpoint` gets our state on rank 0, to be written atomically.
    double checkpoint_every_s = 0.0;
    std::string restart_base;
    std::function<void(const std::string& state)> checkpoint;
    const std::string* resume = nullptr;  // every rank: a state `checkpoint` was given; the run goes on from it
    std::function<void(const records::ParticleSnapshot&, long step)> snapshot;
};

struct LiggghtsResult {
    run::RunResult run;                              // complete on rank 0
    std::vector<engine::ContactEventRecord> events;  // every contact event, rank 0 (in end-time order)
    std::vector<std::vector<double>> exit_charge;    // [channel][id] [C], NaN if not left; rank 0
    int ranks = 1;
    double bookkeeping_seconds = 0.0;                // in our fixes, summed over the ranks
    long transfers = 0;
    long migrations = 0;                             // particles that changed rank, summed
    // The steps after the first chunk (whose `run` includes LIGGGHTS' set-up) and their wall time.
    long timed_steps = 0;
    double timed_seconds = 0.0;
};

LiggghtsResult run_liggghts(const model::DemCase& c, const run::ChargerModel& m, const input::MaterialLibrary& lib,
                            const LiggghtsOptions& o);

}  // namespace tribo::liggghts
