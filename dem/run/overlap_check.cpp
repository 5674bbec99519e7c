#include "dem/run/overlap_check.h"

#include "dem/contact/hertz_normal.h"

#include <algorithm>

namespace tribo::run {

OverlapCheck::OverlapCheck(const std::vector<model::Species>& species, const std::vector<contact::PairParameters>& pair_table,
                           const std::vector<contact::PairParameters>& wall_table, double gravity_m_s2)
    : pair_table_(pair_table), wall_table_(wall_table), gravity_(gravity_m_s2) {
    for (const model::Species& s : species) inv_mass_.push_back(1.0 / s.mass_kg);
}

void OverlapCheck::on_contact_end(const engine::ContactEventRecord& r) {
    if (!r.isolated) {
        ++shared_;
        return;
    }
    const bool pair = !r.wall;
    const contact::PairParameters& p =
        pair ? pair_table_[r.species_i * inv_mass_.size() + r.species_j]
             : engine_ ? engine_->wall_parameters(r.species_i, r.wall_index, r.wall_part) : wall_table_[r.species_i];
    // The load of one particle weight: of the heavier body for a pair.
    const double load = gravity_ / (pair ? std::min(inv_mass_[r.species_i], inv_mass_[r.species_j]) : inv_mass_[r.species_i]);
    const double bound = contact::hertz_max_overlap_with_load(p.m_eff, p.Y_eff, p.r_eff, r.relative_speed_m_s, load);
    worst_ratio_ = std::max(worst_ratio_, r.overlap_max_m / bound);
    ++isolated_;
}

}  // namespace tribo::run
