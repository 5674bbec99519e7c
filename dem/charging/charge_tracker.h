#pragma once
// Surface-state tribocharging in the DEM loop (paper Section 2.2): an observer of the engine
// that, for every contact whose area grew in a step, moves charge by the exact per-step
// relaxation of transfer.h, in one or several parameter channels (the paper's min, avg and max
// sets). Channels do not act back on the mechanics, so several ride on one mechanical run;
// with electrostatic forces on, a run carries one channel.
// E_contact = E_ij (Eq. 21, inside transfer.h) + E_near (Eq. 22, near_field.h) when enabled:
// at a particle-wall contact the near field at the centre, at a particle-particle contact the
// near fields at the two centres interpolated linearly to the contact point (Section 2.3, step 4).
#include "dem/charging/near_field_sources.h"
#include "model/charge_channel.h"
#include "dem/engine/state_io.h"
#include "dem/engine/engine.h"

#include <string>
#include <vector>

namespace tribo::charging {

class ChargeTracker : public engine::EngineObserver, public engine::BodyForces {
public:
    // walls_charge = false: walls take no charge (for checks of particle-particle exchange).
    explicit ChargeTracker(std::vector<model::ChargeChannel> channels, bool walls_charge = true,
                           NearFieldSettings near_field = NearFieldSettings{false});
    // Electrostatic forces q E_near on every particle, recomputed every `interval_steps` steps and
    // held in between; they act on the motion, so the tracker must then carry a single channel.
    void enable_forces(long interval_steps);
    void add_forces(std::vector<Eigen::Vector3d>& force) override;

    void attach(const engine::Engine& e) override;
    void on_insert(int slot) override;
    void on_area_increase(int i, int j, int wall, double dA, const Eigen::Vector3d& normal) override;
    void on_exit(int slot) override;
    // The charges loaded by load_state must cover every slot and every particle id of the engine's state.
    void on_state_loaded(const engine::Engine& e) override;

    int channels() const { return static_cast<int>(channels_.size()); }
    const model::ChargeChannel& channel(int c) const { return channels_[c]; }
    double charge(int channel, int slot) const { return q_[channel][slot]; }
    // Overrides the charge of a particle (e.g. a distribution of initial charges) [C].
    void set_charge(int channel, int slot, double q) { q_[channel][slot] = q; }
    // Sum over the particles in the charger [C].
    double charge_inside(int channel) const;
    // Charge of particle `id` when it left (NaN while inside) [C].
    double exit_charge(int channel, int id) const;
    long transfers() const { return transfers_; }
    // Largest |q E_near| / (m g) seen at the contact evaluations (first channel): whether the
    // electrostatic forces, which tribo does not apply, could matter.
    double max_force_to_weight() const { return max_force_to_weight_; }
    // The charges and tallies, for restart files (the channels are rebuilt from the case).
    void save_state(engine::StateWriter& w) const {
        w.pod(static_cast<std::uint64_t>(q_.size()));
        for (std::size_t c = 0; c < q_.size(); ++c) w.vec(q_[c]), w.vec(exit_[c]);
        w.pod(transfers_), w.pod(max_force_to_weight_), w.pod(force_calls_), w.vec(cached_force_);
    }
    void load_state(engine::StateReader& r) {
        std::uint64_t n = 0;
        r.pod(n);
        if (n != q_.size()) throw engine::StateError("restart state: the charge channels differ");
        for (std::size_t c = 0; c < q_.size(); ++c) r.vec(q_[c]), r.vec(exit_[c]);
        r.pod(transfers_), r.pod(max_force_to_weight_), r.pod(force_calls_), r.vec(cached_force_);
    }

private:
    std::vector<model::ChargeChannel> channels_;
    bool walls_charge_;
    const engine::Engine* engine_ = nullptr;
    std::vector<std::vector<double>> q_;     // [channel][slot]
    std::vector<std::vector<double>> exit_;  // [channel][particle id]
    long transfers_ = 0;
    NearFieldSettings near_;
    double max_force_to_weight_ = 0.0;
    // The sources of Eq. 22 at this step's centres (by slot), rebuilt at the first field of a step
    // and after any insertion, exit or loaded state; shared by the channels and the contacts.
    NearFieldSources sources_;
    long sources_step_ = -1;
    bool sources_stale_ = true;
    std::vector<Vec3> positions_;  // scratch: the centres by slot
    Vec3 field_at(int channel, int slot, int partner_slot);
    void refresh_sources();
    long force_interval_ = 0, force_calls_ = 0;
    std::vector<Vec3> cached_force_;  // [slot]
};

}  // namespace tribo::charging
