#pragma once
// Several helicoid baffles in series along the tube axis (the multi-segment chargers of Trigwell
// et al. and Quinn et al.): segment 0 is the charger's baffle, z in [0, H]; segment k sits below
// segment k - 1, its mid-surface over z in [z_k, z_k + H] with z_k = -k (H + g) (g: the axial gap),
// and its top edge turned by the segment angle alpha about the axis from the bottom edge of the
// one above: phi_k(z_k + H) = phi_{k-1}(z_{k-1}), so phi0_k = phi0_{k-1} + alpha - twist. With
// alpha = 0 and g = 0 the stack is one helicoid of N times the twist over N H. Every segment has
// the same twist, radius and thickness. SI units (m, rad).
#include "dem/geometry/helicoid_baffle.h"

#include <vector>

namespace tribo::geometry {

struct BaffleStackParams {
    HelicoidBaffleParams segment;  // segment 0 (phi0 as given); the others follow from it
    int segments = 1;              // N >= 1
    double segment_angle = 0.0;    // alpha [rad], finite
    double gap = 0.0;              // g >= 0 [m]
};

// A closest point of the stack: the point and normal in the charger's frame (z of the stack),
// s and part as on the segment, `segment` the index of the segment it lies on.
struct StackClosestPoint : BaffleClosestPoint {
    int segment = 0;
};

class BaffleStack {
public:
    // One segment: the same object as the HelicoidBaffle of these parameters.
    explicit BaffleStack(const HelicoidBaffleParams& single);
    // Throws std::invalid_argument naming the parameter when segments < 1, segment_angle is not
    // finite or gap is negative or not finite (and as HelicoidBaffle for the segment).
    explicit BaffleStack(const BaffleStackParams& params);

    int size() const { return static_cast<int>(segments_.size()); }
    const HelicoidBaffle& segment(int k) const { return segments_[k]; }
    // z of segment k's bottom edge in the charger's frame (0 for segment 0) [m].
    double z_offset(int k) const { return offsets_[k]; }
    double thickness() const { return segments_[0].thickness(); }
    double radius() const { return segments_[0].radius(); }
    double z_bottom() const { return offsets_.back(); }                   // lowest mid-surface z [m]
    double z_top() const { return segments_[0].height(); }                // highest mid-surface z [m]

    // The nearest segment's closest point, with the contract of HelicoidBaffle::closest_point:
    // exact whenever the true distance to the stack is <= max_distance. One segment: exactly
    // that segment's answer.
    StackClosestPoint closest_point(const Eigen::Vector3d& p,
                                    double max_distance = std::numeric_limits<double>::infinity()) const;

private:
    std::vector<HelicoidBaffle> segments_;
    std::vector<double> offsets_;
};

}  // namespace tribo::geometry
