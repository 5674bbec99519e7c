#include "dem/liggghts/checkpoint.h"

#include <cmath>
#include <cstring>
#include <limits>
#include <stdexcept>

namespace tribo::liggghts {

namespace {
constexpr const char* driver_magic = "tribo liggghts driver state 2";  // 2: the restart file derived
}

std::string DriverState::bytes() const {
    engine::StateWriter w;
    w.str(driver_magic), w.pod(step), w.pod(inserted), w.pod(exited), w.pod(escaped);
    w.pod(delayed_insertions), w.pod(last_exit_s), w.vec(holdup), w.str(feed), w.pod(records.size());
    for (const std::string& r : records) w.str(r);
    return w.bytes();
}

DriverState DriverState::from_bytes(const std::string& bytes) {
    engine::StateReader r(bytes);
    std::string magic;
    r.str(magic);
    if (magic != driver_magic) throw engine::StateError("not the state of a LIGGGHTS run");
    DriverState s;
    std::size_t n = 0;
    r.pod(s.step), r.pod(s.inserted), r.pod(s.exited), r.pod(s.escaped);
    r.pod(s.delayed_insertions), r.pod(s.last_exit_s), r.vec(s.holdup), r.str(s.feed), r.pod(n);
    // Each rank's records take at least their 8-byte length: a larger count is not a state we wrote.
    if (n > bytes.size() / sizeof(std::uint64_t)) throw engine::StateError("the state of a LIGGGHTS run names too many ranks");
    s.records.resize(n);
    for (std::string& part : s.records) r.str(part);
    if (!r.done()) throw engine::StateError("trailing bytes after the state of a LIGGGHTS run");
    return s;
}

void DriverState::check_fits(int total, int species, int channels, int walls) const {
    const auto fail = [](const std::string& what) { throw engine::StateError("the state of a LIGGGHTS run: " + what); };
    if (step < 0 || inserted < 0 || inserted > total || exited < 0 || escaped < 0 || exited + escaped > inserted ||
        delayed_insertions < 0 || !std::isfinite(last_exit_s))
        fail("its counts do not fit the case");
    // The feed's state (FeedFix::save_state) begins with the number of particles it created.
    int fed = -1;
    if (feed.size() >= sizeof(int)) std::memcpy(&fed, feed.data(), sizeof(int));
    if (fed != inserted) fail("the feed and the counts disagree on the particles inserted");
    RunState all;
    all.layout.channels = channels;
    for (const std::string& part : records) unpack_records(part, all);
    std::vector<char> seen(static_cast<std::size_t>(inserted), 0);
    for (const FinishedParticle& f : all.finished) {
        const int id = f.stats.id;
        if (id < 0 || id >= inserted || seen[id]++ || f.stats.species < 0 || f.stats.species >= species)
            fail("a finished particle's id or species is out of range or repeated");
    }
    for (const engine::ContactEventRecord& e : all.events) {
        const bool ok = engine::valid_bool(e.wall) && engine::valid_bool(e.isolated) && e.particle_i >= 0 &&
                        e.particle_i < inserted && e.species_i >= 0 && e.species_i < species &&
                        (e.wall ? e.particle_j == -1 && e.species_j == -1 && e.wall_index >= 0 && e.wall_index < walls
                                : e.particle_j >= 0 && e.particle_j < inserted && e.species_j >= 0 &&
                                      e.species_j < species && e.wall_index == -1);
        if (!ok) fail("a contact event names a particle, species or wall the case does not have");
    }
    if (all.transfers < 0 || all.migrations < 0) fail("negative tallies");
}

std::string liggghts_restart_file(const std::string& restart_base, long long step) {
    return restart_base + ".liggghts-" + std::to_string(step);
}

std::string pack_records(const RunState& s) {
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
    w.vec(stats), w.vec(escaped), w.vec(charges), w.vec(s.events), w.pod(s.bookkeeping_seconds), w.pod(s.transfers);
    w.pod(s.migrations);
    return w.bytes();
}

void unpack_records(const std::string& bytes, RunState& s) {
    engine::StateReader in(bytes);
    std::vector<engine::ParticleStats> ps;
    std::vector<char> esc;
    std::vector<double> qs;
    std::vector<engine::ContactEventRecord> ev;
    double seconds = 0.0;
    long transfers = 0, migrations = 0;
    in.vec(ps), in.vec(esc), in.vec(qs), in.vec(ev), in.pod(seconds), in.pod(transfers), in.pod(migrations);
    const std::size_t C = static_cast<std::size_t>(s.layout.channels);
    if (esc.size() != ps.size() || qs.size() != ps.size() * C || !in.done())
        throw engine::StateError("malformed records of a LIGGGHTS run");
    for (std::size_t k = 0; k < ps.size(); ++k) {
        FinishedParticle f;
        f.stats = ps[k];
        f.escaped = esc[k] != 0;
        if (!f.escaped) f.exit_charge.assign(qs.begin() + k * C, qs.begin() + (k + 1) * C);
        s.finished.push_back(std::move(f));
    }
    s.events.insert(s.events.end(), ev.begin(), ev.end());
    s.bookkeeping_seconds += seconds;
    s.transfers += transfers;
    s.migrations += migrations;
}

}  // namespace tribo::liggghts
