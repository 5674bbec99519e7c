// BaffleStack: the segments' parameters and the closest point over all of them.
#include "dem/geometry/baffle_stack.h"
#include "dem/geometry/parameter_error.h"

#include <algorithm>
#include <cmath>

namespace tribo::geometry {

BaffleStack::BaffleStack(const HelicoidBaffleParams& single) : segments_{HelicoidBaffle(single)}, offsets_{0.0} {}

BaffleStack::BaffleStack(const BaffleStackParams& p) {
    if (p.segments < 1) reject_parameter("BaffleStack", "segments", p.segments, "a whole number >= 1");
    if (!std::isfinite(p.segment_angle)) reject_parameter("BaffleStack", "segment_angle", p.segment_angle, "finite [rad]");
    if (!std::isfinite(p.gap) || p.gap < 0.0) reject_parameter("BaffleStack", "gap", p.gap, "finite and >= 0 [m]");
    HelicoidBaffleParams s = p.segment;
    for (int k = 0; k < p.segments; ++k) {
        segments_.emplace_back(s);
        // z_k = -k (H + g), written as run::build_charger writes the exit plane below the lowest.
        offsets_.push_back(k == 0 ? 0.0 : -k * (s.height + p.gap));
        // The next segment's top edge is this one's bottom edge turned by alpha (header).
        s.phi0 = s.phi0 + p.segment_angle - s.twist;
    }
}

StackClosestPoint BaffleStack::closest_point(const Eigen::Vector3d& p, double max_distance) const {
    StackClosestPoint best;
    if (size() == 1) {
        static_cast<BaffleClosestPoint&>(best) = segments_[0].closest_point(p, max_distance);
        return best;
    }
    // The segment whose z range holds p (or is nearest to it) first, then the others; a segment
    // whose z range is farther from p than the best distance so far cannot be nearer.
    const double H = segments_[0].height();
    const auto z_gap = [&](int k) { return std::max({offsets_[k] - p.z(), p.z() - offsets_[k] - H, 0.0}); };
    int first = 0;
    for (int k = 1; k < size(); ++k)
        if (z_gap(k) < z_gap(first)) first = k;
    bool found = false;
    double reach = max_distance;
    for (int i = -1; i < size(); ++i) {
        const int k = i < 0 ? first : i;
        if (i == first || (found && z_gap(k) > best.distance)) continue;
        const Eigen::Vector3d shift(0.0, 0.0, offsets_[k]);
        // Exact for this segment whenever it is nearer than the reach; otherwise its distance
        // exceeds the reach and it does not win over an exact answer.
        const BaffleClosestPoint c = segments_[k].closest_point(p - shift, reach);
        if (!found || c.distance < best.distance) {
            static_cast<BaffleClosestPoint&>(best) = c;
            best.point += shift;
            best.z += offsets_[k];
            best.segment = k;
            found = true;
            reach = std::min(reach, c.distance);
        }
    }
    return best;
}

}  // namespace tribo::geometry
