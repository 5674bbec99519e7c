#pragma once
// The feed and the exit of a LIGGGHTS run, in LIGGGHTS' re-neighbouring step (a Fix of ours
// placed after LIGGGHTS' contact history, whose pre_exchange must see the atoms as its
// neighbour list left them). Insertion follows dem/run/insertion.h exactly as our engine's run
// does: the same generator and seed, the same feed order, the same placement at the plane or
// in the slab above it, the same inlet velocity, with the occupied places taken from every
// rank (each rank draws the same numbers and reaches the same decisions). A particle gets the
// LIGGGHTS tag id + 1 (never reused). A particle that left is deleted at the next step.
// A particle due at t is created inside LIGGGHTS' step to t + dt, after the others moved: it
// starts with that step's first half (our engine's Verlet under gravity), so a free-falling
// sphere is where ours has it at every step. Its place is tested against the others at t + dt
// (ours: at t), one step's movement (microns) later.
#include "dem/liggghts/run_state.h"
#include "dem/run/charger_setup.h"

#include "fix.h"

#include <gsl/gsl_rng.h>

#include <memory>
#include <string>

namespace tribo::liggghts {

class FeedFix : public LAMMPS_NS::Fix {
public:
    // `rng` is seeded with the case's seed and has drawn the feed order `order` (by id).
    FeedFix(LAMMPS_NS::LAMMPS* lmp, RunState& state, const model::DemCase& c, const run::ChargerModel& m,
            gsl_rng* rng, std::vector<int> order);
    int setmask() override;
    void setup_pre_exchange() override;
    void pre_exchange() override;
    void end_of_step() override;
    // Region mode: the whole sample's centres, generated before the first step (insertion.h).
    void set_region_sample(std::vector<Eigen::Vector3d> x) { region_x_ = std::move(x); }
    int next() const { return next_; }
    // The feed's position and its generator's state, for a checkpoint (dem/liggghts/checkpoint.h),
    // and back on resuming (after the fix is added: a pending deletion asks for the next step).
    std::string save_state() const;
    void load_state(const std::string& bytes);
    int total() const { return static_cast<int>(order_.size()); }

private:
    RunState& s_;
    const model::DemCase& c_;
    const run::ChargerModel& m_;
    gsl_rng* rng_;
    std::vector<int> order_;
    std::vector<Eigen::Vector3d> region_x_;
    int next_ = 0;
    bool exits_pending_ = false;
    int gone_seen_ = 0;  // exited + escaped when last looked at
    void insert_due(double t_s, bool in_step);
    void delete_exited();
    // in_step: inside the step to t_s + dt (pre_exchange), else at the set-up before the first step.
    void create(int id, const Eigen::Vector3d& x, const Eigen::Vector3d& v, double t_s, bool in_step);
    bool due(double t_s) const;
};

}  // namespace tribo::liggghts
