#pragma once
// The charger's helicoid baffle: a flat strip of thickness t spanning the tube diameter and
// twisted about the tube axis z. Pure geometry, SI units (m, rad).
//
// Mid-surface (a bounded right helicoid, ruled by horizontal segments through the axis):
//   X(s, z) = (s cos phi(z), s sin phi(z), z),   s in [-R, R],  z in [0, H],
//   phi(z)  = phi0 + k z,   k = twist / H  [rad/m].
// Local frame at (s, z), orthonormal and right-handed (N x T = u):
//   u = X_s            = (cos phi, sin phi, 0)                      (along the strip)
//   T = X_z / |X_z|    = (s k v + e_z) / sqrt(1 + s^2 k^2)           (up the surface)
//   N = X_z x X_s / |.| = (v - s k e_z) / sqrt(1 + s^2 k^2)          (face normal)
//   with v = (-sin phi, cos phi, 0) and |X_z| = sqrt(1 + s^2 k^2).
// The solid baffle is { x : dist(x, mid-surface) <= t/2 }: its faces lie at +-t/2 along N, its
// top and bottom edges (z = H, z = 0) and side edges (|s| = R, helices) are rounded with radius t/2.
#include <Eigen/Core>
#include <limits>

namespace tribo::geometry {

struct HelicoidBaffleParams {
    double twist = 0.0;       // total twist angle over the height [rad]; must be set (nonzero)
    double radius = 9.5e-3;   // R: half-width of the strip = tube inner radius [m]
    double height = 45e-3;    // H: height of the strip, z in [0, H] [m]
    double thickness = 1e-3;  // t: thickness, 0 < t < R [m]
    double phi0 = 0.0;        // phi(0): angle of the strip at z = 0 [rad]
};

// Which part of the baffle's mid-surface is closest to a query point. A sphere touching the
// solid at `Face` touches one of the two flat faces; at an edge it touches the rounded edge.
enum class BafflePart {
    Face,        // interior, 0 < z < H and |s| < R
    TopEdge,     // z = H, |s| < R
    BottomEdge,  // z = 0, |s| < R
    SideEdge,    // |s| = R (the helical edges next to the tube wall), 0 < z < H
    Corner,      // |s| = R and z in {0, H}
};

const char* to_string(BafflePart part);

struct BaffleClosestPoint {
    double s = 0.0;                               // strip coordinate of the closest point [m]
    double z = 0.0;                               // height of the closest point [m]
    Eigen::Vector3d point = Eigen::Vector3d::Zero();  // X(s, z) [m]
    double distance = 0.0;                        // |p - X(s, z)| [m]
    Eigen::Vector3d normal = Eigen::Vector3d::UnitZ();  // unit, from X(s, z) towards p
    BafflePart part = BafflePart::Face;
};

class HelicoidBaffle {
public:
    // Throws std::invalid_argument naming the parameter when twist == 0 or is not finite,
    // radius <= 0, height <= 0, thickness <= 0 or >= radius, or phi0 is not finite.
    explicit HelicoidBaffle(const HelicoidBaffleParams& params);

    const HelicoidBaffleParams& params() const { return params_; }
    double twist() const { return params_.twist; }
    double radius() const { return params_.radius; }
    double height() const { return params_.height; }
    double thickness() const { return params_.thickness; }
    double twist_rate() const { return k_; }  // k = twist / H [rad/m]

    double angle(double z) const { return params_.phi0 + k_ * z; }  // phi(z)
    Eigen::Vector3d point(double s, double z) const;                 // X(s, z)
    Eigen::Vector3d strip_direction(double z) const;                 // u(z)
    Eigen::Vector3d rise_direction(double s, double z) const;        // T(s, z)
    Eigen::Vector3d face_normal(double s, double z) const;           // N(s, z)

    // Closest point of the bounded mid-surface to p (p finite, else std::invalid_argument).
    // The result is the exact global minimiser whenever the true distance is <= max_distance
    // (the default, infinity, makes every query exact). When the true distance exceeds
    // max_distance the result is still a point of the mid-surface with its exact distance,
    // and that distance is > max_distance. A sphere of radius r overlaps the baffle by
    // r + t/2 - distance. If p lies on the mid-surface (distance ~ 0) the normal is +N.
    // max_distance must be >= 0 (else std::invalid_argument).
    BaffleClosestPoint closest_point(
        const Eigen::Vector3d& p,
        double max_distance = std::numeric_limits<double>::infinity()) const;

private:
    HelicoidBaffleParams params_;
    double k_;  // twist / H
};

}  // namespace tribo::geometry
