#include "dem/engine/neighbour_list.h"

#include <algorithm>
#include <cmath>
#include <stdexcept>

namespace tribo::engine {

void NeighbourList::build(ParticleStore& p, double max_radius) {
    ++builds_;
    std::swap(previous_pairs_, pairs_);
    std::swap(previous_states_, states_);
    pairs_.clear();
    const std::vector<int>& act = p.active_slots;
    for (int s : act) p.position_at_build[s] = p.motion[s].position;
    if (act.size() >= 2) {
        // Uniform grid: cells at least one interaction range wide, so neighbours are in the 27
        // surrounding cells; at most 128 cells per axis (a far-flung particle widens the cells).
        Vec3 lo = p.motion[act[0]].position, hi = lo;
        for (int s : act) {
            lo = lo.cwiseMin(p.motion[s].position);
            hi = hi.cwiseMax(p.motion[s].position);
        }
        const double range = 2.0 * max_radius + skin_;
        double h = range;
        const Vec3 extent = hi - lo;
        for (int d = 0; d < 3; ++d) h = std::max(h, extent[d] / 128.0);
        int n[3];
        for (int d = 0; d < 3; ++d) n[d] = std::max(1, static_cast<int>(std::floor(extent[d] / h)) + 1);
        const int cells = n[0] * n[1] * n[2];
        auto cell_of = [&](const Vec3& x, int c[3]) {
            for (int d = 0; d < 3; ++d) c[d] = std::min(n[d] - 1, static_cast<int>((x[d] - lo[d]) / h));
        };
        cell_start_.assign(cells + 1, 0);
        particle_cell_.assign(act.size(), 0);
        for (std::size_t k = 0; k < act.size(); ++k) {
            int c[3];
            cell_of(p.motion[act[k]].position, c);
            particle_cell_[k] = (c[2] * n[1] + c[1]) * n[0] + c[0];
            ++cell_start_[particle_cell_[k] + 1];
        }
        for (int c = 0; c < cells; ++c) cell_start_[c + 1] += cell_start_[c];
        cell_particles_.assign(act.size(), 0);
        std::vector<int> fill(cell_start_.begin(), cell_start_.end() - 1);
        for (std::size_t k = 0; k < act.size(); ++k) cell_particles_[fill[particle_cell_[k]]++] = act[k];

        for (std::size_t k = 0; k < act.size(); ++k) {
            const int i = act[k];
            const Vec3& xi = p.motion[i].position;
            int c[3];
            cell_of(xi, c);
            const std::size_t first = pairs_.size();
            for (int dz = -1; dz <= 1; ++dz) {
                const int cz = c[2] + dz;
                if (cz < 0 || cz >= n[2]) continue;
                for (int dy = -1; dy <= 1; ++dy) {
                    const int cy = c[1] + dy;
                    if (cy < 0 || cy >= n[1]) continue;
                    for (int dx = -1; dx <= 1; ++dx) {
                        const int cx = c[0] + dx;
                        if (cx < 0 || cx >= n[0]) continue;
                        const int cell = (cz * n[1] + cy) * n[0] + cx;
                        for (int m = cell_start_[cell]; m < cell_start_[cell + 1]; ++m) {
                            const int j = cell_particles_[m];
                            if (j <= i) continue;
                            const double reach = p.radius[i] + p.radius[j] + skin_;
                            if ((p.motion[j].position - xi).squaredNorm() < reach * reach)
                                pairs_.push_back(PairIndex{i, j, -1});
                        }
                    }
                }
            }
            std::sort(pairs_.begin() + first, pairs_.end(), [](const PairIndex& a, const PairIndex& b) { return a.j < b.j; });
        }
    }
    // Carry the contact states over (both lists are sorted by (i, j)); only touching pairs keep
    // one, stored anew in pair order. At most one state per pair: reserved so that open_state()
    // never reallocates.
    states_.clear();
    states_.reserve(pairs_.size());
    free_states_.clear();
    std::size_t o = 0;
    for (std::size_t k = 0; k < pairs_.size(); ++k) {
        PairIndex& e = pairs_[k];
        const auto& prev = previous_pairs_;
        while (o < prev.size() && (prev[o].i < e.i || (prev[o].i == e.i && prev[o].j < e.j))) ++o;
        if (o < prev.size() && prev[o].i == e.i && prev[o].j == e.j && prev[o].state >= 0 &&
            previous_states_[prev[o].state].touching) {
            e.state = static_cast<int>(states_.size());
            states_.push_back(previous_states_[prev[o].state]);
        }
    }
}

void NeighbourList::check_state(int slots) const {
    const auto fail = [] { throw StateError("restart state: the neighbour list does not fit the particles"); };
    const auto pairs_ok = [&](const std::vector<PairIndex>& pairs, const std::vector<ContactState>& states, bool each_once) {
        std::vector<char> held(states.size(), 0);
        for (const PairIndex& e : pairs) {
            if (e.i < 0 || e.i >= e.j || e.j >= slots || e.state < -1 || e.state >= static_cast<int>(states.size())) fail();
            if (e.state >= 0 && each_once && held[e.state]++) fail();
        }
        for (const ContactState& st : states)
            if (!valid_bool(st.touching) || !valid_bool(st.isolated)) fail();
        return held;
    };
    std::vector<char> held = pairs_ok(pairs_, states_, true);
    pairs_ok(previous_pairs_, previous_states_, false);
    // At most one state per pair (build() reserves that many; open_state() never reallocates).
    if (states_.size() > pairs_.size()) fail();
    for (const int s : free_states_) {
        if (s < 0 || s >= static_cast<int>(states_.size()) || held[s]) fail();
        held[s] = 1;
    }
    if (skin_ <= 0.0 || builds_ < 0) fail();
}

}  // namespace tribo::engine
