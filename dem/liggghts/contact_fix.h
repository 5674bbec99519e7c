#pragma once
// Our code inside every LIGGGHTS step (a Fix of ours placed in LIGGGHTS' Modify list, the
// route measured in docs/architecture.md, "Inside LIGGGHTS"): the contact-area bookkeeping (A = pi r* delta,
// Eq. 11; per-step positive increments dA) of particle-particle contacts, kept in extra
// contact-history slots that LIGGGHTS carries with each pair, and of particle-wall contacts,
// with our own wall queries (the exact helicoid) per particle and wall; the charge moved by
// each dA > 0 with the kernels of dem/charging/transfer.h (Eqs. 12-19) in every channel; the
// contact events; and, at the end of a step, the particles that left through the open bottom.
// The geometry, r* and A, dA are our engine's functions (dem/contact/: kinematics.h with the
// velocities at t + dt/2 that LIGGGHTS holds here, effective.h, contact_area.h), and the events
// and tallies are booked by our engine's code (dem/engine/event_booking.h): the two engines
// differ in the forces and the motion only.
//
// Across ranks (newton off): a pair that straddles two ranks is seen on both; each rank
// updates only its own atom, from the charges both had at the start of the step, so the two
// rank's numbers are each other's negatives exactly (transfer.h is antisymmetric in i, j to the
// last bit) and charge is conserved to round-off. A pair's event is recorded once, by the rank
// of the atom with the larger tag. Within a step every transfer uses the charges at its start
// (our engine applies a particle's contacts one after the other within the step).
#include "dem/liggghts/run_state.h"

#include "fix.h"

#include <vector>

namespace LAMMPS_NS {
class FixPropertyAtom;
}

namespace tribo::liggghts {

class ContactFix : public LAMMPS_NS::Fix {
public:
    ContactFix(LAMMPS_NS::LAMMPS* lmp, RunState& state);
    int setmask() override;
    void pre_exchange() override;
    void post_force(int) override;
    void end_of_step() override;
    // The extra per-contact doubles (PairSlot) in LIGGGHTS' contact history, symmetric in i, j.
    int n_history_extra() override { return pair_slots; }
    bool history_args(char** args) override;
    // The particle types (species s is type s + 1), for LIGGGHTS' type checks before any insertion.
    int min_type() override { return 1; }
    int max_type() override { return static_cast<int>(s_.species.size()); }
    // The radii of the types to come: LIGGGHTS sizes its pair cut-off, ghost shell and mesh
    // neighbour lists at a run's set-up from these, before any particle exists.
    double min_rad(int type) override { return radius_of(type); }
    double max_rad(int type) override { return radius_of(type); }

private:
    RunState& s_;
    double radius_of(int type) const {
        return type >= 1 && type <= static_cast<int>(s_.species.size()) ? s_.species[type - 1].radius_m : 0.0;
    }
    LAMMPS_NS::FixPropertyAtom* charges_ = nullptr;
    LAMMPS_NS::FixPropertyAtom* wall_ = nullptr;
    std::vector<double> dq_;  // scratch of post_force, kept between steps (no allocation per step)
    void find_properties();
    void end_pair_event(int i, int j, double* h, double t);
    void end_wall_event(int i, int w, double* b, double t);
};

// Adds a Fix object to LIGGGHTS' list (the style map is private, the list is not); the next
// `run` initialises it with the others. It must stay until the end (docs/architecture.md, "Inside LIGGGHTS").
void add_fix(LAMMPS_NS::LAMMPS* lmp, LAMMPS_NS::Fix* fix);

}  // namespace tribo::liggghts
