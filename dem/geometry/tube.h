#pragma once
// Inner wall of the charger tube: the cylinder x^2 + y^2 = R^2 between z_bottom and z_top,
// open at both ends (the rims are circles). Pure geometry, SI units.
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
    TubePart part = TubePart::Wall;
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

private:
    double radius_;
    double z_bottom_;
    double z_top_;
};

}  // namespace tribo::geometry
