#include "dem/liggghts/liggghts_run.h"

#include "dem/engine/state_io.h"
#include "dem/geometry/stl_writer.h"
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
}  // namespace

LiggghtsResult run_liggghts(const model::DemCase& c, const run::ChargerModel& m, const cases::MaterialLibrary& lib,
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
    if (c.feed.mode == model::FeedMode::region) {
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
        // One mesh for LIGGGHTS' forces (the STL file) and for our bookkeeping of its contacts.
        geometry::TriangleMesh mesh = geometry::mesh_baffle(*m.walls.baffle, o.mesh);
        if (rank == 0) geometry::write_stl_ascii(in.baffle_stl, mesh, "baffle");
        s.baffle_mesh.emplace(std::move(mesh), 2.0 * s.wall_horizon_m);
    }
    MPI_Barrier(o.comm);
    const Deck deck = build_deck(c, m, lib, in);

    // -screen /dev/null, not none (LIGGGHTS 3.8 then writes through a null FILE* at insertion).
    const std::string log = (dir / "liggghts.log").string();
    const char* args[] = {"tribo", "-log", log.c_str(), "-screen", "/dev/null"};
    Instance lg;
    lammps_open(5, const_cast<char**>(args), o.comm, &lg.handle);
    for (const std::string& cmd : deck.commands) lg.command(cmd);
    // Our contact fix before the first run (LIGGGHTS sizes the contact history then), the feed
    // after it (behind LIGGGHTS' contact history in the list).
    add_fix(lg.lmp(), new ContactFix(lg.lmp(), s));
    lg.command("run 0");
    auto* feed = new FeedFix(lg.lmp(), s, c, m, rng.get(), order);
    feed->set_region_sample(region_x);
    add_fix(lg.lmp(), feed);

    LiggghtsResult res;
    res.ranks = ranks;
    run::RunResult& r = res.run;
    r.dt_s = o.dt_s;
    r.engine_diagnostics = false;
    long chunk = std::max(1L, std::lround(c.run.holdup_interval_s / o.dt_s));
    if (o.max_steps > 0) chunk = std::min(chunk, o.max_steps);
    auto last_report = start, loop_start = start;
    long long loop_first_step = 0;
    bool first = true;
    for (;;) {
        lg.command(fmt::format("run {}{}", chunk, first ? "" : " pre no post no"));
        if (first) {
            loop_start = clock::now();
            loop_first_step = lg.lmp()->update->ntimestep;
        }
        first = false;
        const double t = static_cast<double>(lg.lmp()->update->ntimestep) * o.dt_s;
        const int inside = s.inserted - s.exited - s.escaped;
        r.holdup.push_back({t, inside});
        if (rank == 0 && o.progress && std::chrono::duration<double>(clock::now() - last_report).count() > 0.5) {
            last_report = clock::now();
            o.progress({t, s.inserted, s.exited + s.escaped, total, std::chrono::duration<double>(last_report - start).count()});
        }
        if (inside == 0) s.last_exit_s = t;
        int stop = o.stop && o.stop->load(std::memory_order_relaxed) ? 1 : 0;
        MPI_Bcast(&stop, 1, MPI_INT, 0, o.comm);  // rank 0's signal stops every rank at the same step
        if (feed->next() == total && inside == 0) break;
        if (t - s.last_exit_s > c.run.stall_time_s) {
            r.clogged = true;
            break;
        }
        if (t >= c.run.max_time_s || (o.max_steps > 0 && lg.lmp()->update->ntimestep >= o.max_steps)) {
            r.time_limit_reached = true;
            break;
        }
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
            const double* st = w[i] + L.stats();
            f.stats.id = static_cast<int>(q[i][L.id()]);
            f.stats.species = a->type[i] - 1;
            f.stats.t_insert = st[AtomLayout::t_insert];
            f.stats.n_wall_contacts = static_cast<int>(st[AtomLayout::n_wall]);
            f.stats.n_particle_contacts = static_cast<int>(st[AtomLayout::n_particle]);
            f.stats.area_wall = st[AtomLayout::area_wall];
            f.stats.area_particle = st[AtomLayout::area_particle];
            f.stats.max_impact_speed = st[AtomLayout::max_impact];
            s.finished.push_back(std::move(f));
        }
    }
    // Every rank's records to rank 0.
    engine::StateWriter w;
    std::vector<engine::ParticleStats> stats;
    std::vector<char> escaped;
    std::vector<double> charges;
    for (const FinishedParticle& f : s.finished) {
        stats.push_back(f.stats);
        escaped.push_back(f.escaped ? 1 : 0);
        for (int ch = 0; ch < s.layout.channels; ++ch)
            charges.push_back(f.exit_charge.empty() ? std::numeric_limits<double>::quiet_NaN() : f.exit_charge[ch]);
    }
    w.vec(stats), w.vec(escaped), w.vec(charges), w.vec(s.events), w.pod(s.bookkeeping_seconds), w.pod(s.transfers), w.pod(s.migrations);
    const std::vector<std::string> parts = gather_bytes(w.bytes(), o.comm);
    if (rank == 0) {
        r.inserted = s.inserted, r.exited = s.exited, r.escaped = s.escaped, r.delayed_insertions = s.delayed_insertions;
        r.particles.assign(s.inserted, engine::ParticleStats{});
        res.exit_charge.assign(s.layout.channels, std::vector<double>(s.inserted, std::numeric_limits<double>::quiet_NaN()));
        for (const std::string& part : parts) {
            engine::StateReader in(part);
            std::vector<engine::ParticleStats> ps;
            std::vector<char> esc;
            std::vector<double> qs;
            std::vector<engine::ContactEventRecord> ev;
            double seconds = 0.0;
            long transfers = 0, migrations = 0;
            in.vec(ps), in.vec(esc), in.vec(qs), in.vec(ev), in.pod(seconds), in.pod(transfers), in.pod(migrations);
            for (std::size_t k = 0; k < ps.size(); ++k) {
                const int id = ps[k].id;
                r.particles.at(id) = ps[k];
                if (esc[k]) r.escaped_ids.push_back(id);
                for (int ch = 0; ch < s.layout.channels; ++ch) res.exit_charge[ch][id] = qs[k * s.layout.channels + ch];
            }
            res.events.insert(res.events.end(), ev.begin(), ev.end());
            res.bookkeeping_seconds += seconds;
            res.transfers += transfers;
            res.migrations += migrations;
        }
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
