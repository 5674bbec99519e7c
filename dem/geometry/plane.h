#pragma once
// Flat walls: an infinite plane and a flat disc (e.g. a closed tube end). SI units.
#include <Eigen/Core>

namespace tribo::geometry {

struct PlaneClosestPoint {
    Eigen::Vector3d point = Eigen::Vector3d::Zero();  // foot of the perpendicular from p [m]
    double signed_distance = 0.0;  // (p - origin) . n, > 0 on the side n points to [m]
};

// The plane through `origin` with unit normal n (the given normal is normalised).
class Plane {
public:
    // Throws std::invalid_argument unless origin is finite and normal finite and nonzero.
    Plane(const Eigen::Vector3d& origin, const Eigen::Vector3d& normal);

    const Eigen::Vector3d& origin() const { return origin_; }
    const Eigen::Vector3d& normal() const { return normal_; }

    double signed_distance(const Eigen::Vector3d& p) const { return normal_.dot(p - origin_); }
    PlaneClosestPoint closest_point(const Eigen::Vector3d& p) const;

private:
    Eigen::Vector3d origin_;
    Eigen::Vector3d normal_;
};

enum class DiscPart { Face, Rim };

const char* to_string(DiscPart part);

struct DiscClosestPoint {
    Eigen::Vector3d point = Eigen::Vector3d::Zero();   // closest point of the disc [m]
    double distance = 0.0;                              // |p - point| [m]
    Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // unit, from point towards p (+n on the disc)
    double height = 0.0;  // (p - centre) . n, signed height above the disc's plane [m]
    DiscPart part = DiscPart::Face;
};

// The flat disc |x - centre| <= radius in the plane through centre with unit normal n.
class Disc {
public:
    // Throws std::invalid_argument naming the parameter unless centre is finite, normal finite
    // and nonzero, radius finite and > 0.
    Disc(const Eigen::Vector3d& centre, const Eigen::Vector3d& normal, double radius);

    const Eigen::Vector3d& centre() const { return centre_; }
    const Eigen::Vector3d& normal() const { return normal_; }
    double radius() const { return radius_; }

    DiscClosestPoint closest_point(const Eigen::Vector3d& p) const;

private:
    Eigen::Vector3d centre_;
    Eigen::Vector3d normal_;
    double radius_;
};

}  // namespace tribo::geometry
