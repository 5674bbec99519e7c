#pragma once
// A contact event runs from first touch to separation. Its state lives with the interaction
// (a pair entry of the neighbour list, or a particle's wall slot); when it ends, the engine
// hands a record to its observer.
#include "dem/contact/law.h"

#include <vector>

namespace tribo::engine {

// What an event records from first touch on (event_booking.h keeps it, for both engines).
struct EventTally {
    double t_start = 0.0;       // [s]
    double area_sum = 0.0;      // accumulated dA over the event [m^2]
    double area_max = 0.0;      // largest A = pi r* delta [m^2]
    double impact_speed = 0.0;  // normal approach speed at first touch [m/s]
    double relative_speed = 0.0;  // full speed of the contact points relative to each other then [m/s]
    double overlap_max = 0.0;   // [m]
};

struct ContactState {
    contact::ContactHistory history;  // shear spring, last overlap (the per-contact history)
    bool touching = false;
    EventTally event;
    bool isolated = true;       // neither body touched anything else during the event
};

struct ContactEventRecord {
    bool wall;          // particle-wall (true) or particle-particle
    int particle_i;     // particle id
    int particle_j;     // particle id, or -1 for a wall
    int species_i, species_j;  // species index (-1 for a wall)
    int wall_index;     // -1 for particle-particle
    int wall_part;      // part code at first touch
    double t_start_s, t_end_s, area_sum_m2, area_max_m2, impact_speed_m_s, relative_speed_m_s;
    double overlap_max_m;  // largest overlap of the event [m]
    bool isolated;         // neither body touched anything else during the event
};

class Engine;

// Observers of the loop (records, charging, diagnostics) see these calls; the engine knows
// nothing of what they do with them.
class EngineObserver {
public:
    virtual ~EngineObserver() = default;
    // Called once when the observer is set on an engine (to read its particles later).
    virtual void attach(const Engine&) {}
    virtual void on_contact_end(const ContactEventRecord&) {}
    // Called for every contact whose area grew this step (dA > 0), after the forces.
    // j_slot < 0 means a wall (wall_index >= 0). normal points from j (or the wall) to i.
    virtual void on_area_increase(int /*i_slot*/, int /*j_slot*/, int /*wall_index*/, double /*dA*/,
                                  const Eigen::Vector3d& /*normal*/) {}
    virtual void on_insert(int /*slot*/) {}
    // Called after the engine's state was loaded from a restart file (and checked): an observer
    // whose own state was restored checks it against the particles (std::runtime_error if not).
    virtual void on_state_loaded(const Engine&) {}
    virtual void on_exit(int /*slot*/) {}
};

// Forwards every call to several observers, in order.
class ObserverList : public EngineObserver {
public:
    void add(EngineObserver* o) { list_.push_back(o); }
    void attach(const Engine& e) override {
        for (auto* o : list_) o->attach(e);
    }
    void on_contact_end(const ContactEventRecord& r) override {
        for (auto* o : list_) o->on_contact_end(r);
    }
    void on_area_increase(int i, int j, int w, double dA, const Eigen::Vector3d& n) override {
        for (auto* o : list_) o->on_area_increase(i, j, w, dA, n);
    }
    void on_insert(int s) override {
        for (auto* o : list_) o->on_insert(s);
    }
    void on_state_loaded(const Engine& e) override {
        for (auto* o : list_) o->on_state_loaded(e);
    }
    void on_exit(int s) override {
        for (auto* o : list_) o->on_exit(s);
    }

private:
    std::vector<EngineObserver*> list_;
};

// Forces on the bodies other than gravity and the contacts (the electrostatic forces of Eq. 22):
// a model of the physics, set on the engine apart from the observers, which never change the
// motion. Called once per step, after gravity and before the contacts, with the particles at
// x(t + dt); adds to `force` [N] per slot.
class BodyForces {
public:
    virtual ~BodyForces() = default;
    virtual void add_forces(std::vector<Eigen::Vector3d>& force) = 0;
};

}  // namespace tribo::engine
