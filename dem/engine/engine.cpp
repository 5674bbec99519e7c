#include "dem/engine/engine.h"

#include "dem/engine/event_booking.h"
#include "dem/engine/pair_batch.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>
#include <string>

namespace tribo::engine {

namespace {

// What the bookkeeping needs of entry m of a pair or a wall block (both hold these results).
template <class Block>
ContactBooking booking_of(const Block& b, int m, double dt) {
    return {b.overlap[m],
            b.area[m],
            b.area_increase[m],
            b.approach_speed[m],
            Vec3(b.vx[m], b.vy[m], b.vz[m]),
            b.damping_power[m] * dt,
            b.friction_work[m],
            b.stiffness_work[m]};
}

}  // namespace

using contact::PairParameters;

Engine::Engine(std::vector<model::Species> species, std::vector<PairParameters> pair_table,
               std::vector<PairParameters> wall_table, WallSet walls, EngineSettings settings)
    : species_(std::move(species)), pair_table_(std::move(pair_table)), wall_table_(std::move(wall_table)),
      walls_(std::move(walls)), settings_(settings), nlist_(0.0) {
    const std::size_t n = species_.size();
    if (n == 0) throw std::invalid_argument("engine: no species");
    if (pair_table_.size() != n * n ||
        (wall_table_.size() != n && wall_table_.size() != n * WallSet::curvature_classes))
        throw std::invalid_argument("engine: pair tables do not match the species");
    if (!(settings_.dt_s > 0.0)) throw std::invalid_argument("engine: dt must be positive");
    double r_min = species_[0].radius_m;
    for (const model::Species& s : species_) {
        max_radius_ = std::max(max_radius_, s.radius_m);
        r_min = std::min(r_min, s.radius_m);
    }
    if (settings_.skin_m <= 0.0) settings_.skin_m = 0.5 * r_min;
    if (settings_.wall_horizon_m <= 0.0) settings_.wall_horizon_m = max_radius_;
    nlist_ = NeighbourList(settings_.skin_m);
    lane_path_ = lane_path(settings_.lanes);
    n_walls_ = walls_.count();
}

double Engine::kinetic_and_potential(int s) const {
    const SphereMotion& m = p_.motion[s];
    const double mass = 1.0 / p_.inv_mass[s], inertia = 1.0 / p_.inv_inertia[s];
    return 0.5 * mass * m.velocity.squaredNorm() + 0.5 * inertia * m.angular_velocity.squaredNorm() -
           mass * settings_.gravity.dot(m.position);
}

int Engine::insert(int species, int id, const Vec3& x, const Vec3& v, const Vec3& w) {
    if (species < 0 || species >= static_cast<int>(species_.size())) throw std::out_of_range("engine: bad species");
    int s;
    if (!p_.free_slots.empty()) {
        s = p_.free_slots.back();
        p_.free_slots.pop_back();
    } else {
        s = p_.size();
        p_.motion.emplace_back();
        p_.force.emplace_back(Vec3::Zero());
        p_.torque.emplace_back(Vec3::Zero());
        p_.species.push_back(0);
        p_.radius.push_back(0.0);
        p_.inv_mass.push_back(0.0);
        p_.weight.emplace_back(Vec3::Zero());
        p_.inv_inertia.push_back(0.0);
        p_.position_at_build.emplace_back(Vec3::Zero());
        p_.wall_contact.resize(p_.wall_contact.size() + n_walls_);
        p_.wall_check.resize(p_.wall_check.size() + n_walls_);
        wall_part_at_touch_.resize(wall_part_at_touch_.size() + n_walls_, 0);
        p_.stats.emplace_back();
        p_.contacts_now.push_back(0);
        p_.active.push_back(0);
    }
    const model::Species& sp = species_[species];
    SphereMotion& m = p_.motion[s];
    m = SphereMotion{};
    m.position = x;
    m.velocity = v;
    m.angular_velocity = w;
    m.acceleration = settings_.gravity;  // free flight until its first contact
    p_.species[s] = species;
    p_.radius[s] = sp.radius_m;
    p_.inv_mass[s] = 1.0 / sp.mass_kg;
    p_.weight[s] = settings_.gravity / p_.inv_mass[s];
    p_.inv_inertia[s] = 1.0 / sp.inertia_kg_m2;
    for (int w2 = 0; w2 < n_walls_; ++w2) {
        p_.wall_contact[s * n_walls_ + w2] = ContactState{};
        p_.wall_check[s * n_walls_ + w2].clearance = -1.0;  // query at the first step
    }
    p_.stats[s] = ParticleStats{};
    p_.contacts_now[s] = 0;
    p_.stats[s].id = id;
    p_.stats[s].species = species;
    p_.stats[s].t_insert = time_;
    p_.active[s] = 1;
    p_.active_slots.insert(std::lower_bound(p_.active_slots.begin(), p_.active_slots.end(), s), s);
    rebuild_ = true;
    inflow_ += kinetic_and_potential(s);
    if (observer_) observer_->on_insert(s);
    return s;
}

bool Engine::overlaps(int species, const Vec3& x) const {
    const double r = species_.at(species).radius_m;
    for (int s : p_.active_slots) {
        const double reach = r + p_.radius[s];
        if ((p_.motion[s].position - x).squaredNorm() < reach * reach) return true;
    }
    for (int w = 0; w < n_walls_; ++w)
        if (walls_.query(w, x, r).surface_distance < r) return true;
    return false;
}

void Engine::end_event(ContactState& st, int i, int j, int wall, int part) {
    --p_.contacts_now[i];
    if (j >= 0) --p_.contacts_now[j];
    if (observer_)
        observer_->on_contact_end(event_record({.particle_i = p_.stats[i].id, .species_i = p_.species[i],
                                                .particle_j = j >= 0 ? p_.stats[j].id : -1,
                                                .species_j = j >= 0 ? p_.species[j] : -1, .wall_index = wall, .wall_part = part},
                                               st.event, time_, st.isolated));
    st = ContactState{};
}

void Engine::remove(int s) {
    if (s < 0 || s >= p_.size() || !p_.active[s]) throw std::out_of_range("engine: removing an inactive slot");
    const auto& pairs = nlist_.pairs();
    for (std::size_t k = 0; k < pairs.size(); ++k)
        if ((pairs[k].i == s || pairs[k].j == s) && pairs[k].state >= 0) {
            ContactState& st = nlist_.states()[pairs[k].state];
            if (st.touching) end_event(st, pairs[k].i, pairs[k].j, -1, 0);
            nlist_.close_state(k);
        }
    for (int w = 0; w < n_walls_; ++w)
        if (p_.wall_contact[s * n_walls_ + w].touching)
            end_event(p_.wall_contact[s * n_walls_ + w], s, -1, w, wall_part_at_touch_[s * n_walls_ + w]);
    outflow_ += kinetic_and_potential(s);
    p_.stats[s].t_exit = time_;
    if (observer_) observer_->on_exit(s);
    p_.active[s] = 0;
    p_.active_slots.erase(std::lower_bound(p_.active_slots.begin(), p_.active_slots.end(), s));
    p_.free_slots.push_back(s);
    rebuild_ = true;
}

template <bool Wall>
void Engine::begin_or_continue(ContactState& st, const ContactBooking& c, int i, int j, WorkTally& work) {
    ParticleStats& si = p_.stats[i];
    if (!st.touching) {
        st.touching = true;
        begin_event(st.event, time_, c.approach_speed, c.relative_velocity.norm());
        ++p_.contacts_now[i];
        count_contact(si, Wall, c.approach_speed);
        if constexpr (!Wall) {
            ++p_.contacts_now[j];
            count_contact(p_.stats[j], false, c.approach_speed);
        }
    }
    // (Once shared, a contact stays so: the counts need not be read again.)
    if (st.isolated && (p_.contacts_now[i] > 1 || (!Wall && p_.contacts_now[j] > 1))) st.isolated = false;
    add_step(st.event, c.overlap, c.area, c.area_increase);
    add_area(si, Wall, c.area_increase);
    if constexpr (!Wall) add_area(p_.stats[j], false, c.area_increase);
    work.damping += c.damping_work;
    work.friction += c.friction_work;
    work.stiffness += c.stiffness_work;
}

void Engine::pair_contacts() {
    const std::size_t ns = species_.size();
    const std::size_t n_pairs = nlist_.pairs().size();
    // Raw views of the arrays the loop reads and writes (nothing resizes them here: the state
    // pool never reallocates between builds), so that the compiler need not reload each
    // vector's data pointer after every store.
    const PairIndex* pairs = nlist_.pairs().data();
    ContactState* states = nlist_.states().data();
    const SphereMotion* motion = p_.motion.data();
    const double* radius = p_.radius.data();
    const int* species = p_.species.data();
    Vec3* force = p_.force.data();
    Vec3* torque = p_.torque.data();
    const PairParameters* table = pair_table_.data();
    // Blocks of pairs in pair order: the overlapping ones are evaluated together (pair_batch.h),
    // then every pair that overlaps or stops touching is booked in order.
    PairBlock& block = block_;
    const SphereCentre* centre = centres_.data();
    int booked[PairBlock::capacity];  // pair index, or -1 - index for a contact that ends
    ContactState* contact_state[PairBlock::capacity];  // of each contact in the block
    const bool single_species = ns == 1;
    WorkTally work = work_;
    const double dt = settings_.dt_s;
    for (std::size_t k = 0; k < n_pairs;) {
        int nb = 0;
        block.n = 0;
        k = scan_pairs(pairs, k, n_pairs, centre, booked, PairBlock::capacity, nb, lane_count(lane_path_));
        // The overlapping ones fill the block (contacts that end are rare: a predictable branch).
        for (int b = 0; b < nb; ++b) {
            if (booked[b] < 0) continue;
            const std::size_t kk = booked[b];
            const PairIndex& e = pairs[kk];
            const int m = block.n++;
            block.i[m] = e.i;
            block.j[m] = e.j;
            block.params[m] = single_species ? table : &table[species[e.i] * ns + species[e.j]];
            ContactState& st = e.state >= 0 ? states[e.state] : nlist_.open_state(kk);
            contact_state[m] = &st;
            block.history[m] = &st.history;
        }
        evaluate_pair_block(block, lane_path_, motion, radius, settings_.contact, settings_.dt_s, settings_.dashpot_velocity);
        contact_evaluations_ += block.n;
        for (int b = 0, m = 0; b < nb; ++b) {
            if (booked[b] < 0) {
                const int kk = -1 - booked[b];
                end_event(states[pairs[kk].state], pairs[kk].i, pairs[kk].j, -1, 0);
                nlist_.close_state(kk);
                continue;
            }
            const int i = block.i[m], j = block.j[m];
            ContactState& state = *contact_state[m];
            const Vec3 on_i = block.force_on_i(m);
            force[i] += on_i;
            force[j] -= on_i;
            torque[i] += block.torque_i(m);
            torque[j] += block.torque_j(m);
            const ContactBooking c = booking_of(block, m, dt);
            begin_or_continue<false>(state, c, i, j, work);
            if (observer_ && c.area_increase > 0.0) observer_->on_area_increase(i, j, -1, c.area_increase, block.normal(m));
            ++m;
        }
    }
    work_ = work;
}

void Engine::book_wall(const WallBooking& e, WorkTally& work) {
    const int s = e.slot, w = e.wall, k = s * n_walls_ + w;
    ContactState& st = p_.wall_contact[k];
    if (e.m < 0) {
        end_event(st, s, -1, w, wall_part_at_touch_[k]);
        return;
    }
    const WallBlock& block = wall_block_;
    const int m = e.m;
    p_.force[s] += block.force(m);
    p_.torque[s] += block.torque(m);
    if (!st.touching) wall_part_at_touch_[k] = e.part;
    const ContactBooking c = booking_of(block, m, settings_.dt_s);
    begin_or_continue<true>(st, c, s, -1, work);
    if (observer_ && c.area_increase > 0.0) observer_->on_area_increase(s, -1, w, c.area_increase, block.normal(m));
}

[[gnu::flatten]] void Engine::wall_contacts() {
    const double horizon_extra = settings_.wall_horizon_m;
    const bool has_tube = walls_.tube.has_value();  // the tube is wall 0
    // The walls due this step (found in step()'s drift pass, in slot then wall order) are
    // queried a batch at a time: the tube's queries of a batch are answered together
    // (tube_batch.h), the others one by one.
    // Then, in the same order, the overlapping contacts fill a block that is evaluated at once
    // (wall_batch.h), and every contact that overlaps or stops touching is booked.
    WallBlock& block = wall_block_;
    TubeBatch& tubes = tube_batch_;
    static_assert(TubeBatch::capacity == WallBlock::capacity);
    int tube_index[WallBlock::capacity];  // of a pending query in the tube batch, or -1
    WallBooking booked[WallBlock::capacity];
    WorkTally work = work_;
    // Answers the pending queries and books them (at most one block entry each: the block
    // holds them all), then evaluates the block and books it.
    auto flush = [&](const DueWall* pending, int np) {
        tubes.n = 0;
        for (int e = 0; e < np; ++e) {
            tube_index[e] = -1;
            if (!has_tube || pending[e].wall != 0) continue;
            const Vec3& x = p_.motion[pending[e].slot].position;
            const int t = tube_index[e] = tubes.n++;
            tubes.x[t] = x.x();
            tubes.y[t] = x.y();
            tubes.z[t] = x.z();
        }
        if (tubes.n > 0) query_tube_batch(*walls_.tube, tubes, lane_path_);
        int nb = 0;
        block.n = 0;
        for (int e = 0; e < np; ++e) {
            const int s = pending[e].slot, w = pending[e].wall, t = tube_index[e], k = s * n_walls_ + w;
            const Vec3& x = p_.motion[s].position;
            const double r = p_.radius[s];
            const WallQuery q = t >= 0 ? WallQuery{tubes.distance[t], Vec3(tubes.px[t], tubes.py[t], tubes.pz[t]),
                                                   Vec3(tubes.nx[t], tubes.ny[t], tubes.nz[t]), tubes.part[t], true}
                                       : walls_.query(w, x, r + horizon_extra);
            const double overlap = r - q.surface_distance;
            ParticleStore::WallCheck& check = p_.wall_check[k];
            ContactState& st = p_.wall_contact[k];
            if (overlap <= 0.0) {
                if (st.touching) booked[nb++] = {s, w, 0, -1};
                check.position = x;
                check.clearance = -overlap;
            } else {
                check.clearance = -1.0;
                ++contact_evaluations_;
                const int m = block.n++;
                block.slot[m] = s;
                store_point_and_normal(block, m, q);
                // The part at first touch fixes the parameters for the whole event, so that a
                // sphere sliding from a face onto an edge does not jump in r* and area (Eq. 11).
                block.params[m] = &wall_parameters(p_.species[s], w, st.touching ? wall_part_at_touch_[k] : q.part);
                block.history[m] = &st.history;
                booked[nb++] = {s, w, q.part, m};
            }
        }
        evaluate_wall_block(block, lane_path_, p_.motion.data(), p_.radius.data(), settings_.contact, settings_.dt_s,
                            settings_.dashpot_velocity);
        for (int b = 0; b < nb; ++b) book_wall(booked[b], work);
        wall_queries_ += np;
    };
    const int n_due = static_cast<int>(due_walls_.size());
    for (int e = 0; e < n_due; e += WallBlock::capacity) flush(due_walls_.data() + e, std::min(WallBlock::capacity, n_due - e));
    work_ = work;
}

void Engine::step() {
    const double dt = settings_.dt_s;
    // 1. Move: Fig. 1 steps 2-3; in the same pass, start the forces from gravity and see whether
    //    some particle has moved far enough for the neighbour list to be rebuilt.
    //    Also copy the centres for the pair scan, and find the walls to query: the distance to
    //    a surface changes no faster than the centre moves (it is 1-Lipschitz), so a particle
    //    that has moved less than its clearance since the last query cannot touch (a touching
    //    contact has clearance -1: queried every step).
    const double rebuild_sq = nlist_.rebuild_distance_sq();
    bool moved_far = false;
    centres_.resize(p_.motion.size());
    due_walls_.clear();  // keeps its capacity: no allocation after the first steps
    for (int s : p_.active_slots) {
        SphereMotion& m = p_.motion[s];
        drift_and_half_kick(m, dt);
        const Vec3& x = m.position;
        moved_far |= (x - p_.position_at_build[s]).squaredNorm() > rebuild_sq;
        p_.force[s] = p_.weight[s];
        p_.torque[s].setZero();
        centres_[s] = {x, p_.radius[s]};
        for (int w = 0; w < n_walls_; ++w) {
            const ParticleStore::WallCheck& check = p_.wall_check[s * n_walls_ + w];
            if (check.clearance > 0.0 && (x - check.position).squaredNorm() < check.clearance * check.clearance) continue;
            due_walls_.push_back({s, w});
        }
    }
    time_ += dt;
    // 2. Find contacts.
    if (rebuild_ || moved_far) {
        nlist_.build(p_, max_radius_);
        rebuild_ = false;
    }
    if (body_forces_) body_forces_->add_forces(p_.force);
    // 3. Overlaps, area changes and forces (Fig. 1 step 4).
    pair_contacts();
    wall_contacts();
    // 4. Second half kick (Fig. 1 step 5).
    for (int s : p_.active_slots)
        set_acceleration_and_half_kick(p_.motion[s], p_.force[s] * p_.inv_mass[s], p_.torque[s] * p_.inv_inertia[s], dt);
    ++steps_;
}

EnergyAccount Engine::energy() const {
    EnergyAccount e;
    for (int s : p_.active_slots) {
        const SphereMotion& m = p_.motion[s];
        const double mass = 1.0 / p_.inv_mass[s];
        e.kinetic += 0.5 * mass * m.velocity.squaredNorm() + 0.5 / p_.inv_inertia[s] * m.angular_velocity.squaredNorm();
        e.potential -= mass * settings_.gravity.dot(m.position);
    }
    const int ns = static_cast<int>(species_.size());
    auto elastic = [&](const ContactState& st, const PairParameters& p) {
        if (!st.touching) return;
        const double d = st.history.overlap;
        e.elastic_normal += contact::hertz_elastic_energy(p.Y_eff, p.r_eff, d);
        const double kt = contact::mindlin_shear_stiffness(p.G_eff, p.r_eff, d);
        if (kt > 0.0) e.elastic_shear += st.history.shear_spring.squaredNorm() / (2.0 * kt);
    };
    for (std::size_t k = 0; k < nlist_.pairs().size(); ++k) {
        const PairIndex& pe = nlist_.pairs()[k];
        if (pe.state >= 0) elastic(nlist_.states()[pe.state], pair_table_[p_.species[pe.i] * ns + p_.species[pe.j]]);
    }
    for (int s : p_.active_slots)
        for (int w = 0; w < n_walls_; ++w)
            elastic(p_.wall_contact[s * n_walls_ + w], wall_parameters(p_.species[s], w, wall_part_at_touch_[s * n_walls_ + w]));
    e.damping_work = work_.damping;
    e.friction_work = work_.friction;
    e.stiffness_work = work_.stiffness;
    e.inflow = inflow_;
    e.outflow = outflow_;
    return e;
}

// Every field of the dynamic state, in one order for writing and reading (Archive: StateWriter
// with a const engine, StateReader with a mutable one).
template <class Archive, class Self>
void Engine::state_fields(Archive& a, Self& e) {
    auto& p = e.p_;
    a.vec(p.motion), a.vec(p.force), a.vec(p.torque), a.vec(p.species), a.vec(p.radius), a.vec(p.inv_mass);
    a.vec(p.inv_inertia), a.vec(p.weight), a.vec(p.position_at_build), a.vec(p.wall_contact), a.vec(p.wall_check);
    a.vec(p.stats), a.vec(p.contacts_now), a.vec(p.active), a.vec(p.active_slots), a.vec(p.free_slots);
    e.nlist_.state_fields(a, e.nlist_);
    a.pod(e.time_), a.pod(e.steps_), a.pod(e.max_radius_), a.pod(e.rebuild_), a.vec(e.wall_part_at_touch_);
    a.pod(e.contact_evaluations_), a.pod(e.wall_queries_), a.pod(e.work_), a.pod(e.inflow_), a.pod(e.outflow_);
}

void Engine::save_state(StateWriter& w) const { state_fields(w, *this); }
void Engine::load_state(StateReader& r) {
    const double max_radius = max_radius_;  // the species' largest, set by the constructor
    state_fields(r, *this);
    check_loaded_state(max_radius);
    nlist_.reserve_states();
    if (observer_) observer_->on_state_loaded(*this);
}

// A loaded state is used only if it is one this engine could have saved: every per-slot array
// as long as the slots, every slot index and species index in range, the active and free slots
// a partition of the slots, the neighbour list's pairs and contact states consistent, and the
// active spheres' motion finite and within a kilometre (the cell grid's arithmetic stays finite).
void Engine::check_loaded_state(double max_radius) const {
    const auto fail = [](const std::string& what) { throw StateError("restart state: " + what); };
    const std::size_t n = p_.motion.size(), nw = static_cast<std::size_t>(n_walls_);
    const int ns = static_cast<int>(species_.size());
    for (const std::size_t size : {p_.force.size(), p_.torque.size(), p_.species.size(), p_.radius.size(), p_.inv_mass.size(),
                                   p_.inv_inertia.size(), p_.weight.size(), p_.position_at_build.size(), p_.stats.size(),
                                   p_.contacts_now.size(), p_.active.size()})
        if (size != n) fail("per-slot arrays of different lengths");
    if (p_.wall_contact.size() != n * nw || p_.wall_check.size() != n * nw || wall_part_at_touch_.size() != n * nw)
        fail("per-slot wall arrays of the wrong length");
    if (max_radius_ != max_radius || !std::isfinite(time_) || time_ < 0.0 || steps_ < 0 || !valid_bool(rebuild_))
        fail("the engine's time, step count or species do not belong to this case");
    for (std::size_t s = 0; s < n; ++s) {
        const int sp = p_.species[s];
        if (sp < 0 || sp >= ns || p_.stats[s].species != sp || p_.stats[s].id < 0) fail("slot " + std::to_string(s) + ": a species or id out of range");
        // The per-species constants exactly as insert() sets them.
        if (p_.radius[s] != species_[sp].radius_m || p_.inv_mass[s] != 1.0 / species_[sp].mass_kg ||
            p_.inv_inertia[s] != 1.0 / species_[sp].inertia_kg_m2)
            fail("slot " + std::to_string(s) + ": radius or mass not those of its species");
        if (p_.active[s] != 0 && p_.active[s] != 1) fail("slot " + std::to_string(s) + ": neither active nor free");
        for (std::size_t w = 0; w < nw; ++w) {
            const ContactState& st = p_.wall_contact[s * nw + w];
            if (!valid_bool(st.touching) || !valid_bool(st.isolated)) fail("slot " + std::to_string(s) + ": a malformed wall contact");
        }
    }
    std::vector<char> seen(n, 0);
    int previous = -1;
    for (const int s : p_.active_slots) {
        if (s <= previous || s >= static_cast<int>(n) || !p_.active[s]) fail("the active slots are not ascending active slots");
        previous = s;
        seen[s] = 1;
        const SphereMotion& m = p_.motion[s];
        for (const Vec3* v : {&m.position, &m.velocity, &m.angular_velocity, &m.acceleration, &m.angular_acceleration})
            if (!v->allFinite()) fail("slot " + std::to_string(s) + ": non-finite motion");
        if (m.position.cwiseAbs().maxCoeff() > 1e3) fail("slot " + std::to_string(s) + ": a sphere a kilometre away");
    }
    for (const int s : p_.free_slots) {
        if (s < 0 || s >= static_cast<int>(n) || seen[s] || p_.active[s]) fail("a free slot is out of range, active or listed twice");
        seen[s] = 1;
    }
    if (p_.active_slots.size() + p_.free_slots.size() != n) fail("slots neither active nor free");
    nlist_.check_state(static_cast<int>(n));
}

}  // namespace tribo::engine
