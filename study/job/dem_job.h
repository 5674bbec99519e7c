#pragma once
// One DEM run of a case into a result folder, as `tribo dem` does it; shared by `tribo sweep`.
#include "dem/records/run_summary.h"
#include "input/dem_case.h"
#include "io/result_folder.h"
#include "io/table.h"
#include "model/dem_case.h"

#include <atomic>
#include <string>

namespace tribo::study {

// The engine a job runs on: ours, or LIGGGHTS in-process under MPI (dem/liggghts, issue 16).
enum class DemEngine { tribo, liggghts };

struct DemJobOptions {
    DemEngine engine = DemEngine::tribo;
    std::string out;              // result folder; empty: write nothing (the run's figures only)
    bool quiet = false;
    long vtk_every = -1;          // <0: the case's value
    double dt_s = -1.0;           // <0: the case's value (0 there: the default rule)
    bool force_dt = false;        // run a given dt above twice the default rule (refused otherwise)
    io::Replace replace = io::Replace::refuse_complete;  // what may be done with an earlier result at `out`
    std::string command_line;
    const std::atomic<bool>* stop = nullptr;
    std::string progress_label;   // prefix of the progress line
    double checkpoint_every_s = 0.0;  // > 0: write OUT.checkpoint every this many wall seconds (and when stopped)
    bool resume = false;              // continue from OUT.checkpoint (case_of_restart gives its case)
};

// The restart file of a result folder (study/job/dem_restart.h says what it holds).
std::string restart_path(const std::string& out);
// The case a restart file was written for, loaded again from its file with the seed and feed it
// ran with; `dt_s` is set to the time step it used. Refused (InputError) if the file is not a
// restart file of this program, is corrupt, or its case or materials changed since.
// `materials`: the command's materials file for a case without a `materials =` line, as at the start.
model::DemCase case_of_restart(const std::string& out, double& dt_s, const input::MaterialsDefault& materials = {});

struct ChargeResult {
    std::string channel;                    // min, avg, max
    double bulk_exit_C = 0.0;               // sum of the charges of the particles that left
    std::vector<double> species_mean_exit_C;  // mean exit charge per species
    std::vector<double> exit_C;             // per particle id (NaN if still inside)
};

struct DemJobResult {
    run::RunResult run;
    records::RunSummary summary;
    std::string dt_rule;
    std::string folder;                     // where the records went (out, or out.interrupted); empty: none
    std::vector<ChargeResult> charges;      // empty without a [charging] section
    bool near_field = false;
    bool forces_applied = false;
    double max_force_to_weight = 0.0;       // largest |q E_near| / (m g) at a contact evaluation
    // Under MPI (the LIGGGHTS engine) only rank 0 holds the result and writes; other ranks
    // get writer = false and print nothing.
    bool writer = true;
    int ranks = 1;
    double bookkeeping_seconds = 0.0;       // LIGGGHTS: wall time in our per-step fixes, summed over ranks
};

// Whether this program was built with the LIGGGHTS engine.
bool liggghts_available();
// The exit code, after making sure that a failing rank does not leave the others waiting: under
// MPI with several ranks a non-zero code aborts them all (MPI_Abort); otherwise it is returned.
int exit_code_for_all_ranks(int code);
// This process's rank in MPI_COMM_WORLD (before MPI starts: the one mpirun gave it; 0 without mpirun).
int mpi_rank();
// Starts MPI on the paths that need it (the LIGGGHTS engine, the cross-check, the scale bench)
// and ends it at exit; our engine never needs it. Does nothing without the LIGGGHTS engine.
void ensure_mpi();

// Text block of the charge results (bulk and per-species, per channel).
std::string charge_text(const model::DemCase& c, const DemJobResult& r);

// Text block of the feed: the insertion mode and its figures, the insertions that waited for
// room, and the wall time per simulated second.
std::string feed_text(const model::DemCase& c, const DemJobResult& r);

DemJobResult run_dem_job(const model::DemCase& c, const DemJobOptions& o);

}  // namespace tribo::study
