#pragma once
// The tube's contact surface nearest to many sphere centres, several at a time in SIMD lanes
// (numerics/simd_lanes.h), as WallSet::query gives it for the tube: inside the tube (its wall part) the
// cylinder, beyond its ends the rim circle. Every result is bit-identical to
// geometry::Tube::closest_point: the lanes run the same template (tube.h) with std::hypot's
// operations (numerics::hypot_common), and a lane outside hypot's common range (the axis,
// extreme magnitudes) is answered by Tube::closest_point itself.
#include "dem/engine/lane_path.h"
#include "dem/geometry/tube.h"

namespace tribo::engine {

struct TubeBatch {
    static constexpr int capacity = 64;  // a multiple of every lane width
    int n = 0;
    double x[capacity], y[capacity], z[capacity];     // sphere centres [m]
    // Results (WallQuery's fields): distance from the centre to the contact surface [m], its
    // nearest point [m], the unit normal from the surface towards the centre, the part code.
    double distance[capacity];
    double px[capacity], py[capacity], pz[capacity];
    double nx[capacity], ny[capacity], nz[capacity];
    int part[capacity];
};

// Answers the batch's n queries on the given SIMD path (a supported one: lane_path.h).
void query_tube_batch(const geometry::Tube& tube, TubeBatch& b, LanePath path);

}  // namespace tribo::engine
