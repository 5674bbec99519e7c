#pragma once
// The bookkeeping of a contact event (contact_event.h) and of its bodies' tallies
// (ParticleStats), one implementation for both engines: ours (engine.cpp) and the LIGGGHTS
// engine's contact fix (dem/liggghts/contact_fix.cpp). At first touch the event starts and
// each body counts it; at every evaluated step the event's area extremes and sums grow by the
// step's contact area A = pi r* delta and its increase dA (Eq. 11, contact/contact_area.h); at
// separation, or when a body leaves, the event becomes a record. SI units.
#include "dem/engine/contact_event.h"
#include "dem/engine/particle_store.h"

#include <algorithm>

namespace tribo::engine {

// First touch at time t [s]: the approach speed along the normal and the speed of the contact
// points relative to each other [m/s].
inline void begin_event(EventTally& e, double t, double approach_speed, double relative_speed) {
    e.t_start = t;
    e.impact_speed = approach_speed;
    e.relative_speed = relative_speed;
}

// A body's tallies at the first touch of one of its contacts (with a wall, or a particle).
inline void count_contact(ParticleStats& s, bool wall, double approach_speed) {
    if (wall) ++s.n_wall_contacts;
    else ++s.n_particle_contacts;
    s.max_impact_speed = std::max(s.max_impact_speed, approach_speed);
}

// One evaluated step of a touching contact: overlap delta [m], area A and its increase dA [m^2].
inline void add_step(EventTally& e, double overlap, double area, double area_increase) {
    e.area_sum += area_increase;
    e.area_max = std::max(e.area_max, area);
    e.overlap_max = std::max(e.overlap_max, overlap);
}

// A body's share of that step: the area its contacts of that kind touched anew [m^2].
inline void add_area(ParticleStats& s, bool wall, double area_increase) {
    (wall ? s.area_wall : s.area_particle) += area_increase;
}

// The two bodies of an event: particles by id and species, or a particle and a wall.
struct EventBodies {
    int particle_i, species_i;
    int particle_j = -1, species_j = -1;  // -1 for a wall
    int wall_index = -1, wall_part = 0;   // the wall and its part at first touch (-1, 0 for two particles)
};

// The record of an event that ended at t_end [s].
inline ContactEventRecord event_record(const EventBodies& b, const EventTally& e, double t_end, bool isolated) {
    return {.wall = b.wall_index >= 0, .particle_i = b.particle_i, .particle_j = b.particle_j, .species_i = b.species_i,
            .species_j = b.species_j, .wall_index = b.wall_index, .wall_part = b.wall_part, .t_start_s = e.t_start,
            .t_end_s = t_end, .area_sum_m2 = e.area_sum, .area_max_m2 = e.area_max, .impact_speed_m_s = e.impact_speed,
            .relative_speed_m_s = e.relative_speed, .overlap_max_m = e.overlap_max, .isolated = isolated};
}

}  // namespace tribo::engine
