#include "dem/liggghts/checkpoint.h"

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
    if (magic != driver_magic) throw std::runtime_error("not the state of a LIGGGHTS run");
    DriverState s;
    std::size_t n = 0;
    r.pod(s.step), r.pod(s.inserted), r.pod(s.exited), r.pod(s.escaped);
    r.pod(s.delayed_insertions), r.pod(s.last_exit_s), r.vec(s.holdup), r.str(s.feed), r.pod(n);
    s.records.resize(n);
    for (std::string& part : s.records) r.str(part);
    if (!r.done()) throw std::runtime_error("trailing bytes after the state of a LIGGGHTS run");
    return s;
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
        throw std::runtime_error("malformed records of a LIGGGHTS run");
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
