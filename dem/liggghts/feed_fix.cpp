#include "dem/liggghts/feed_fix.h"

#include "dem/engine/engine.h"
#include "dem/engine/state_io.h"
#include "dem/engine/verlet.h"

#include "dem/liggghts/deck.h"
#include "dem/liggghts/properties.h"
#include "dem/run/insertion.h"

#include "atom.h"
#include "atom_vec.h"
#include "domain.h"
#include "fix_property_atom.h"
#include "modify.h"
#include "update.h"

#include <mpi.h>

#include <stdexcept>

namespace tribo::liggghts {

using namespace LAMMPS_NS;

namespace {
const char* fix_args[] = {"tribo_feed", "all", "tribo/feed"};

}  // namespace

FeedFix::FeedFix(LAMMPS* lmp, RunState& state, const model::DemCase& c, const run::ChargerModel& m, gsl_rng* rng,
                 std::vector<int> order)
    : Fix(lmp, 3, const_cast<char**>(fix_args)), s_(state), c_(c), m_(m), rng_(rng), order_(std::move(order)) {
    force_reneighbor = 1;  // insertions and deletions need a re-neighbouring step
    next_reneighbor = -1;
}

int FeedFix::setmask() { return FixConst::PRE_EXCHANGE | FixConst::END_OF_STEP; }

bool FeedFix::due(double t) const {
    return next_ < total() && run::particle_due(c_.feed, next_, t, s_.inserted - s_.exited - s_.escaped);
}

std::string FeedFix::save_state() const {
    engine::StateWriter w;
    const char* g = static_cast<const char*>(gsl_rng_state(rng_));
    w.pod(next_), w.pod(exits_pending_), w.pod(gone_seen_), w.str(std::string(g, gsl_rng_size(rng_)));
    return w.bytes();
}

void FeedFix::load_state(const std::string& bytes) {
    engine::StateReader r(bytes);
    std::string g;
    r.pod(next_), r.pod(exits_pending_), r.pod(gone_seen_), r.str(g);
    if (!r.done() || g.size() != gsl_rng_size(rng_) || next_ < 0 || next_ > total() || !engine::valid_bool(exits_pending_) ||
        gone_seen_ < 0 || gone_seen_ > next_)
        throw engine::StateError("malformed feed state of a LIGGGHTS run");
    std::copy(g.begin(), g.end(), static_cast<char*>(gsl_rng_state(rng_)));
    if (exits_pending_) next_reneighbor = update->ntimestep + 1;
}

void FeedFix::setup_pre_exchange() {
    if (update->ntimestep == 0 && next_ == 0) insert_due(0.0, false);  // t = 0: the region sample, or the first of a stream
}

void FeedFix::pre_exchange() {
    // Called at every re-neighbouring step, on every rank at once: both actions are collective.
    if (exits_pending_) delete_exited();
    exits_pending_ = false;
    // Due at the end of the step before (end_of_step): our engine inserts before a step.
    insert_due(static_cast<double>(update->ntimestep - 1) * s_.dt_s, true);
}

void FeedFix::end_of_step() {
    const int gone = s_.exited + s_.escaped;
    bool want = due(static_cast<double>(update->ntimestep) * s_.dt_s);
    if (gone != gone_seen_) {
        gone_seen_ = gone;
        exits_pending_ = true;
        want = true;
    }
    if (want) next_reneighbor = update->ntimestep + 1;
}

void FeedFix::create(int id, const Eigen::Vector3d& x, const Eigen::Vector3d& v, double t, bool in_step) {
    // A particle due at t enters our engine before its step to t + dt. Inside that step
    // (in_step) LIGGGHTS reaches pre_exchange with the others already moved to t + dt: the new
    // one gets the same first half step, steps 2 and 3 of Fig. 1 under gravity alone, with our
    // engine's code (engine/verlet.h); LIGGGHTS' forces and second half kick complete the step.
    // (At the set-up before the first step, t = 0, nothing has moved yet.)
    engine::SphereMotion start;
    start.position = x;
    start.velocity = v;
    if (in_step) {
        start.acceleration = engine::EngineSettings{}.gravity;  // free flight until its first contact, as in the deck
        engine::drift_and_half_kick(start, s_.dt_s);
    }
    double xi[3] = {start.position.x(), start.position.y(), start.position.z()};
    const double* lo = domain->sublo;
    const double* hi = domain->subhi;
    if (!(xi[0] >= lo[0] && xi[0] < hi[0] && xi[1] >= lo[1] && xi[1] < hi[1] && xi[2] >= lo[2] && xi[2] < hi[2]))
        return;  // another rank's sub-domain: that rank creates it
    const int sp = order_[id];
    const model::Species& s = s_.species[sp];
    atom->avec->create_atom(sp + 1, xi);
    const int k = atom->nlocal - 1;
    atom->mask[k] = 1 | groupbit;
    atom->tag[k] = id + 1;
    atom->v[k][0] = start.velocity.x(), atom->v[k][1] = start.velocity.y(), atom->v[k][2] = start.velocity.z();
    atom->omega[k][0] = atom->omega[k][1] = atom->omega[k][2] = 0.0;
    atom->radius[k] = s.radius_m;
    atom->rmass[k] = s.mass_kg;
    atom->density[k] = s.mass_kg / (4.0 / 3.0 * M_PI * s.radius_m * s.radius_m * s.radius_m);
    for (int j = 0; j < modify->nfix; ++j)
        if (modify->fix[j]->create_attribute) modify->fix[j]->set_arrays(k);
    double* q = property_fix(lmp, charge_property)->array_atom[k];
    double* w = property_fix(lmp, wall_property)->array_atom[k];
    const AtomLayout& L = s_.layout;
    for (int c = 0; c < L.channels; ++c) q[c] = s_.channels[c].species[sp].initial_charge;
    q[L.id()] = id;
    q[L.exited()] = 0.0;
    for (int j = 0; j < L.wall_size(); ++j) w[j] = 0.0;
    w[L.stats() + AtomLayout::t_insert] = t;
}

void FeedFix::insert_due(double t, bool in_step) {
    const bool region = c_.feed.mode == model::FeedMode::region;
    if (region ? next_ != 0 : !due(t)) return;
    for (int j = 0; j < modify->nfix; ++j)
        if (modify->fix[j]->create_attribute) modify->fix[j]->pre_set_arrays();
    const int before = next_;
    if (region) {
        for (int id = 0; id < total(); ++id) create(id, region_x_[id], Eigen::Vector3d::Zero(), t, in_step);
        next_ = total();
    } else {
        // The spheres that a sphere at the inlet plane or in the slab above could touch, from
        // every rank, in rank order (so that every rank answers every query alike).
        double r_max = 0.0;
        for (const model::Species& s : s_.species) r_max = std::max(r_max, s.radius_m);
        std::vector<double> mine;
        double** q = property_fix(lmp, charge_property)->array_atom;
        for (int i = 0; i < atom->nlocal; ++i)
            if (q[i][s_.layout.exited()] == 0.0 && atom->x[i][2] + atom->radius[i] + r_max > m_.z_inlet)
                mine.insert(mine.end(), {atom->x[i][0], atom->x[i][1], atom->x[i][2], atom->radius[i]});
        int nranks = 0;
        MPI_Comm_size(world, &nranks);
        const int n_mine = static_cast<int>(mine.size());
        std::vector<int> counts(nranks), displs(nranks, 0);
        MPI_Allgather(&n_mine, 1, MPI_INT, counts.data(), 1, MPI_INT, world);
        for (int r = 1; r < nranks; ++r) displs[r] = displs[r - 1] + counts[r - 1];
        std::vector<double> near(displs.back() + counts.back());
        MPI_Allgatherv(mine.data(), n_mine, MPI_DOUBLE, near.data(), counts.data(), displs.data(), MPI_DOUBLE, world);
        const run::InletGeometry inlet{m_.tube_radius, m_.z_inlet, m_.z_top, c_.feed.stream_height_m};
        while (next_ < total() && run::particle_due(c_.feed, next_, t, s_.inserted + (next_ - before) - s_.exited - s_.escaped)) {
            const int sp = order_[next_];
            const double r = s_.species[sp].radius_m;
            // Engine::overlaps: another sphere, or a wall, within reach.
            const auto occupied = [&](const Eigen::Vector3d& x) {
                for (std::size_t k = 0; k < near.size(); k += 4) {
                    const double dx = near[k] - x.x(), dy = near[k + 1] - x.y(), dz = near[k + 2] - x.z();
                    const double reach = r + near[k + 3];
                    if (dx * dx + dy * dy + dz * dz < reach * reach) return true;
                }
                for (int w = 0; w < s_.walls.count(); ++w)
                    if (s_.walls.query(w, x, r).surface_distance < r) return true;
                return false;
            };
            const std::optional<Eigen::Vector3d> x = run::place_stream_particle(rng_, inlet, r, occupied);
            if (!x) {
                ++s_.delayed_insertions;  // tried again at the next step (end_of_step)
                break;
            }
            create(next_, *x, run::inlet_velocity(rng_, c_.feed), t, in_step);
            near.insert(near.end(), {x->x(), x->y(), x->z(), r});
            ++next_;
        }
    }
    const int added = next_ - before;
    if (added == 0) return;
    s_.inserted += added;
    atom->natoms += added;
    if (atom->map_style) {
        atom->nghost = 0;
        atom->map_init();
        atom->map_set();
    }
}

void FeedFix::delete_exited() {
    double** q = property_fix(lmp, charge_property)->array_atom;
    int nlocal = atom->nlocal;
    for (int i = 0; i < nlocal;) {
        if (q[i][s_.layout.exited()] != 0.0) {
            atom->avec->copy(nlocal - 1, i, 1);
            --nlocal;
            q = property_fix(lmp, charge_property)->array_atom;
        } else {
            ++i;
        }
    }
    atom->nlocal = nlocal;
    bigint n = nlocal;
    MPI_Allreduce(&n, &atom->natoms, 1, MPI_LMP_BIGINT, MPI_SUM, world);
    if (atom->map_style) {
        atom->nghost = 0;
        atom->map_init();
        atom->map_set();
    }
}

}  // namespace tribo::liggghts
