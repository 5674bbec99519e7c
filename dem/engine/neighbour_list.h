#pragma once
// Verlet neighbour list with a skin, built from a uniform cell grid: O(N) to build, and kept
// until some particle has moved by half the skin. Each pair entry carries the contact state of
// that pair, which survives rebuilds.
#include "dem/engine/particle_store.h"

#include <vector>

namespace tribo::engine {

struct PairEntry {
    int i, j;  // slots, i < j
    ContactState state;
};

class NeighbourList {
public:
    explicit NeighbourList(double skin) : skin_(skin) {}
    // Rebuilds from the active particles; contact states of pairs present before are kept.
    void build(ParticleStore& particles, double max_radius);
    // True when some particle moved more than skin/2 since the last build.
    bool needs_rebuild(const ParticleStore& particles) const;
    std::vector<PairEntry>& entries() { return entries_; }
    const std::vector<PairEntry>& entries() const { return entries_; }
    long builds() const { return builds_; }
    double skin() const { return skin_; }

private:
    double skin_;
    std::vector<PairEntry> entries_, previous_;
    std::vector<int> cell_start_, cell_particles_, particle_cell_;
    long builds_ = 0;
};

}  // namespace tribo::engine
