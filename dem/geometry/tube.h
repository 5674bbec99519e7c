#pragma once
// Inner wall of the charger tube: the cylinder x^2 + y^2 = R^2 between z_bottom and z_top,
// open at both ends (the rims are circles). Pure geometry, SI units. The closest point is
// written once, over T (numerics/simd_lanes.h: one point, or one point per SIMD lane for the
// engine's batched queries, engine/tube_batch.h), so that both give the same bits.
#include "numerics/simd_lanes.h"

#include <Eigen/Core>

namespace tribo::geometry {

enum class TubePart {
    Wall,       // z_bottom < z < z_top
    BottomRim,  // the circle at z_bottom (p below the tube)
    TopRim,     // the circle at z_top (p above the tube)
};

const char* to_string(TubePart part);

struct TubeClosestPoint {
    Eigen::Vector3d point = Eigen::Vector3d::Zero();  // closest point of the wall [m]
    double distance = 0.0;                             // |p - point| [m]
    Eigen::Vector3d normal = Eigen::Vector3d::UnitX(); // unit, from point towards p (inward for p inside)
    double radial_gap = 0.0;  // R - rho, > 0 inside the cylinder: a sphere of radius r inside
                              // overlaps the wall by r - radial_gap [m]
    // Distance from p to the contact surface: inside the tube (its wall part) the cylinder,
    // radial_gap; beyond its ends the rim circle, distance [m].
    double surface_distance = 0.0;
    TubePart part = TubePart::Wall;
};

// TubeClosestPoint over T (one point per lane); the part as the masks below and above.
template <class T> struct TubeClosestPointLanes {
    numerics::V3<T> point;
    T distance;
    numerics::V3<T> normal;
    T radial_gap, surface_distance;
    numerics::MaskOf<T> below, above;  // p below z_bottom (BottomRim), above z_top (TopRim)
};

class Tube {
public:
    // Throws std::invalid_argument naming the parameter unless radius > 0 and
    // z_bottom < z_top, all finite.
    Tube(double radius, double z_bottom, double z_top);

    double radius() const { return radius_; }
    double z_bottom() const { return z_bottom_; }
    double z_top() const { return z_top_; }

    // Closest wall point to p (finite). For p on the axis every azimuth is closest; +x is used.
    // On the wall (distance ~ 0) the normal is the inward radial direction.
    TubeClosestPoint closest_point(const Eigen::Vector3d& p) const;
    // The same over T, given rho = hypot(p_x, p_y) (std::hypot for one point; in lanes,
    // numerics::hypot_common, equal to it bit for bit in its range).
    template <class T>
    TubeClosestPointLanes<T> closest_point(const numerics::V3<T>& p, const T& rho) const;

private:
    double radius_;
    double z_bottom_;
    double z_top_;
};

// With rho = |(px, py)| and e = (px, py, 0) / rho the radial unit vector, the closest point is
// q = R e + clamp(pz, z_bottom, z_top) e_z and the distance sqrt((R - rho)^2 + (pz - q_z)^2).
template <class T>
TubeClosestPointLanes<T> Tube::closest_point(const numerics::V3<T>& p, const T& rho) const {
    using numerics::V3;
    using numerics::where;
    constexpr double kTinyDistance = 1e-15;  // [m] below this p - q has no usable direction
    const V3<T> unit_x{numerics::broadcast<T>(1.0), T{}, T{}};
    const V3<T> e = where(0.0 < rho, V3<T>{p.x / rho, p.y / rho, T{}}, unit_x);
    TubeClosestPointLanes<T> out;
    out.below = p.z < z_bottom_;
    out.above = z_top_ < p.z;
    const T z = where(out.below, numerics::broadcast<T>(z_bottom_), where(out.above, numerics::broadcast<T>(z_top_), p.z));
    out.point = V3<T>{radius_ * e.x, radius_ * e.y, z};
    const V3<T> diff = p - out.point;
    out.distance = numerics::sqrt(squared_norm(diff));
    out.normal = where(kTinyDistance < out.distance, diff / out.distance, -e);
    out.radial_gap = radius_ - rho;
    out.surface_distance = where(out.below || out.above, out.distance, out.radial_gap);
    return out;
}

}  // namespace tribo::geometry
