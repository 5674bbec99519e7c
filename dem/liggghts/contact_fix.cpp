#include "dem/liggghts/contact_fix.h"

#include "dem/charging/transfer.h"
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
#include <numbers>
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
        engine::ContactEventRecord r{};
        r.wall = false;
        r.particle_i = static_cast<int>(q[i][id]), r.particle_j = static_cast<int>(q[j][id]);
        r.species_i = a->type[i] - 1, r.species_j = a->type[j] - 1;
        if (r.particle_i > r.particle_j) {  // the smaller id first, whichever rank saw the pair
            std::swap(r.particle_i, r.particle_j);
            std::swap(r.species_i, r.species_j);
        }
        r.wall_index = -1, r.wall_part = 0;
        r.t_start_s = h[pp_t_start], r.t_end_s = t, r.area_sum_m2 = h[pp_area_sum], r.area_max_m2 = h[pp_area_max];
        r.impact_speed_m_s = h[pp_impact_speed], r.relative_speed_m_s = h[pp_relative_speed];
        r.overlap_max_m = h[pp_overlap_max];
        r.isolated = false;  // not tracked on this engine (the overlap check is our engine's)
        s_.events.push_back(r);
    }
    std::fill(h, h + pair_slots, 0.0);
}

void ContactFix::end_wall_event(int i, int w, double* b, double t) {
    double** q = charges_->array_atom;
    engine::ContactEventRecord r{};
    r.wall = true;
    r.particle_i = static_cast<int>(q[i][s_.layout.id()]), r.particle_j = -1;
    r.species_i = atom->type[i] - 1, r.species_j = -1;
    r.wall_index = w, r.wall_part = static_cast<int>(b[AtomLayout::part]);
    r.t_start_s = b[AtomLayout::t_start], r.t_end_s = t, r.area_sum_m2 = b[AtomLayout::area_sum];
    r.area_max_m2 = b[AtomLayout::area_max], r.impact_speed_m_s = b[AtomLayout::impact_speed];
    r.relative_speed_m_s = b[AtomLayout::relative_speed], r.overlap_max_m = b[AtomLayout::overlap_max];
    r.isolated = false;
    s_.events.push_back(r);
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
    double **x = a->x, **v = a->v, **omega = a->omega, *radius = a->radius;
    const int* type = a->type;
    double** q = charges_->array_atom;
    double** wl = wall_->array_atom;
    std::vector<double>& dq = dq_;  // charge moved this step [local atom * C + channel]
    dq.assign(static_cast<std::size_t>(nlocal) * C, 0.0);
    const double pi = std::numbers::pi;

    // Particle-particle contacts, over LIGGGHTS' neighbour list (half list, newton off).
    for_each_pair(lmp, this, [&](int i, int j, double* h) {
        const double dx = x[i][0] - x[j][0], dy = x[i][1] - x[j][1], dz = x[i][2] - x[j][2];
        const double rs = radius[i] + radius[j], rsq = dx * dx + dy * dy + dz * dz;
        const bool gone = q[i][L.exited()] != 0.0 || q[j][L.exited()] != 0.0;
        if (rsq >= rs * rs || gone) {
            if (h[pp_overlap] > 0.0) end_pair_event(i, j, h, t);
            return;
        }
        const double dist = std::sqrt(rsq), delta = rs - dist;
        const double r_star = radius[i] * radius[j] / rs;                   // Eq. 3
        const double area = pi * r_star * delta;                            // Eq. 11
        const double dA = pi * r_star * std::max(0.0, delta - h[pp_overlap]);  // growth this step
        const bool local_j = j < nlocal;
        if (h[pp_overlap] == 0.0) {  // first touch
            const double nx = dx / dist, ny = dy / dist, nz = dz / dist;  // from j to i
            const double vx = v[i][0] - v[j][0], vy = v[i][1] - v[j][1], vz = v[i][2] - v[j][2];
            const double approach = -(vx * nx + vy * ny + vz * nz);
            // Contact points: x_i - r_i n and x_j + r_j n; their velocities v + omega x (point - centre).
            const double ri = radius[i], rj = radius[j];
            const double cx = vx - ri * (omega[i][1] * nz - omega[i][2] * ny) - rj * (omega[j][1] * nz - omega[j][2] * ny);
            const double cy = vy - ri * (omega[i][2] * nx - omega[i][0] * nz) - rj * (omega[j][2] * nx - omega[j][0] * nz);
            const double cz = vz - ri * (omega[i][0] * ny - omega[i][1] * nx) - rj * (omega[j][0] * ny - omega[j][1] * nx);
            h[pp_t_start] = t;
            h[pp_impact_speed] = approach;
            h[pp_relative_speed] = std::sqrt(cx * cx + cy * cy + cz * cz);
            for (int k : {i, j}) {
                if (k >= nlocal) continue;
                double* st = wl[k] + L.stats();
                st[AtomLayout::n_particle] += 1.0;
                st[AtomLayout::max_impact] = std::max(st[AtomLayout::max_impact], approach);
            }
        }
        h[pp_overlap] = delta;
        h[pp_area_sum] += dA;
        h[pp_area_max] = std::max(h[pp_area_max], area);
        h[pp_overlap_max] = std::max(h[pp_overlap_max], delta);
        wl[i][L.stats() + AtomLayout::area_particle] += dA;
        if (local_j) wl[j][L.stats() + AtomLayout::area_particle] += dA;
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
            double* st = wl[i] + L.stats();
            const double area = pi * r * delta;                                       // Eq. 11, r* = r (Eq. 3)
            const double dA = pi * r * std::max(0.0, delta - b[AtomLayout::overlap]);
            if (b[AtomLayout::overlap] == 0.0) {  // first touch; the normal points from the wall to the centre
                const Vec3 vi(v[i][0], v[i][1], v[i][2]), wi(omega[i][0], omega[i][1], omega[i][2]);
                b[AtomLayout::t_start] = t;
                b[AtomLayout::impact_speed] = -vi.dot(wq.normal);
                b[AtomLayout::relative_speed] = (vi + wi.cross(-r * wq.normal)).norm();
                b[AtomLayout::part] = wq.part;
                st[AtomLayout::n_wall] += 1.0;
                st[AtomLayout::max_impact] = std::max(st[AtomLayout::max_impact], b[AtomLayout::impact_speed]);
            }
            b[AtomLayout::overlap] = delta;
            b[AtomLayout::area_sum] += dA;
            b[AtomLayout::area_max] = std::max(b[AtomLayout::area_max], area);
            b[AtomLayout::overlap_max] = std::max(b[AtomLayout::overlap_max], delta);
            b[AtomLayout::clearance] = 0.0;
            st[AtomLayout::area_wall] += dA;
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
        const double* st = wl[i] + L.stats();
        f.stats.id = static_cast<int>(q[i][L.id()]);
        f.stats.species = a->type[i] - 1;
        f.stats.t_insert = st[AtomLayout::t_insert];
        f.stats.t_exit = left ? t : -1.0;
        f.stats.n_wall_contacts = static_cast<int>(st[AtomLayout::n_wall]);
        f.stats.n_particle_contacts = static_cast<int>(st[AtomLayout::n_particle]);
        f.stats.area_wall = st[AtomLayout::area_wall];
        f.stats.area_particle = st[AtomLayout::area_particle];
        f.stats.max_impact_speed = st[AtomLayout::max_impact];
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
