#pragma once
// Reproducible sets of overlapping contacts for the lane kernels (pair_batch.h, wall_batch.h),
// shared by the bit-for-bit lane tests and `tribo bench kernels`: centres within 1 cm, overlaps
// from 1 nm to 40 um along random directions, velocities up to 0.1 m/s, spins up to 50 rad/s,
// accelerations up to 10 m/s^2 and 1e4 rad/s^2, and one contact in three each with a fresh
// history, a sticking spring (1 mN) and one beyond the Coulomb limit (1 N). Odd contacts have
// the second radius, so that a caller can use two pair parameter sets (or one, with equal radii).
#include "dem/contact/law.h"
#include "dem/engine/verlet.h"

#include <cstdint>
#include <vector>

namespace tribo::engine {

struct PairSamples {
    // Contact c is sphere 2c (i) on sphere 2c + 1 (j).
    std::vector<SphereMotion> motion;
    std::vector<double> radius;  // [m]
    std::vector<contact::ContactHistory> history;
};

struct WallSamples {
    // Contact c is sphere c on the wall point point[c] with outward unit normal normal[c].
    std::vector<SphereMotion> motion;
    std::vector<double> radius;  // [m]
    std::vector<contact::ContactHistory> history;
    std::vector<Vec3> point, normal;
};

// n contacts. Pair c: sphere i of radius r, sphere j of radius r (even c) or r_odd (odd c);
// wall contact c: a sphere of radius r (even c) or r_odd (odd c) [m].
PairSamples pair_samples(int n, double r, double r_odd, std::uint64_t seed);
WallSamples wall_samples(int n, double r, double r_odd, std::uint64_t seed);

}  // namespace tribo::engine
