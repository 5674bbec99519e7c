#include "dem/run/charger_run.h"

#include "dem/run/insertion.h"
#include "dem/run/overlap_check.h"
#include "model/input_error.h"

#include <fmt/format.h>

#include <gsl/gsl_randist.h>
#include <gsl/gsl_rng.h>

#include <chrono>
#include <cstring>
#include <stdexcept>
#include <cmath>
#include <memory>
#include <optional>

namespace tribo::run {

namespace {
// Whether the loop's state read from a restart file fits the engine's particles and the case's
// feeding order (every count and index in range, ids and slots naming each other): a state
// that does not is never used (the engine's own state is checked by Engine::load_state).
bool resumed_state_fits(const engine::ParticleStore& p, const std::vector<int>& order, const RunResult& r,
                        const std::vector<int>& slot_of_id, int next) {
    const int total = static_cast<int>(order.size());
    if (slot_of_id.size() != order.size() || r.particles.size() != order.size() || next < 0 || next > total ||
        r.inserted != next || r.exited < 0 || r.escaped < 0 || r.exited + r.escaped > r.inserted ||
        r.escaped_ids.size() != static_cast<std::size_t>(r.escaped))
        return false;
    for (const int id : r.escaped_ids)
        if (id < 0 || id >= next) return false;
    for (int id = 0; id < total; ++id) {
        // A particle not yet inserted has neither a record nor a slot; one inserted has a record
        // once it left, a slot while inside: exactly one of the two.
        const engine::ParticleStats& st = r.particles[id];
        const bool no_record = st.id == -1 && st.species == -1 && st.t_exit < 0.0;
        const bool record = st.id == id && st.species == order[id];
        const int slot = slot_of_id[id];
        if (slot < -1 || slot >= p.size() || (slot >= 0 && (!p.active[slot] || p.stats[slot].id != id))) return false;
        if (id < next ? !(record ? slot == -1 : no_record && slot >= 0) : !(no_record && slot == -1)) return false;
    }
    for (const int s : p.active_slots) {
        const int id = p.stats[s].id;
        if (id >= next || slot_of_id[id] != s || p.stats[s].species != order[id]) return false;
    }
    return true;
}
}  // namespace


namespace {
struct RngDeleter {
    void operator()(gsl_rng* r) const { gsl_rng_free(r); }
};
using Rng = std::unique_ptr<gsl_rng, RngDeleter>;
}  // namespace

std::string incomplete_reason(const RunResult& r) {
    const int inside = r.inserted - r.exited - r.escaped, never = r.total - r.inserted;
    if (r.exited + r.escaped == r.total && inside == 0) return "";
    const char* what = r.clogged ? "clogged (particles inside, none left for the stall time)"
                       : r.time_limit_reached ? "time limit reached"
                       : r.interrupted        ? "interrupted"
                                              : "incomplete";
    return fmt::format("{}: {} of {} particles left through the bottom, {} still inside, {} never inserted", what,
                       r.exited, r.total, inside, never);
}

RunResult run_charger(const model::DemCase& c, const ChargerModel& m, const engine::EngineSettings& settings,
                      engine::EngineObserver* observer, const RunOptions& options) {
    using clock = std::chrono::steady_clock;
    const auto start = clock::now();
    engine::Engine eng(m.species, m.pair_table, m.wall_table, m.walls, settings);
    // The run's own diagnostic watches first, then the caller's observers.
    OverlapCheck overlap(m.species, m.pair_table, m.wall_table, settings.gravity.norm());
    engine::ObserverList observers;
    observers.add(&overlap);
    if (observer) observers.add(observer);
    eng.set_observer(&observers);
    eng.set_body_forces(options.body_forces);

    Rng rng(gsl_rng_alloc(gsl_rng_mt19937));
    gsl_rng_set(rng.get(), options.seed);
    // The feeding order mixes the species at random (reproducible from the seed).
    std::vector<int> order;
    for (std::size_t s = 0; s < c.species.size(); ++s) order.insert(order.end(), c.species[s].count, static_cast<int>(s));
    if (order.size() > 1) gsl_ran_shuffle(rng.get(), order.data(), order.size(), sizeof(int));

    RunResult r;
    r.dt_s = eng.dt();
    const int total = static_cast<int>(order.size());
    r.total = total;
    r.particles.resize(total);
    std::vector<int> slot_of_id(total, -1);
    const InletGeometry inlet{m.tube_radius, m.z_inlet, m.z_top, c.feed.stream_height_m};
    double next_holdup = 0.0;
    auto last_report = start;
    r.energy_start = eng.energy();

    int next = 0;
    std::vector<int> leaving;
    double last_exit = 0.0;
    double wall_before = 0.0;  // wall time of the runs this one resumes [s]
    // The loop's state between two iterations, for restart files (engine/state_io.h).
    auto save = [&] {
        engine::StateWriter w;
        w.str(std::string(static_cast<const char*>(gsl_rng_state(rng.get())), gsl_rng_size(rng.get())));
        eng.save_state(w);
        OverlapCheck::state_fields(w, overlap);
        w.vec(r.particles), w.vec(r.holdup), w.pod(r.energy_start), w.pod(r.inserted), w.pod(r.exited);
        w.pod(r.escaped), w.vec(r.escaped_ids), w.pod(r.delayed_insertions), w.vec(slot_of_id), w.pod(next);
        w.pod(last_exit), w.pod(next_holdup);
        w.pod(wall_before + std::chrono::duration<double>(clock::now() - start).count());
        options.checkpoint(w.bytes());
    };
    if (options.resume) {
        engine::StateReader in(*options.resume);
        std::string rng_state;
        in.str(rng_state);
        if (rng_state.size() != gsl_rng_size(rng.get())) throw engine::StateError("restart state: another random generator");
        std::memcpy(gsl_rng_state(rng.get()), rng_state.data(), rng_state.size());
        eng.load_state(in);
        OverlapCheck::state_fields(in, overlap);
        in.vec(r.particles), in.vec(r.holdup), in.pod(r.energy_start), in.pod(r.inserted), in.pod(r.exited);
        in.pod(r.escaped), in.vec(r.escaped_ids), in.pod(r.delayed_insertions), in.vec(slot_of_id), in.pod(next);
        in.pod(last_exit), in.pod(next_holdup), in.pod(wall_before);
        if (!in.done() || !resumed_state_fits(eng.particles(), order, r, slot_of_id, next))
            throw engine::StateError("restart state: it does not belong to this case");
    }
    if (c.feed.mode == model::FeedMode::region && !options.resume) {
        // The whole sample at t = 0, released from rest (insertion.h); a resumed run has it already.
        std::vector<double> radii(total);
        for (int id = 0; id < total; ++id) radii[id] = m.species[order[id]].radius_m;
        std::vector<Eigen::Vector3d> x;
        try {
            x = fill_region(rng.get(), radii, region_of(c));
        } catch (const std::runtime_error& e) {
            throw InputError(c.path, "feed.region_solid_fraction", fmt::format("{}", c.feed.region_solid_fraction), e.what());
        }
        for (int id = 0; id < total; ++id) slot_of_id[id] = eng.insert(order[id], id, x[id], Eigen::Vector3d::Zero());
        next = total;
        r.inserted = total;
    }
    auto last_checkpoint = clock::now();
    for (;;) {
        // Feed (insertion.h): a due particle goes to the plane, or the slab above it; it waits
        // for the next step while neither has room.
        while (next < total && particle_due(c.feed, next, eng.time(), eng.active_count())) {
            const int sp = order[next];
            const std::optional<Eigen::Vector3d> x = place_stream_particle(
                rng.get(), inlet, m.species[sp].radius_m, [&](const Eigen::Vector3d& p) { return eng.overlaps(sp, p); });
            if (!x) {
                ++r.delayed_insertions;
                break;
            }
            slot_of_id[next] = eng.insert(sp, next, *x, inlet_velocity(rng.get(), c.feed));
            ++next;
            ++r.inserted;
        }

        eng.step();

        // Exit through the open bottom (the residence time ends there), or escape.
        leaving.clear();
        for (int s : eng.particles().active_slots) {
            const Eigen::Vector3d& x = eng.particles().motion[s].position;
            const double rad = eng.particles().radius[s];
            if (x.z() + rad < m.z_exit) {
                leaving.push_back(s);
            } else if (x.z() - rad > m.z_top + 0.1 || std::hypot(x.x(), x.y()) > m.tube_radius + rad) {
                leaving.push_back(-1 - s);
            }
        }
        for (int code : leaving) {
            const int s = code >= 0 ? code : -1 - code;
            eng.remove(s);
            const engine::ParticleStats& st = eng.particles().stats[s];
            r.particles[st.id] = st;
            slot_of_id[st.id] = -1;
            if (code >= 0) {
                ++r.exited;
            } else {
                // An escaped particle never left through the bottom: no exit time, so that no
                // residence time, area rate or exit charge is ever taken from it.
                r.particles[st.id].t_exit = -1.0;
                ++r.escaped;
                r.escaped_ids.push_back(st.id);
            }
            last_exit = eng.time();
        }
        if (eng.active_count() == 0) last_exit = eng.time();

        if (eng.time() >= next_holdup) {
            r.holdup.push_back({eng.time(), eng.active_count()});
            next_holdup += c.run.holdup_interval_s;
        }
        if (options.snapshot && options.snapshot_every > 0 && eng.steps() % options.snapshot_every == 0)
            options.snapshot(eng);
        if ((eng.steps() & 1023) == 0 && options.progress) {
            const auto now = clock::now();
            if (std::chrono::duration<double>(now - last_report).count() > 0.5) {
                last_report = now;
                options.progress({eng.time(), r.inserted, r.exited + r.escaped, total,
                                  std::chrono::duration<double>(now - start).count()});
            }
        }
        if (next == total && eng.active_count() == 0) break;
        if (eng.time() - last_exit > c.run.stall_time_s) {
            r.clogged = true;
            break;
        }
        if (eng.time() >= c.run.max_time_s) {
            r.time_limit_reached = true;
            break;
        }
        if (options.stop && options.stop->load(std::memory_order_relaxed)) {
            if (options.checkpoint) save();
            r.interrupted = true;
            break;
        }
        if (options.checkpoint && options.checkpoint_every_s > 0.0 && (eng.steps() & 255) == 0 &&
            std::chrono::duration<double>(clock::now() - last_checkpoint).count() >= options.checkpoint_every_s) {
            save();
            last_checkpoint = clock::now();
        }
    }
    for (int id = 0; id < total; ++id)
        if (slot_of_id[id] >= 0) r.particles[id] = eng.particles().stats[slot_of_id[id]];  // still inside
    r.particles.resize(r.inserted);
    r.energy_end = eng.energy();
    r.steps = eng.steps();
    r.sim_time_s = eng.time();
    r.contact_evaluations = eng.contact_evaluations();
    r.wall_queries = eng.wall_queries();
    r.neighbour_builds = eng.neighbour_builds();
    r.worst_overlap_ratio = overlap.worst_ratio();
    r.isolated_contacts = overlap.isolated_contacts();
    r.shared_contacts = overlap.shared_contacts();
    r.wall_seconds = wall_before + std::chrono::duration<double>(clock::now() - start).count();
    if (options.progress) options.progress({eng.time(), r.inserted, r.exited + r.escaped, total, r.wall_seconds});
    return r;
}

}  // namespace tribo::run
