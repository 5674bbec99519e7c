#include "dem/charging/charge_tracker.h"

#include "dem/charging/calibration.h"
#include "dem/charging/transfer.h"

#include <limits>
#include <stdexcept>

namespace tribo::charging {

ChargeTracker::ChargeTracker(std::vector<model::ChargeChannel> channels, bool walls_charge, NearFieldSettings near_field)
    : channels_(std::move(channels)), walls_charge_(walls_charge), q_(channels_.size()), exit_(channels_.size()),
      near_(near_field) {
    if (channels_.empty()) throw std::invalid_argument("charge tracker: no channel");
}

void ChargeTracker::attach(const engine::Engine& e) {
    engine_ = &e;
    sources_stale_ = true;
    const std::size_t n = e.species().size();
    for (const model::ChargeChannel& c : channels_)
        if (c.species.size() != n || c.pairs.size() != n * n)
            throw std::invalid_argument("charge tracker: channel " + c.name + " does not match the engine's species");
}

void ChargeTracker::on_insert(int slot) {
    sources_stale_ = true;
    const auto& p = engine_->particles();
    const int sp = p.species[slot];
    const int id = p.stats[slot].id;
    for (std::size_t c = 0; c < channels_.size(); ++c) {
        if (static_cast<int>(q_[c].size()) <= slot) q_[c].resize(slot + 1, 0.0);
        q_[c][slot] = channels_[c].species[sp].initial_charge;
        if (slot < static_cast<int>(cached_force_.size())) cached_force_[slot] = Vec3::Zero();  // a reused slot
        if (static_cast<int>(exit_[c].size()) <= id) exit_[c].resize(id + 1, std::numeric_limits<double>::quiet_NaN());
    }
}

void ChargeTracker::on_state_loaded(const engine::Engine& e) {
    sources_stale_ = true;
    const auto& p = e.particles();
    for (std::size_t c = 0; c < channels_.size(); ++c) {
        if (q_[c].size() != static_cast<std::size_t>(p.size()))
            throw engine::StateError("restart state: the charges do not cover the particles' slots");
        for (const engine::ParticleStats& st : p.stats)
            if (st.id < 0 || st.id >= static_cast<int>(exit_[c].size()))
                throw engine::StateError("restart state: the exit charges do not cover the particles' ids");
    }
}

void ChargeTracker::on_exit(int slot) {
    sources_stale_ = true;
    const int id = engine_->particles().stats[slot].id;
    for (std::size_t c = 0; c < channels_.size(); ++c) exit_[c][id] = q_[c][slot];
}

void ChargeTracker::refresh_sources() {
    // The centres move only in the engine's drift pass, once per step: within a step (body forces,
    // then every contact) the sources are those of the first call.
    if (!sources_stale_ && sources_step_ == engine_->steps()) return;
    const auto& p = engine_->particles();
    positions_.resize(p.motion.size());
    for (int s : p.active_slots) positions_[s] = p.motion[s].position;
    const geometry::BaffleStack* baffle = engine_->walls().baffle ? &*engine_->walls().baffle : nullptr;
    const geometry::Tube* tube = engine_->walls().tube ? &*engine_->walls().tube : nullptr;
    sources_.reset(positions_, p.active_slots, baffle, tube, near_);
    sources_step_ = engine_->steps();
    sources_stale_ = false;
}

Vec3 ChargeTracker::field_at(int channel, int slot, int partner_slot) {
    const auto& p = engine_->particles();
    refresh_sources();
    const Vec3 e = near_field_sum(sources_.terms_at(slot), q_[channel], partner_slot);  // Eq. 22
    if (channel == 0) {
        const double weight = engine_->settings().gravity.norm() * engine_->species()[p.species[slot]].mass_kg;
        max_force_to_weight_ = std::max(max_force_to_weight_, std::abs(q_[0][slot]) * e.norm() / weight);
    }
    return e;
}

void ChargeTracker::on_area_increase(int i, int j, int wall, double dA, const Eigen::Vector3d& normal) {
    const auto& p = engine_->particles();
    const int si = p.species[i];
    const double Si = sphere_surface(p.radius[i]);
    ++transfers_;
    if (j < 0) {
        (void)wall;
        if (!walls_charge_) return;
        for (std::size_t c = 0; c < channels_.size(); ++c) {
            const model::SpeciesCharging& s = channels_[c].species[si];
            // eps0 E_near . n_iw, with n_iw from the particle towards the wall (= -normal).
            const double e0en = near_.enabled ? -epsilon0 * field_at(static_cast<int>(c), i, -1).dot(normal) : 0.0;
            q_[c][i] += wall_transfer(q_[c][i], Si, s.sigma_sat_pw, e0en, s.kappa_pw, dA);  // Eqs. 12, 13, 16, 20
        }
        return;
    }
    const int sj = p.species[j];
    const double Sj = sphere_surface(p.radius[j]);
    const std::size_t n = engine_->species().size();
    for (std::size_t c = 0; c < channels_.size(); ++c) {
        const model::ChargeChannel& ch = channels_[c];
        double kappa, eps0_gamma;
        if (si == sj) {
            kappa = ch.species[si].kappa_pp_self;  // Eq. 18, Gamma = 0
            eps0_gamma = 0.0;
        } else {
            kappa = ch.pairs[si * n + sj].kappa_pp;  // Eqs. 14, 17
            eps0_gamma = ch.pairs[si * n + sj].eps0_gamma;
        }
        double e0en = 0.0;
        if (near_.enabled) {
            // Section 2.3 step 4: the near fields at the two centres, interpolated to the contact
            // point, which lies r_i of the way from i to j (n_ij = -normal points from i to j).
            const Vec3 ei = field_at(static_cast<int>(c), i, j), ej = field_at(static_cast<int>(c), j, i);
            const double w = p.radius[i] / (p.radius[i] + p.radius[j]);
            e0en = -epsilon0 * (ei + w * (ej - ei)).dot(normal);
        }
        const double dq = pair_transfer(q_[c][i], Si, q_[c][j], Sj, eps0_gamma, e0en, kappa, dA);
        q_[c][i] += dq;
        q_[c][j] -= dq;  // conserved exactly: the same number added and taken
    }
}

void ChargeTracker::enable_forces(long interval_steps) {
    if (channels_.size() != 1)
        throw std::invalid_argument("charge tracker: electrostatic forces act on the motion, so they need exactly one channel");
    if (interval_steps < 1) throw std::invalid_argument("charge tracker: the force interval must be at least one step");
    force_interval_ = interval_steps;
    near_.enabled = true;
}

void ChargeTracker::add_forces(std::vector<Eigen::Vector3d>& force) {
    if (force_interval_ == 0) return;
    const auto& p = engine_->particles();
    if (force_calls_++ % force_interval_ == 0) {
        cached_force_.assign(p.size(), Vec3::Zero());
        for (int s : p.active_slots) cached_force_[s] = q_[0][s] * field_at(0, s, -1);  // F = q E_near (Eq. 22)
    }
    for (int s : p.active_slots)
        if (s < static_cast<int>(cached_force_.size())) force[s] += cached_force_[s];
}

double ChargeTracker::charge_inside(int channel) const {
    double sum = 0.0;
    for (int s : engine_->particles().active_slots) sum += q_[channel][s];
    return sum;
}

double ChargeTracker::exit_charge(int channel, int id) const {
    return id < static_cast<int>(exit_[channel].size()) ? exit_[channel][id] : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace tribo::charging
