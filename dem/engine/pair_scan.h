#pragma once
// The scan over the neighbour list for pairs to book this step: a pair whose spheres overlap,
// or one that has a contact state (touching until now), takes the next booking entry, in pair
// order. An entry is the pair's index k if the spheres overlap, else -1 - k (a contact that
// ends). Pure: reads the pairs and the centres, writes the entries.
#include "dem/engine/neighbour_list.h"

#include <cstddef>

namespace tribo::engine {

// Centre and radius of a slot, 32 bytes (one AVX2 row), copied once per step for the scan.
struct alignas(32) SphereCentre {
    Vec3 position;  // [m]
    double radius;  // [m]
};

// Scans pairs k, k+1, ... until n_pairs or until `capacity` entries are taken (booked[0..nb)
// on return, nb <= capacity); returns the index of the first pair not scanned. `lanes` 4 uses
// AVX2 (four pairs at a time), anything else the scalar loop; both give the same entries.
std::size_t scan_pairs(const PairIndex* pairs, std::size_t k, std::size_t n_pairs, const SphereCentre* centre,
                       int* booked, int capacity, int& nb, int lanes);

}  // namespace tribo::engine
