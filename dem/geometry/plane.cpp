// Plane and Disc: closest points on flat walls.
#include "dem/geometry/plane.h"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace tribo::geometry {

namespace {

constexpr double kTinyDistance = 1e-15;  // [m] below this p - q has no usable direction

Eigen::Vector3d unit_normal(const char* owner, const Eigen::Vector3d& normal) {
    const double length = normal.norm();
    if (!normal.allFinite() || !(length > 0.0)) {
        std::ostringstream message;
        message << owner << ": normal must be finite and nonzero, got (" << normal.x() << ", "
                << normal.y() << ", " << normal.z() << ")";
        throw std::invalid_argument(message.str());
    }
    return normal / length;
}

void require_finite(const char* owner, const char* name, const Eigen::Vector3d& v) {
    if (!v.allFinite()) {
        std::ostringstream message;
        message << owner << ": " << name << " must be finite, got (" << v.x() << ", " << v.y()
                << ", " << v.z() << ")";
        throw std::invalid_argument(message.str());
    }
}

}  // namespace

Plane::Plane(const Eigen::Vector3d& origin, const Eigen::Vector3d& normal)
    : origin_(origin), normal_(unit_normal("Plane", normal)) {
    require_finite("Plane", "origin", origin);
}

// q = p - ((p - o) . n) n.
PlaneClosestPoint Plane::closest_point(const Eigen::Vector3d& p) const {
    PlaneClosestPoint out;
    out.signed_distance = signed_distance(p);
    out.point = p - out.signed_distance * normal_;
    return out;
}

const char* to_string(DiscPart part) {
    switch (part) {
        case DiscPart::Face: return "face";
        case DiscPart::Rim: return "rim";
    }
    return "unknown";
}

Disc::Disc(const Eigen::Vector3d& centre, const Eigen::Vector3d& normal, double radius)
    : centre_(centre), normal_(unit_normal("Disc", normal)), radius_(radius) {
    require_finite("Disc", "centre", centre);
    if (!std::isfinite(radius) || !(radius > 0.0)) {
        std::ostringstream message;
        message << "Disc: radius must be finite and > 0 [m], got " << radius;
        throw std::invalid_argument(message.str());
    }
}

// Project on the plane, r = (p - c) - h n with h = (p - c) . n; if |r| > radius the closest
// point is on the rim, c + radius r / |r|, else it is c + r.
DiscClosestPoint Disc::closest_point(const Eigen::Vector3d& p) const {
    DiscClosestPoint out;
    const Eigen::Vector3d rel = p - centre_;
    out.height = normal_.dot(rel);
    const Eigen::Vector3d in_plane = rel - out.height * normal_;
    const double r = in_plane.norm();
    if (r > radius_) {
        out.point = centre_ + (radius_ / r) * in_plane;
        out.part = DiscPart::Rim;
    } else {
        out.point = centre_ + in_plane;
        out.part = DiscPart::Face;
    }
    const Eigen::Vector3d diff = p - out.point;
    out.distance = diff.norm();
    out.normal = out.distance > kTinyDistance ? Eigen::Vector3d(diff / out.distance)
                                              : normal_;
    return out;
}

}  // namespace tribo::geometry
