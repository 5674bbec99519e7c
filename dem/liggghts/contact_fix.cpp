#include "dem/liggghts/contact_fix.h"

#include "dem/charging/transfer.h"
#include "dem/contact/contact_area.h"
#include "dem/contact/effective.h"
#include "dem/contact/kinematics.h"
#include "dem/engine/event_booking.h"
#include "dem/liggghts/deck.h"
#include "dem/liggghts/properties.h"

// LIGGGHTS 3.8 (libliggghts-dev), read through its public C++ classes.
#include "atom.h"
#include "comm.h"
#include "fix_property_atom.h"
#include "force.h"
#include "memory.h"
#include "modify.h"
#include "neigh_list.h"
#include "pair_gran.h"
#include "update.h"

#include <mpi.h>

#include <algorithm>
#include <cmath>
#include <limits>
#include <stdexcept>
#include <vector>

namespace tribo::liggghts {

using namespace LAMMPS_NS;
using engine::Vec3;

namespace {
const char* fix_args[] = {"tribo_contacts", "all", "tribo/contacts"};

// Calls f(i, j, h) for every pair of LIGGGHTS' granular neighbour list (half list, newton off),
// h the pair's extra history slots (PairSlot) that `fix` asked for.
template <class F>
void for_each_pair(LAMMPS* lmp, Fix* fix, F&& f) {
    auto* pg = dynamic_cast<PairGran*>(lmp->force->pair);
    NeighList* list = lmp->force->pair->list;
    const int dnum = pg->dnum(), off = pg->fix_extra_dnum_index(fix);
    for (int ii = 0; ii < list->inum; ++ii) {
        const int i = list->ilist[ii];
        const int* jl = list->firstneigh[i];
        double* hist_i = list->listgranhistory->firstdouble[i];
        for (int jj = 0; jj < list->numneigh[i]; ++jj) f(i, jl[jj] & NEIGHMASK, &hist_i[dnum * jj + off]);
    }
}

// The rule of compute pair/gran/local for newton off: a pair with a ghost is handled on one
// rank only, the one holding the atom of larger tag.
bool handles(int i, int j, int nlocal, const int* tag) { return j < nlocal || tag[i] > tag[j]; }

// Atom k as the contact geometry reads a body (dem/contact/kinematics.h). In post_force LIGGGHTS
// holds x(t + dt) and v, omega(t + dt/2), our engine's bodies between steps 3 and 5 of Fig. 1;
// their accelerations are not read with DashpotVelocity::half_step.
contact::BodyKinematics body(const Atom* a, int k) {
    const contact::V3<double> zero{0.0, 0.0, 0.0};
    return {{a->x[k][0], a->x[k][1], a->x[k][2]},
            {a->v[k][0], a->v[k][1], a->v[k][2]},
            {a->omega[k][0], a->omega[k][1], a->omega[k][2]},
            zero,
            zero,
            a->radius[k]};
}
constexpr contact::DashpotVelocity velocities = contact::DashpotVelocity::half_step;

// The overlap kept in a contact's first slot, whose 0 means "not touching": positive while
// touching, also where the geometry's overlap rounds to 0 beside a test that found it touching.
double kept_overlap(double overlap) { return std::max(overlap, std::numeric_limits<double>::denorm_min()); }

// One evaluated step of a touching contact, booked as our engine books it (event_booking.h) in
// the event's tally at `tally` and the tallies of the local bodies (stats slots; nullptr for a
// ghost); first touch if the contact was not touching at the step before.
struct StepBooking {
    double t;                      // [s]
    bool wall, first_touch;
    const contact::ContactGeometry<double>& g;
    double area, area_increase;    // [m^2]
};
void book_step(const StepBooking& c, double* tally, double* stats_i, double* stats_j) {
    engine::EventTally e = read_tally(tally);
    const double approach = -contact::dot(c.g.relative_velocity, c.g.normal);  // as contact_law gives it
    if (c.first_touch) engine::begin_event(e, c.t, approach, std::sqrt(contact::squared_norm(c.g.relative_velocity)));
    engine::add_step(e, c.g.overlap, c.area, c.area_increase);
    write_tally(e, tally);
    for (double* st : {stats_i, stats_j}) {
        if (!st) continue;
        engine::ParticleStats p = read_stats(st);
        if (c.first_touch) engine::count_contact(p, c.wall, approach);
        engine::add_area(p, c.wall, c.area_increase);
        write_stats(p, st);
    }
}
}  // namespace

void add_fix(LAMMPS* lmp, Fix* f) {
    Modify* m = lmp->modify;
    if (m->nfix == m->maxfix) {
        m->maxfix += 4;
        m->fix = static_cast<Fix**>(lmp->memory->srealloc(m->fix, m->maxfix * sizeof(Fix*), "modify:fix"));
        lmp->memory->grow(m->fmask, m->maxfix, "modify:fmask");
    }
    m->fix[m->nfix] = f;
    m->fmask[m->nfix] = f->setmask();
    m->nfix++;
    f->post_create();
}

ContactFix::ContactFix(LAMMPS* lmp, RunState& state) : Fix(lmp, 3, const_cast<char**>(fix_args)), s_(state) {}

int ContactFix::setmask() { return FixConst::PRE_EXCHANGE | FixConst::POST_FORCE | FixConst::END_OF_STEP; }

void ContactFix::pre_exchange() {
    // LIGGGHTS' next neighbour list keeps a pair's history only if it touches at this step's
    // positions: a contact that separates now would lose its record. End such contacts first,
    // with the old list still valid and the ghosts brought to this step's positions (the old
    // ghost lists still hold until LIGGGHTS exchanges the atoms).
    const double t0 = MPI_Wtime();
    find_properties();
    comm->forward_comm();
    const double t = static_cast<double>(update->ntimestep) * s_.dt_s;
    double** x = atom->x;
    const double* radius = atom->radius;
    for_each_pair(lmp, this, [&](int i, int j, double* h) {
        if (h[pp_overlap] == 0.0) return;
        const double dx = x[i][0] - x[j][0], dy = x[i][1] - x[j][1], dz = x[i][2] - x[j][2];
        const double rs = radius[i] + radius[j];
        if (dx * dx + dy * dy + dz * dz >= rs * rs) end_pair_event(i, j, h, t);
    });
    s_.bookkeeping_seconds += MPI_Wtime() - t0;
}

bool ContactFix::history_args(char** args) {
    static const char* names[pair_slots] = {"tribo_overlap", "tribo_t_start", "tribo_area_sum", "tribo_area_max",
                                            "tribo_impact_speed", "tribo_relative_speed", "tribo_overlap_max"};
    for (int k = 0; k < pair_slots; ++k) {
        args[2 * k] = const_cast<char*>(names[k]);
        args[2 * k + 1] = const_cast<char*>("0");  // symmetric: the same value seen from i or j
    }
    return true;
}

void ContactFix::find_properties() {
    charges_ = property_fix(lmp, charge_property);
    wall_ = property_fix(lmp, wall_property);
}

void ContactFix::end_pair_event(int i, int j, double* h, double t) {
    Atom* a = atom;
    double** q = charges_->array_atom;
    if (handles(i, j, a->nlocal, a->tag)) {
        const int id = s_.layout.id();
        engine::EventBodies b{.particle_i = static_cast<int>(q[i][id]), .species_i = a->type[i] - 1,
                              .particle_j = static_cast<int>(q[j][id]), .species_j = a->type[j] - 1};
        if (b.particle_i > b.particle_j) {  // the smaller id first, whichever rank saw the pair
            std::swap(b.particle_i, b.particle_j);
            std::swap(b.species_i, b.species_j);
        }
        // isolated: not tracked on this engine (the overlap check is our engine's)
        s_.events.push_back(engine::event_record(b, read_tally(h + pp_tally), t, false));
    }
    std::fill(h, h + pair_slots, 0.0);
}

void ContactFix::end_wall_event(int i, int w, double* b, double t) {
    double** q = charges_->array_atom;
    const engine::EventBodies bodies{.particle_i = static_cast<int>(q[i][s_.layout.id()]), .species_i = atom->type[i] - 1,
                                     .wall_index = w, .wall_part = static_cast<int>(b[AtomLayout::part])};
    s_.events.push_back(engine::event_record(bodies, read_tally(b + AtomLayout::tally), t, false));
    for (int k = AtomLayout::overlap; k <= AtomLayout::part; ++k) b[k] = 0.0;
}

void ContactFix::post_force(int) {
    const double t0 = MPI_Wtime();
    find_properties();  // the arrays move when LIGGGHTS grows them: look them up every step
    charges_->do_forward_comm();  // ghosts carry their owner's charges and exit flags
    const AtomLayout& L = s_.layout;
    const int C = L.channels, n_sp = static_cast<int>(s_.species.size());
    const double t = static_cast<double>(update->ntimestep) * s_.dt_s;
    Atom* a = atom;
    const int nlocal = a->nlocal;
    double **x = a->x, *radius = a->radius;
    const int* type = a->type;
    double** q = charges_->array_atom;
    double** wl = wall_->array_atom;
    std::vector<double>& dq = dq_;  // charge moved this step [local atom * C + channel]
    dq.assign(static_cast<std::size_t>(nlocal) * C, 0.0);

    // Particle-particle contacts, over LIGGGHTS' neighbour list (half list, newton off).
    for_each_pair(lmp, this, [&](int i, int j, double* h) {
        const double dx = x[i][0] - x[j][0], dy = x[i][1] - x[j][1], dz = x[i][2] - x[j][2];
        const double rs = radius[i] + radius[j], rsq = dx * dx + dy * dy + dz * dz;
        const bool gone = q[i][L.exited()] != 0.0 || q[j][L.exited()] != 0.0;
        if (rsq >= rs * rs || gone) {
            if (h[pp_overlap] > 0.0) end_pair_event(i, j, h, t);
            return;
        }
        // The geometry, Eq. 3 and Eq. 11 as our engine's contact law has them (dem/contact/).
        const contact::ContactGeometry<double> g = contact::sphere_sphere_geometry(body(a, i), body(a, j), s_.dt_s, velocities);
        const double r_eff = contact::effective_radius(radius[i], radius[j]);
        const double area = contact::contact_area(r_eff, g.overlap);
        const double dA = contact::contact_area_increase(contact::contact_area(r_eff, h[pp_overlap]), area);
        const bool local_j = j < nlocal;
        book_step({t, false, h[pp_overlap] == 0.0, g, area, dA}, h + pp_tally, wl[i] + L.stats(),
                  local_j ? wl[j] + L.stats() : nullptr);
        h[pp_overlap] = kept_overlap(g.overlap);
        if (dA <= 0.0) return;
        if (handles(i, j, nlocal, a->tag)) ++s_.transfers;
        const int si = type[i] - 1, sj = type[j] - 1;
        const double Si = charging::sphere_surface(radius[i]), Sj = charging::sphere_surface(radius[j]);
        for (int c = 0; c < C; ++c) {
            const model::ChargeChannel& ch = s_.channels[c];
            const bool same = si == sj;
            const double kappa = same ? ch.species[si].kappa_pp_self : ch.pairs[si * n_sp + sj].kappa_pp;  // Eqs. 17, 18
            const double e0g = same ? 0.0 : ch.pairs[si * n_sp + sj].eps0_gamma;                          // Eq. 14
            const double d = charging::pair_transfer(q[i][c], Si, q[j][c], Sj, e0g, 0.0, kappa, dA);
            dq[static_cast<std::size_t>(i) * C + c] += d;
            if (local_j) dq[static_cast<std::size_t>(j) * C + c] -= d;
        }
    });

    // Particle-wall contacts: our wall queries, per particle and wall (tube 0, baffle last).
    for (int i = 0; i < nlocal; ++i) {
        double& seen = wl[i][L.stats() + AtomLayout::rank_plus_one];  // migrates with the atom
        if (seen != 0.0 && seen != comm->me + 1) ++s_.migrations;
        seen = comm->me + 1;
        if (q[i][L.exited()] != 0.0) continue;
        const Vec3 p(x[i][0], x[i][1], x[i][2]);
        const double r = radius[i];
        for (int w = 0; w < L.walls; ++w) {
            double* b = wl[i] + w * AtomLayout::wall_block;
            const Vec3 check(b[AtomLayout::check_x], b[AtomLayout::check_y], b[AtomLayout::check_z]);
            // Clear of the wall at the last query by `clearance`: no contact until it moved as far.
            if (b[AtomLayout::overlap] == 0.0 && b[AtomLayout::clearance] > 0.0 &&
                (p - check).squaredNorm() < b[AtomLayout::clearance] * b[AtomLayout::clearance])
                continue;
            const engine::WallQuery wq = s_.walls.query(w, p, s_.wall_horizon_m);
            const double delta = r - wq.surface_distance;
            if (!wq.exact || delta <= 0.0) {
                if (b[AtomLayout::overlap] > 0.0) end_wall_event(i, w, b, t);
                b[AtomLayout::check_x] = p.x(), b[AtomLayout::check_y] = p.y(), b[AtomLayout::check_z] = p.z();
                b[AtomLayout::clearance] = -delta;
                continue;
            }
            const contact::ContactGeometry<double> g = contact::sphere_wall_geometry(
                body(a, i), contact::to_v3(wq.point), contact::to_v3(wq.normal), s_.dt_s, velocities);
            const double r_eff = contact::effective_radius_wall(r);  // the flat reading (check_liggghts_case)
            const double area = contact::contact_area(r_eff, g.overlap);
            const double dA = contact::contact_area_increase(contact::contact_area(r_eff, b[AtomLayout::overlap]), area);
            const bool first_touch = b[AtomLayout::overlap] == 0.0;
            if (first_touch) b[AtomLayout::part] = wq.part;
            book_step({t, true, first_touch, g, area, dA}, b + AtomLayout::tally, wl[i] + L.stats(), nullptr);
            b[AtomLayout::overlap] = kept_overlap(g.overlap);
            b[AtomLayout::clearance] = 0.0;
            if (dA <= 0.0 || !s_.walls_charge) continue;
            ++s_.transfers;
            const int si = type[i] - 1;
            const double Si = charging::sphere_surface(r);
            for (int c = 0; c < C; ++c) {
                const model::SpeciesCharging& sc = s_.channels[c].species[si];
                dq[static_cast<std::size_t>(i) * C + c] +=
                    charging::wall_transfer(q[i][c], Si, sc.sigma_sat_pw, 0.0, sc.kappa_pw, dA);  // Eqs. 12, 13, 16
            }
        }
    }
    for (int i = 0; i < nlocal; ++i)
        for (int c = 0; c < C; ++c) q[i][c] += dq[static_cast<std::size_t>(i) * C + c];
    s_.bookkeeping_seconds += MPI_Wtime() - t0;
}

void ContactFix::end_of_step() {
    const double t0 = MPI_Wtime();
    find_properties();
    const AtomLayout& L = s_.layout;
    const double t = static_cast<double>(update->ntimestep) * s_.dt_s;
    Atom* a = atom;
    double** q = charges_->array_atom;
    double** wl = wall_->array_atom;
    int local[2] = {0, 0};  // left through the bottom, escaped
    for (int i = 0; i < a->nlocal; ++i) {
        if (q[i][L.exited()] != 0.0) continue;
        const double* x = a->x[i];
        const double r = a->radius[i];
        const bool left = x[2] + r < s_.z_exit;
        const bool escaped = !left && (x[2] - r > s_.z_top + escape_margin_m || std::hypot(x[0], x[1]) > s_.tube_radius + r);
        if (!left && !escaped) continue;
        for (int w = 0; w < L.walls; ++w) {
            double* b = wl[i] + w * AtomLayout::wall_block;
            if (b[AtomLayout::overlap] > 0.0) end_wall_event(i, w, b, t);
        }
        FinishedParticle f;
        f.stats = read_stats(wl[i] + L.stats());
        f.stats.id = static_cast<int>(q[i][L.id()]);
        f.stats.species = a->type[i] - 1;
        f.stats.t_exit = left ? t : -1.0;
        f.escaped = escaped;
        if (left) f.exit_charge.assign(q[i], q[i] + L.channels);
        s_.finished.push_back(std::move(f));
        q[i][L.exited()] = 1.0;
        ++local[left ? 0 : 1];
    }
    int global[2];
    MPI_Allreduce(local, global, 2, MPI_INT, MPI_SUM, world);
    if (global[0] + global[1] > 0) {
        // The open particle-particle contacts of the particles that left end now, as in our
        // engine's removal; their partners' ranks learn of the exit through the ghosts.
        charges_->do_forward_comm();
        q = charges_->array_atom;
        for_each_pair(lmp, this, [&](int i, int j, double* h) {
            if (h[pp_overlap] > 0.0 && (q[i][L.exited()] != 0.0 || q[j][L.exited()] != 0.0)) end_pair_event(i, j, h, t);
        });
        s_.exited += global[0];
        s_.escaped += global[1];
        s_.last_exit_s = t;
    }
    s_.bookkeeping_seconds += MPI_Wtime() - t0;
}

}  // namespace tribo::liggghts
