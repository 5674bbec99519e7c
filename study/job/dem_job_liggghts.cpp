// A DEM job on the LIGGGHTS engine: the same case, time step and records as our
// engine's job (dem_job.cpp), the run itself in dem/liggghts under MPI. Rank 0 alone writes.
#include "study/job/dem_job_steps.h"
#include "study/job/dem_restart.h"

#include "dem/charging/charging_setup.h"
#include "io/interrupt.h"
#include "io/progress.h"
#include "model/input_error.h"

#ifdef TRIBO_HAVE_LIGGGHTS
#include "dem/liggghts/checkpoint.h"
#include "dem/liggghts/deck.h"
#include "dem/liggghts/liggghts_run.h"
#include "dem/records/event_log.h"
#include "dem/records/run_summary.h"
#endif

#include <fmt/format.h>

#include <cstdlib>
#include <exception>
#include <filesystem>
#include <iostream>
#include <memory>

namespace tribo::study {

namespace {
// The rank mpirun gave this process (Open MPI, PMIx, MPICH name it in the environment), for the
// errors met before MPI is started (a case that does not load): 0 when not started by mpirun.
int rank_from_launcher() {
    for (const char* name : {"OMPI_COMM_WORLD_RANK", "PMIX_RANK", "PMI_RANK"})
        if (const char* v = std::getenv(name)) return std::atoi(v);
    return 0;
}
}  // namespace

#ifdef TRIBO_HAVE_LIGGGHTS

bool liggghts_available() { return true; }

void ensure_mpi() {
    int started = 0;
    MPI_Initialized(&started);
    if (started) return;
    MPI_Init(nullptr, nullptr);
    std::atexit([] {
        int ended = 0;
        MPI_Finalized(&ended);
        if (!ended) MPI_Finalize();
    });
}

int exit_code_for_all_ranks(int code) {
    int started = 0, ended = 0, size = 1;
    MPI_Initialized(&started);
    MPI_Finalized(&ended);
    if (code == 0 || !started || ended) return code;
    // Stopped by a signal: the ranks agreed on where to stop (every rank's flag is reduced at the
    // same step, dem/liggghts/liggghts_run.cpp), so no rank waits for another and each ends MPI
    // normally, with the signal's code and without MPI_Abort's report.
    if (io::interrupting_signal() != 0 && code == 128 + io::interrupting_signal()) return code;
    MPI_Comm_size(MPI_COMM_WORLD, &size);
    if (size > 1) MPI_Abort(MPI_COMM_WORLD, code);
    return code;
}

int mpi_rank() {
    int started = 0, ended = 0, rank = 0;
    MPI_Initialized(&started);
    MPI_Finalized(&ended);
    if (!started || ended) return rank_from_launcher();
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    return rank;
}

namespace {
// Every rank waits here until rank 0 has written the records: mpirun ends the whole job as soon
// as one rank exits with a non-zero code (143 after SIGTERM), which would kill rank 0 half-way
// through writing. Skipped while an exception is on its way out (rank 0's error then ends the job).
struct RanksEndTogether {
    ~RanksEndTogether() {
        if (std::uncaught_exceptions() == 0) MPI_Barrier(MPI_COMM_WORLD);
    }
};
}  // namespace

namespace job_steps {

namespace {
constexpr const char* liggghts_restart_role = "LIGGGHTS restart file";
}

DemJobResult run_liggghts_job(const model::DemCase& c, const DemJobOptions& o, const input::MaterialLibrary& lib,
                              const run::ChargerModel& model, double dt_s, DemJobResult result) {
    const auto refuse = [](const std::string& key, const std::string& value, const std::string& why) {
        throw InputError("command line", key, value, "with --engine liggghts: " + why);
    };
    const long vtk_every = o.vtk_every >= 0 ? o.vtk_every : c.run.vtk_every_steps;
    if (o.checkpoint_every_s > 0.0 && vtk_every > 0)
        throw InputError("command line", "--checkpoint-every-s", fmt::format("{}", o.checkpoint_every_s),
                         "VTK snapshots are not kept across a restart: give --vtk-every 0");
    if (o.resume && vtk_every > 0)
        throw InputError("command line", "--vtk-every", fmt::format("{}", vtk_every),
                         "VTK snapshots are not kept across a restart: a resumed run writes none");
    if (o.out.empty()) refuse("--out", "", "give the result folder (the LIGGGHTS log and mesh go there)");
    liggghts::check_liggghts_case(c, lib);  // before anything is written or started
    ensure_mpi();
    int rank = 0;
    MPI_Comm_rank(MPI_COMM_WORLD, &rank);
    MPI_Comm_size(MPI_COMM_WORLD, &result.ranks);
    result.writer = rank == 0;
    const bool talk = rank == 0 && !o.quiet;
    if (talk)
        std::cerr << fmt::format("{}{}: LIGGGHTS on {} rank(s), dt = {:.4e} s ({}), {} particles, seed {}\n",
                                 o.progress_label, c.name, result.ranks, dt_s, result.dt_rule, c.total_particles(), c.seed);

    // Rank 0 stages the result folder; LIGGGHTS' log and the baffle mesh are written into it.
    std::unique_ptr<io::StagedDirectory> dir;
    std::string work;
    if (rank == 0) {
        dir = std::make_unique<io::StagedDirectory>(o.out, o.replace);
        work = dir->file("").string();
    }
    int n = static_cast<int>(work.size());
    MPI_Bcast(&n, 1, MPI_INT, 0, MPI_COMM_WORLD);
    work.resize(n);
    MPI_Bcast(work.data(), n, MPI_CHAR, 0, MPI_COMM_WORLD);

    liggghts::LiggghtsOptions lo;
    lo.dt_s = dt_s;
    lo.work_dir = work;
    lo.stop = o.stop;
    if (c.charging.enabled) lo.channels = charging::load_channels(c);
    lo.snapshot_every = vtk_every;
    if (rank == 0 && lo.snapshot_every > 0) lo.snapshot = vtu_series(*dir, model);
    // Restarts: LIGGGHTS' restart file plus our state (dem/liggghts/checkpoint.h) in the same
    // restart file as our engine's (study/job/dem_restart.h); every rank reads it to resume.
    lo.restart_base = restart_path(o.out);
    Restart saved;
    if (o.resume) {
        saved = read_restart(o.out, "liggghts");
        check_restart_matches(saved, c, dt_s, o.out);
        try {
            liggghts::DriverState::from_bytes(saved.run_state)
                .check_fits(static_cast<int>(c.total_particles()), static_cast<int>(c.species.size()),
                            static_cast<int>(lo.channels.size()), model.walls.count());
        } catch (const engine::StateError& e) {
            throw InputError(restart_path(o.out), "(restart file)", o.out, e.what());
        }
        lo.resume = &saved.run_state;
        result.dt_rule = saved.dt_rule;  // the rule that chose the time step when the run began
    }
    if (o.checkpoint_every_s > 0.0) {
        lo.checkpoint_every_s = o.checkpoint_every_s;
        Restart header = o.resume ? saved : restart_header(c, dt_s, "liggghts", o.command_line, result.dt_rule);
        std::erase_if(header.inputs, [](const InputFileDigest& f) { return f.role == liggghts_restart_role; });
        lo.checkpoint = [file = restart_path(o.out), fixed = std::move(header)](const std::string& state) {
            Restart s = fixed;
            s.run_state = state;
            // LIGGGHTS' restart file of this checkpoint, complete by now, bound to it like an input file.
            s.inputs.push_back(
                file_digest(liggghts_restart_role, liggghts::liggghts_restart_file(file, liggghts::DriverState::from_bytes(state).step)));
            io::write_file_atomically(file, restart_bytes(s));
        };
    }
    if (talk) {
        const std::string label = o.progress_label;
        lo.progress = [label](const run::RunProgress& p) {
            std::cerr << label
                      << io::progress_line(double(p.exited) / std::max(1, p.total), p.wall_seconds,
                                           fmt::format("{}/{} out, t = {:.3f} s", p.exited, p.total, p.sim_time_s))
                      << std::flush;
        };
    }
    liggghts::LiggghtsResult lr;
    try {
        lr = liggghts::run_liggghts(c, model, lib, lo);
    } catch (const engine::StateError& e) {  // the restart state does not fit this case
        throw InputError(restart_path(o.out), "(restart file)", o.out, e.what());
    }
    if (talk) std::cerr << "\n";
    const RanksEndTogether together;  // the result is in place before any rank ends
    if (rank != 0) return result;  // rank 0 holds the gathered records
    if (o.resume)  // every particle inserted has its record (a restart state could claim more)
        for (std::size_t id = 0; id < lr.run.particles.size(); ++id)
            if (lr.run.particles[id].id != static_cast<int>(id) || lr.run.particles[id].species < 0 ||
                lr.run.particles[id].species >= static_cast<int>(c.species.size()))
                throw InputError(restart_path(o.out), "(restart file)", o.out,
                                 fmt::format("particle {} has no record after the resumed run: the restart state does "
                                             "not fit the case",
                                             id));
    result.run = std::move(lr.run);
    result.bookkeeping_seconds = lr.bookkeeping_seconds;
    std::vector<std::string> channel_names;
    for (const model::ChargeChannel& ch : lo.channels) channel_names.push_back(ch.name);
    collect_charges(c, channel_names, [&](int ch, int id) { return lr.exit_charge[ch][id]; }, result);
    result.near_field = false;
    result.summary = records::summarize(result.run);
    std::vector<std::string> names;
    for (const auto& s : model.species) names.push_back(s.name);
    {
        records::EventLog log(dir->file("events.csv").string(), names, &model.walls);
        for (const engine::ContactEventRecord& e : lr.events) log.on_contact_end(e);
        log.flush();
    }
    write_records(*dir, c, o, names, lr.events, dt_s, "liggghts", o.resume ? &saved : nullptr, result);
    return result;
}

}  // namespace job_steps

#else

bool liggghts_available() { return false; }
int exit_code_for_all_ranks(int code) { return code; }
int mpi_rank() { return rank_from_launcher(); }
void ensure_mpi() {}

namespace job_steps {
DemJobResult run_liggghts_job(const model::DemCase&, const DemJobOptions&, const input::MaterialLibrary&,
                              const run::ChargerModel&, double, DemJobResult) {
    throw InputError("command line", "--engine", "liggghts",
                     "this tribo was built without the LIGGGHTS engine (libliggghts-dev and MPI were not found): "
                     "run tools/bootstrap.sh, which installs them, and rebuild");
}
}  // namespace job_steps

#endif

}  // namespace tribo::study
