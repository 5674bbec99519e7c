#include "dem/liggghts/liggghts_run.h"

#include "dem/engine/state_io.h"
#include "dem/geometry/stl_writer.h"
#include "dem/liggghts/checkpoint.h"
#include "dem/liggghts/contact_fix.h"
#include "dem/liggghts/deck.h"
#include "dem/liggghts/feed_fix.h"
#include "dem/liggghts/properties.h"
#include "dem/run/insertion.h"
#include "model/input_error.h"

#include "atom.h"
#include "fix_property_atom.h"
#include "lammps.h"
#include "library.h"
#include "modify.h"
#include "update.h"

#include <fmt/format.h>
#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include <algorithm>
#include <chrono>
#include <cmath>
#include <filesystem>
#include <limits>
#include <memory>
#include <optional>
#include <stdexcept>

namespace tribo::liggghts {

namespace {
struct RngDeleter {
    void operator()(gsl_rng* r) const { gsl_rng_free(r); }
};

// Ends the LIGGGHTS instance however the run ends (its destructor frees our fixes with the rest).
struct Instance {
    void* handle = nullptr;
    ~Instance() {
        if (handle) lammps_close(handle);
    }
    LAMMPS_NS::LAMMPS* lmp() const { return static_cast<LAMMPS_NS::LAMMPS*>(handle); }
    void command(const std::string& s) const { lammps_command(handle, const_cast<char*>(s.c_str())); }
};

// read_restart of a file that is not there would end the process inside LIGGGHTS: say so first.
void cmd_or_throw(const Instance& lg, const std::string& cmd) {
    const std::string file = cmd.substr(cmd.find(' ') + 1);
    std::error_code ec;
    if (!std::filesystem::is_regular_file(file, ec)) throw std::runtime_error(file + ": LIGGGHTS' restart file is missing");
    lg.command(cmd);
}

// Bytes of one rank's records, and all ranks' gathered on rank 0.
std::vector<std::string> gather_bytes(const std::string& mine, MPI_Comm comm) {
    int rank = 0, size = 1;
    MPI_Comm_rank(comm, &rank);
    MPI_Comm_size(comm, &size);
    const int n = static_cast<int>(mine.size());
    std::vector<int> counts(size), displs(size, 0);
    MPI_Gather(&n, 1, MPI_INT, counts.data(), 1, MPI_INT, 0, comm);
    std::string all;
    if (rank == 0) {
        for (int r = 1; r < size; ++r) displs[r] = displs[r - 1] + counts[r - 1];
        all.resize(static_cast<std::size_t>(displs.back()) + counts.back());
    }
    MPI_Gatherv(mine.data(), n, MPI_CHAR, all.data(), counts.data(), displs.data(), MPI_CHAR, 0, comm);
    std::vector<std::string> out;
    if (rank == 0)
        for (int r = 0; r < size; ++r) out.push_back(all.substr(displs[r], counts[r]));
    return out;
}
// The particles inside (not yet exited) on every rank, on rank 0 in id order: positions,
// velocities, radii, species, ids, contact counts and each channel's charge.
records::ParticleSnapshot gather_snapshot(LAMMPS_NS::LAMMPS* lmp, const RunState& s, double t, MPI_Comm comm) {
    const LAMMPS_NS::Atom* a = lmp->atom;
    double** q = property_fix(lmp, charge_property)->array_atom;
    double** w = property_fix(lmp, wall_property)->array_atom;
    const AtomLayout& L = s.layout;
    std::vector<double> mine;  // per particle: id, species, r, x[3], v[3], n_pw, n_pp, q[channels]
    const int width = 11 + L.channels;
    for (int i = 0; i < a->nlocal; ++i) {
        if (q[i][L.exited()] != 0.0) continue;
        const double* st = w[i] + L.stats();
        mine.insert(mine.end(), {q[i][L.id()], double(a->type[i] - 1), a->radius[i], a->x[i][0], a->x[i][1], a->x[i][2],
                                 a->v[i][0], a->v[i][1], a->v[i][2], st[AtomLayout::n_wall], st[AtomLayout::n_particle]});
        for (int c = 0; c < L.channels; ++c) mine.push_back(q[i][c]);
    }
    engine::StateWriter out;
    out.vec(mine);
    const std::vector<std::string> parts = gather_bytes(out.bytes(), comm);
    records::ParticleSnapshot snap;
    snap.t_s = t;
    for (const model::ChargeChannel& ch : s.channels) snap.channels.push_back(ch.name);
    snap.charge.resize(L.channels);
    std::vector<std::vector<double>> rows;
    for (const std::string& part : parts) {
        engine::StateReader in(part);
        std::vector<double> v;
        in.vec(v);
        for (std::size_t k = 0; k + width <= v.size(); k += width) rows.emplace_back(v.begin() + k, v.begin() + k + width);
    }
    std::sort(rows.begin(), rows.end(), [](const auto& x, const auto& y) { return x[0] < y[0]; });  // any rank count alike
    for (const std::vector<double>& r : rows) {
        snap.id.push_back(static_cast<int>(r[0]));
        snap.species.push_back(static_cast<int>(r[1]));
        snap.radius.push_back(r[2]);
        snap.position.emplace_back(r[3], r[4], r[5]);
        snap.velocity.emplace_back(r[6], r[7], r[8]);
        snap.n_pw_contacts.push_back(static_cast<int>(r[9]));
        snap.n_pp_contacts.push_back(static_cast<int>(r[10]));
        for (int c = 0; c < L.channels; ++c) snap.charge[c].push_back(r[11 + c]);
    }
    return snap;
}

}  // namespace

LiggghtsResult run_liggghts(const model::DemCase& c, const run::ChargerModel& m, const input::MaterialLibrary& lib,
                            const LiggghtsOptions& o) {
    using clock = std::chrono::steady_clock;
    const auto start = clock::now();
    check_liggghts_case(c, lib);
    int rank = 0, ranks = 1;
    MPI_Comm_rank(o.comm, &rank);
    MPI_Comm_size(o.comm, &ranks);

    RunState s;
    s.species = m.species;
    s.channels = o.channels;
    s.walls = m.walls;
    s.layout.channels = static_cast<int>(o.channels.size());
    s.layout.walls = m.walls.count();
    s.dt_s = o.dt_s;
    s.walls_charge = o.walls_charge;
    s.z_exit = m.z_exit, s.z_top = m.z_top, s.tube_radius = m.tube_radius;
    double r_min = std::numeric_limits<double>::infinity();
    for (const model::Species& sp : m.species)
        s.wall_horizon_m = std::max(s.wall_horizon_m, sp.radius_m), r_min = std::min(r_min, sp.radius_m);

    // The feed order and the generator, as run_charger draws them (charger_run.cpp).
    std::unique_ptr<gsl_rng, RngDeleter> rng(gsl_rng_alloc(gsl_rng_mt19937));
    gsl_rng_set(rng.get(), c.seed);
    std::vector<int> order;
    for (std::size_t sp = 0; sp < c.species.size(); ++sp) order.insert(order.end(), c.species[sp].count, static_cast<int>(sp));
    if (order.size() > 1) gsl_ran_shuffle(rng.get(), order.data(), order.size(), sizeof(int));
    const int total = static_cast<int>(order.size());
    std::vector<Eigen::Vector3d> region_x;
    // On resuming, the sample is inside (the region feed places it at t = 0) and the generator's
    // state comes from the checkpoint.
    std::optional<DriverState> resumed;
    std::string resumed_file;  // LIGGGHTS' restart file of the checkpoint resumed from
    if (o.resume) {
        if (o.restart_base.empty()) throw std::invalid_argument("LiggghtsOptions: resume needs restart_base");
        resumed = DriverState::from_bytes(*o.resume);
        resumed_file = liggghts_restart_file(o.restart_base, resumed->step);
    }
    if (c.feed.mode == model::FeedMode::region && !resumed) {
        std::vector<double> radii(total);
        for (int id = 0; id < total; ++id) radii[id] = m.species[order[id]].radius_m;
        try {
            region_x = run::fill_region(rng.get(), radii, run::region_of(c));
        } catch (const std::runtime_error& e) {
            throw InputError(c.path, "feed.region_solid_fraction", fmt::format("{}", c.feed.region_solid_fraction), e.what());
        }
    }

    DeckInput in;
    in.dt_s = o.dt_s;
    in.skin_m = 0.5 * r_min;  // our engine's default skin
    in.channels = s.layout.channels;
    in.wall_properties = s.layout.wall_size();
    const std::filesystem::path dir = o.work_dir;
    in.baffle_stl = (dir / "baffle-liggghts.stl").string();
    if (m.walls.baffle) {
        // One mesh for LIGGGHTS' forces (the STL file) and for our bookkeeping of its contacts,
        // at charger.baffle_mesh_step_deg whatever charger.baffle_surface says.
        if (!s.walls.baffle_mesh) s.walls.baffle_mesh = run::baffle_mesh_distance(m, c.charger);
        if (rank == 0) geometry::write_stl_ascii(in.baffle_stl, s.walls.baffle_mesh->mesh(), "baffle");
    }
    MPI_Barrier(o.comm);
    const Deck deck = build_deck(c, m, lib, in);

    // -screen /dev/null, not none (LIGGGHTS 3.8 then writes through a null FILE* at insertion).
    const std::string log = (dir / "liggghts.log").string();
    const char* args[] = {"tribo", "-log", log.c_str(), "-screen", "/dev/null"};
    Instance lg;
    lammps_open(5, const_cast<char**>(args), o.comm, &lg.handle);
    for (const std::string& cmd : deck.commands) {
        // Resuming: the box and the atoms (with our per-atom properties and the contact
        // histories) come from LIGGGHTS' restart file instead.
        if (resumed && cmd.rfind("region tribo_box ", 0) == 0) continue;
        if (resumed && cmd.rfind("create_box ", 0) == 0) cmd_or_throw(lg, "read_restart " + resumed_file);
        else lg.command(cmd);
    }
    if (resumed) {
        if (lg.lmp()->update->ntimestep != resumed->step)
            throw std::runtime_error(fmt::format("{}: written at step {}, the checkpoint says step {}", resumed_file,
                                                 static_cast<long long>(lg.lmp()->update->ntimestep), resumed->step));
        s.inserted = resumed->inserted, s.exited = resumed->exited, s.escaped = resumed->escaped;
        s.delayed_insertions = resumed->delayed_insertions, s.last_exit_s = resumed->last_exit_s;
        if (rank == 0)  // the records so far, every rank's, on rank 0 (where they are gathered at the end)
            for (const std::string& part : resumed->records) unpack_records(part, s);
    }
    // Our contact fix before the first run (LIGGGHTS sizes the contact history then), the feed
    // after it (behind LIGGGHTS' contact history in the list).
    add_fix(lg.lmp(), new ContactFix(lg.lmp(), s));
    lg.command("run 0");
    auto* feed = new FeedFix(lg.lmp(), s, c, m, rng.get(), order);
    feed->set_region_sample(region_x);
    add_fix(lg.lmp(), feed);
    if (resumed) feed->load_state(resumed->feed);

    LiggghtsResult res;
    res.ranks = ranks;
    run::RunResult& r = res.run;
    r.dt_s = o.dt_s;
    r.engine_diagnostics = false;
    if (resumed) r.holdup = resumed->holdup;
    // A checkpoint: LIGGGHTS' restart file named by its step, then our state on rank 0 (the
    // caller writes it atomically), then the restart file before it removed.
    std::string last_restart = resumed_file;
    auto last_checkpoint = start;
    const auto write_checkpoint = [&] {
        DriverState d;
        d.step = lg.lmp()->update->ntimestep;
        const std::string file = liggghts_restart_file(o.restart_base, d.step);
        lg.command("write_restart " + file);
        d.records = gather_bytes(pack_records(s), o.comm);
        if (rank == 0) {
            d.inserted = s.inserted, d.exited = s.exited, d.escaped = s.escaped;
            d.delayed_insertions = s.delayed_insertions, d.last_exit_s = s.last_exit_s;
            d.holdup = r.holdup;
            d.feed = feed->save_state();
            o.checkpoint(d.bytes());
            std::error_code ec;
            if (!last_restart.empty() && last_restart != file) std::filesystem::remove(last_restart, ec);
        }
        last_restart = file;
        last_checkpoint = clock::now();
    };
    const bool checkpoints = o.checkpoint_every_s > 0.0 && !o.restart_base.empty();
    // The hold-up is sampled as our engine's run samples it (dem/run/charger_run.cpp), so that the
    // two engines' samples fall on the same steps: after the first step whose time, summed step
    // by step as our engine sums it, reaches the next sample time 0, h, 2 h, ... (h the case's
    // holdup_interval_s, summed likewise), and never after the step on which the last particle left.
    double next_holdup = 0.0, t_summed = 0.0;  // at the current step (resumed: the steps and samples so far)
    for (std::size_t k = 0; k < r.holdup.size(); ++k) next_holdup += c.run.holdup_interval_s;
    for (long n = 0; n < static_cast<long>(lg.lmp()->update->ntimestep); ++n) t_summed += o.dt_s;
    const long every = std::max(0L, o.snapshot_every);  // on every rank (the gather is collective)
    auto last_report = start, loop_start = start;
    long long loop_first_step = 0;
    bool first = true;
    for (;;) {
        // Up to the next hold-up sample (or max_steps), stopping on the way at every snapshot step.
        const long step0 = static_cast<long>(lg.lmp()->update->ntimestep);
        long sample = step0;
        bool due = false;
        while (!due && (o.max_steps <= 0 || sample < o.max_steps)) {
            ++sample;
            t_summed += o.dt_s;
            due = t_summed >= next_holdup;
        }
        for (long now = step0; now < sample;) {
            const long next = every > 0 ? std::min(sample, (now / every + 1) * every) : sample;
            lg.command(fmt::format("run {}{}", next - now, first ? "" : " pre no post no"));
            if (first) {
                loop_start = clock::now();
                loop_first_step = lg.lmp()->update->ntimestep;
            }
            first = false;
            now = next;
            if (every > 0 && now % every == 0) {
                const records::ParticleSnapshot snap = gather_snapshot(lg.lmp(), s, static_cast<double>(now) * o.dt_s, o.comm);
                if (rank == 0 && o.snapshot) o.snapshot(snap, now);
            }
        }
        const double t = static_cast<double>(lg.lmp()->update->ntimestep) * o.dt_s;
        const int inside = s.inserted - s.exited - s.escaped;
        const bool ended_before = feed->next() == total && inside == 0 && s.last_exit_s < t;  // ours stopped there
        if (due && !ended_before) {
            r.holdup.push_back({t, inside});
            next_holdup += c.run.holdup_interval_s;
        }
        if (rank == 0 && o.progress && std::chrono::duration<double>(clock::now() - last_report).count() > 0.5) {
            last_report = clock::now();
            o.progress({t, s.inserted, s.exited + s.escaped, total, std::chrono::duration<double>(last_report - start).count()});
        }
        if (inside == 0) s.last_exit_s = t;
        // A signal to any rank (mpirun forwards SIGTERM to each, at slightly different times)
        // stops every rank at this same step: the largest of the ranks' flags. Rank 0's clock
        // alone times the checkpoints.
        int mine[2] = {o.stop && o.stop->load(std::memory_order_relaxed) ? 1 : 0,
                       rank == 0 && checkpoints &&
                           std::chrono::duration<double>(clock::now() - last_checkpoint).count() >= o.checkpoint_every_s};
        int flags[2] = {0, 0};
        MPI_Allreduce(mine, flags, 2, MPI_INT, MPI_MAX, o.comm);
        const bool stop = flags[0] != 0;
        if (feed->next() == total && inside == 0) break;
        if (t - s.last_exit_s > c.run.stall_time_s) {
            r.clogged = true;
            break;
        }
        if (t >= c.run.max_time_s || (o.max_steps > 0 && lg.lmp()->update->ntimestep >= o.max_steps)) {
            r.time_limit_reached = true;
            break;
        }
        if (checkpoints && (stop || flags[1])) write_checkpoint();
        if (stop) {
            r.interrupted = true;
            break;
        }
    }
    r.steps = static_cast<long>(lg.lmp()->update->ntimestep);
    res.timed_steps = r.steps - static_cast<long>(loop_first_step);
    res.timed_seconds = std::chrono::duration<double>(clock::now() - loop_start).count();
    r.sim_time_s = static_cast<double>(r.steps) * o.dt_s;

    // Particles still inside: their tallies so far (t_exit < 0), as our engine reports them.
    {
        LAMMPS_NS::Atom* a = lg.lmp()->atom;
        double** q = property_fix(lg.lmp(), charge_property)->array_atom;
        double** w = property_fix(lg.lmp(), wall_property)->array_atom;
        const AtomLayout& L = s.layout;
        for (int i = 0; i < a->nlocal; ++i) {
            if (q[i][L.exited()] != 0.0) continue;
            FinishedParticle f;
            f.stats = read_stats(w[i] + L.stats());
            f.stats.id = static_cast<int>(q[i][L.id()]);
            f.stats.species = a->type[i] - 1;
            s.finished.push_back(std::move(f));
        }
    }
    // Every rank's records to rank 0.
    const std::vector<std::string> parts = gather_bytes(pack_records(s), o.comm);
    if (rank == 0) {
        r.total = total;
        r.inserted = s.inserted, r.exited = s.exited, r.escaped = s.escaped, r.delayed_insertions = s.delayed_insertions;
        r.particles.assign(s.inserted, engine::ParticleStats{});
        res.exit_charge.assign(s.layout.channels, std::vector<double>(s.inserted, std::numeric_limits<double>::quiet_NaN()));
        RunState all;
        all.layout = s.layout;
        for (const std::string& part : parts) unpack_records(part, all);
        for (const FinishedParticle& f : all.finished) {
            const int id = f.stats.id;
            r.particles.at(id) = f.stats;
            if (f.escaped) r.escaped_ids.push_back(id);
            for (std::size_t ch = 0; ch < f.exit_charge.size(); ++ch) res.exit_charge[ch][id] = f.exit_charge[ch];
        }
        res.events = std::move(all.events);
        res.bookkeeping_seconds = all.bookkeeping_seconds;
        res.transfers = all.transfers;
        res.migrations = all.migrations;
        std::sort(r.escaped_ids.begin(), r.escaped_ids.end());
        // One order whatever the rank count: by end time, then by the bodies.
        std::sort(res.events.begin(), res.events.end(), [](const auto& a, const auto& b) {
            return std::tie(a.t_end_s, a.particle_i, a.particle_j, a.wall_index) <
                   std::tie(b.t_end_s, b.particle_i, b.particle_j, b.wall_index);
        });
    }
    r.wall_seconds = std::chrono::duration<double>(clock::now() - start).count();
    if (rank == 0 && o.progress) o.progress({r.sim_time_s, r.inserted, r.exited + r.escaped, total, r.wall_seconds});
    return res;
}

}  // namespace tribo::liggghts
