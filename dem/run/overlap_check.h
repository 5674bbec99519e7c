#pragma once
// The overlap check of a run, a diagnostic that watches the engine and never acts on it: every
// isolated contact (neither body touched anything else during the event) is compared with its
// energy bound, the largest Hertz overlap that the relative kinetic energy at first touch plus the
// work of one particle weight along the normal could store elastically (no damping). A ratio
// above 1 means the time step or the contact law lost energy conservation somewhere.
#include "dem/contact/pair_parameters.h"
#include "dem/engine/contact_event.h"
#include "dem/engine/engine.h"
#include "dem/engine/state_io.h"
#include "model/species.h"

#include <vector>

namespace tribo::run {

class OverlapCheck : public engine::EngineObserver {
public:
    // The engine's species and pair tables ([si * n + sj], and [si] on the wall); gravity [m/s^2].
    OverlapCheck(const std::vector<model::Species>& species, const std::vector<contact::PairParameters>& pair_table,
                 const std::vector<contact::PairParameters>& wall_table, double gravity_m_s2);

    void attach(const engine::Engine& e) override { engine_ = &e; }
    void on_contact_end(const engine::ContactEventRecord& r) override;

    double worst_ratio() const { return worst_ratio_; }  // largest overlap / bound over isolated contacts
    long isolated_contacts() const { return isolated_; }
    long shared_contacts() const { return shared_; }

    // For restart files.
    template <class Archive, class Self> static void state_fields(Archive& a, Self& c) {
        a.pod(c.worst_ratio_), a.pod(c.isolated_), a.pod(c.shared_);
    }

private:
    std::vector<double> inv_mass_;  // per species, as the engine computes it
    std::vector<contact::PairParameters> pair_table_, wall_table_;
    double gravity_;
    const engine::Engine* engine_ = nullptr;  // for the wall parameters of a contact's part
    double worst_ratio_ = 0.0;
    long isolated_ = 0, shared_ = 0;
};

}  // namespace tribo::run
