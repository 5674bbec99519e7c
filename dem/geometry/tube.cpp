// Tube: closest point on an open finite cylinder.
#include "dem/geometry/tube.h"

#include <algorithm>
#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace tribo::geometry {

namespace {

constexpr double kTinyDistance = 1e-15;  // [m] below this p - q has no usable direction

[[noreturn]] void reject(const std::string& parameter, double value, const std::string& rule) {
    std::ostringstream message;
    message << "Tube: " << parameter << " must be " << rule << ", got " << value;
    throw std::invalid_argument(message.str());
}

}  // namespace

const char* to_string(TubePart part) {
    switch (part) {
        case TubePart::Wall: return "wall";
        case TubePart::BottomRim: return "bottom rim";
        case TubePart::TopRim: return "top rim";
    }
    return "unknown";
}

Tube::Tube(double radius, double z_bottom, double z_top)
    : radius_(radius), z_bottom_(z_bottom), z_top_(z_top) {
    if (!std::isfinite(radius) || !(radius > 0.0)) reject("radius", radius, "finite and > 0 [m]");
    if (!std::isfinite(z_bottom)) reject("z_bottom", z_bottom, "finite [m]");
    if (!std::isfinite(z_top) || !(z_top > z_bottom)) {
        std::ostringstream rule;
        rule << "finite and > z_bottom (" << z_bottom << ") [m]";
        reject("z_top", z_top, rule.str());
    }
}

// With rho = |(px, py)| and e = (px, py, 0) / rho the radial unit vector, the closest point is
// q = R e + clamp(pz, z_bottom, z_top) e_z and the distance sqrt((R - rho)^2 + (pz - q_z)^2).
TubeClosestPoint Tube::closest_point(const Eigen::Vector3d& p) const {
    const double rho = std::hypot(p.x(), p.y());
    const Eigen::Vector3d e = rho > 0.0 ? Eigen::Vector3d(p.x() / rho, p.y() / rho, 0.0)
                                        : Eigen::Vector3d::UnitX();
    const double z = std::clamp(p.z(), z_bottom_, z_top_);
    TubeClosestPoint out;
    out.point = Eigen::Vector3d(radius_ * e.x(), radius_ * e.y(), z);
    const Eigen::Vector3d diff = p - out.point;
    out.distance = diff.norm();
    out.normal = out.distance > kTinyDistance ? Eigen::Vector3d(diff / out.distance) : Eigen::Vector3d(-e);
    out.radial_gap = radius_ - rho;
    out.part = p.z() < z_bottom_ ? TubePart::BottomRim
             : p.z() > z_top_    ? TubePart::TopRim
                                 : TubePart::Wall;
    return out;
}

}  // namespace tribo::geometry
