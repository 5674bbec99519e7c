#pragma once
// Verlet neighbour list with a skin, built from a uniform cell grid: O(N) to build, and kept
// until some particle has moved by half the skin. Each pair entry carries the contact state of
// that pair, which survives rebuilds.
#include "dem/engine/particle_store.h"

#include <vector>

namespace tribo::engine {

struct PairIndex {
    int i, j;  // slots, i < j
};

class NeighbourList {
public:
    explicit NeighbourList(double skin) : skin_(skin) {}
    // Rebuilds from the active particles; contact states of pairs present before are kept.
    void build(ParticleStore& particles, double max_radius);
    // True when some particle moved more than skin/2 since the last build.
    bool needs_rebuild(const ParticleStore& particles) const;
    // Pair k: its slots, and its contact state (kept apart so the scan over all pairs stays small).
    const std::vector<PairIndex>& pairs() const { return pairs_; }
    std::vector<ContactState>& states() { return states_; }
    const std::vector<ContactState>& states() const { return states_; }
    long builds() const { return builds_; }
    double skin() const { return skin_; }

private:
    double skin_;
    std::vector<PairIndex> pairs_, previous_pairs_;
    std::vector<ContactState> states_, previous_states_;
    std::vector<int> cell_start_, cell_particles_, particle_cell_;
    long builds_ = 0;
};

}  // namespace tribo::engine
