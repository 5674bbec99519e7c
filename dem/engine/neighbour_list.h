#pragma once
// Verlet neighbour list with a skin, built from a uniform cell grid: O(N) to build, and kept
// until some particle has moved by half the skin. A pair that overlaps has a contact state in a
// compact pool (most pairs of a dense bed are near but not touching, and the scan over all pairs
// then reads only the small pair entries); states survive rebuilds.
#include "dem/engine/particle_store.h"
#include "dem/engine/state_io.h"

#include <vector>

namespace tribo::engine {

struct PairIndex {
    int i, j;        // slots, i < j
    int state = -1;  // index of its contact state in states(), or -1 while the pair has none
};

class NeighbourList {
public:
    explicit NeighbourList(double skin) : skin_(skin) {}
    // Rebuilds from the active particles; contact states of pairs present before are kept.
    void build(ParticleStore& particles, double max_radius);
    // The list must be rebuilt once some particle has moved more than skin/2 since the last
    // build (its squared distance from ParticleStore::position_at_build exceeds this).
    double rebuild_distance_sq() const { return 0.25 * skin_ * skin_; }
    // Pair k: its slots and the index of its contact state, if any.
    const std::vector<PairIndex>& pairs() const { return pairs_; }
    // The pool of contact states (indexed by PairIndex::state; freed entries are reused). It
    // never reallocates between builds, so pointers into it stay valid until the next build().
    std::vector<ContactState>& states() { return states_; }
    const std::vector<ContactState>& states() const { return states_; }
    // Gives pair k (which has none) a fresh contact state; returns it.
    ContactState& open_state(std::size_t k) {
        int s;
        if (!free_states_.empty()) {
            s = free_states_.back();
            free_states_.pop_back();
            states_[s] = ContactState{};
        } else {
            s = static_cast<int>(states_.size());
            states_.emplace_back();
        }
        pairs_[k].state = s;
        return states_[s];
    }
    // Returns pair k's contact state to the pool.
    void close_state(std::size_t k) {
        free_states_.push_back(pairs_[k].state);
        pairs_[k].state = -1;
    }
    long builds() const { return builds_; }
    double skin() const { return skin_; }
    // The list as it stands (pairs in their order, contact states, free entries), for restarts:
    // Archive is a StateWriter (Self const) or a StateReader.
    // Throws std::runtime_error unless the list read is consistent over `slots` slots: pairs
    // i < j of slots, state indices in the pools, each state held by one pair or free.
    void check_state(int slots) const;
    // After loading: room for a state per pair, so that open_state() never reallocates (build() does the same).
    void reserve_states() { states_.reserve(pairs_.size()); }
    template <class Archive, class Self>
    static void state_fields(Archive& a, Self& n) {
        a.vec(n.pairs_), a.vec(n.previous_pairs_), a.vec(n.states_), a.vec(n.previous_states_), a.vec(n.free_states_);
        a.vec(n.cell_start_), a.vec(n.cell_particles_), a.vec(n.particle_cell_), a.pod(n.builds_);
    }

private:
    double skin_;
    std::vector<PairIndex> pairs_, previous_pairs_;
    std::vector<ContactState> states_, previous_states_;
    std::vector<int> free_states_;
    std::vector<int> cell_start_, cell_particles_, particle_cell_;
    long builds_ = 0;
};

}  // namespace tribo::engine
