#pragma once
// What the LIGGGHTS run's two fixes (contact_fix.h, feed_fix.h) and its driver (liggghts_run.h)
// share on one rank: the case's fixed data, the layout of our doubles in LIGGGHTS' per-atom and
// per-contact arrays (with their readers), and the records made on this rank.
#include "dem/engine/contact_event.h"
#include "dem/engine/particle_store.h"
#include "dem/engine/walls.h"
#include "dem/geometry/mesh_distance.h"
#include "model/charge_channel.h"
#include "model/dem_case.h"
#include "model/species.h"

#include <optional>
#include <vector>

namespace tribo::liggghts {

// An event's tally in LIGGGHTS' doubles (a pair's history slots, a wall block), in EventTally's order.
enum TallySlot { tally_t_start = 0, tally_area_sum, tally_area_max, tally_impact_speed, tally_relative_speed,
                 tally_overlap_max, tally_slots };

// Layout of the per-atom arrays (deck.h: charge_property, wall_property).
struct AtomLayout {
    int channels = 0;
    int walls = 0;
    // charge_property: q of each channel [C], then:
    int id() const { return channels; }          // our particle id (LIGGGHTS tag = id + 1)
    int exited() const { return channels + 1; }  // 1 once the particle has left (or escaped)
    int charge_size() const { return channels + 2; }
    // wall_property: per wall a block of wall_block doubles (the overlap, 0 while not touching;
    // the event's tally; ...), then the particle's tallies.
    static constexpr int wall_block = 12;
    enum WallSlot { overlap = 0, tally, part = tally + tally_slots, check_x, check_y, check_z, clearance };
    int stats() const { return walls * wall_block; }
    enum StatSlot { t_insert = 0, n_wall, n_particle, area_wall, area_particle, max_impact, rank_plus_one, stat_count };
    int wall_size() const { return stats() + stat_count; }
};

// The per-contact history slots of a particle-particle contact (fix contacthistory keeps them
// with the pair through re-neighbouring and migration): the overlap (0 while not touching),
// then the event's tally.
enum PairSlot { pp_overlap = 0, pp_tally, pair_slots = pp_tally + tally_slots };

// An event's tally (engine::EventTally) in tally_slots doubles from `at`, and back.
inline engine::EventTally read_tally(const double* at) {
    return {at[tally_t_start], at[tally_area_sum],       at[tally_area_max],
            at[tally_impact_speed], at[tally_relative_speed], at[tally_overlap_max]};
}
inline void write_tally(const engine::EventTally& e, double* at) {
    at[tally_t_start] = e.t_start, at[tally_area_sum] = e.area_sum, at[tally_area_max] = e.area_max;
    at[tally_impact_speed] = e.impact_speed, at[tally_relative_speed] = e.relative_speed, at[tally_overlap_max] = e.overlap_max;
}

// A particle's tallies (engine::ParticleStats without id, species and exit time) in its stats
// slots (AtomLayout::stats(), from `st`), and back.
inline engine::ParticleStats read_stats(const double* st) {
    engine::ParticleStats p;
    p.t_insert = st[AtomLayout::t_insert];
    p.n_wall_contacts = static_cast<int>(st[AtomLayout::n_wall]);
    p.n_particle_contacts = static_cast<int>(st[AtomLayout::n_particle]);
    p.area_wall = st[AtomLayout::area_wall];
    p.area_particle = st[AtomLayout::area_particle];
    p.max_impact_speed = st[AtomLayout::max_impact];
    return p;
}
inline void write_stats(const engine::ParticleStats& p, double* st) {
    st[AtomLayout::t_insert] = p.t_insert;
    st[AtomLayout::n_wall] = p.n_wall_contacts, st[AtomLayout::n_particle] = p.n_particle_contacts;
    st[AtomLayout::area_wall] = p.area_wall, st[AtomLayout::area_particle] = p.area_particle;
    st[AtomLayout::max_impact] = p.max_impact_speed;
}

// A particle that left (or escaped) on this rank, or one still inside at the end.
struct FinishedParticle {
    engine::ParticleStats stats;
    std::vector<double> exit_charge;  // [channel] [C]; empty for an escaped particle
    bool escaped = false;
};

struct RunState {
    // fixed for the run
    std::vector<model::Species> species;     // [type - 1]
    std::vector<model::ChargeChannel> channels;
    // The walls, the baffle always as LIGGGHTS meshes it (walls.baffle_mesh): its contacts are
    // booked on the surface LIGGGHTS' forces act on.
    engine::WallSet walls;
    AtomLayout layout;
    double dt_s = 0.0, z_exit = 0.0, z_top = 0.0, tube_radius = 0.0, wall_horizon_m = 0.0;
    bool walls_charge = true;
    // counts, the same on every rank
    int inserted = 0, exited = 0, escaped = 0;
    long delayed_insertions = 0;
    double last_exit_s = 0.0;
    // this rank's records
    std::vector<engine::ContactEventRecord> events;
    std::vector<FinishedParticle> finished;
    long transfers = 0;
    long migrations = 0;               // particles seen on this rank after another had them
    double bookkeeping_seconds = 0.0;  // wall time spent in the two fixes on this rank
};

}  // namespace tribo::liggghts
