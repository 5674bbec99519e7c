// HelicoidBaffle: input validation and evaluation of the mid-surface and its frame.
// The closest-point query lives in helicoid_closest_point.cpp.
#include "dem/geometry/helicoid_baffle.h"
#include "dem/geometry/parameter_error.h"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace tribo::geometry {

namespace {

[[noreturn]] void reject(const std::string& parameter, double value, const std::string& rule) {
    reject_parameter("HelicoidBaffle", parameter, value, rule);
}

}  // namespace

HelicoidBaffle::HelicoidBaffle(const HelicoidBaffleParams& params) : params_(params), k_(0.0) {
    if (!std::isfinite(params.twist) || params.twist == 0.0)
        reject("twist", params.twist, "a finite nonzero angle [rad]");
    if (!std::isfinite(params.radius) || !(params.radius > 0.0))
        reject("radius", params.radius, "finite and > 0 [m]");
    if (!std::isfinite(params.height) || !(params.height > 0.0))
        reject("height", params.height, "finite and > 0 [m]");
    if (!(params.thickness > 0.0) || !(params.thickness < params.radius)) {
        std::ostringstream rule;
        rule << "> 0 and < radius (" << params.radius << ") [m]";
        reject("thickness", params.thickness, rule.str());
    }
    if (!std::isfinite(params.phi0)) reject("phi0", params.phi0, "finite [rad]");
    k_ = params.twist / params.height;  // k = twist / H
}

const char* to_string(BafflePart part) {
    switch (part) {
        case BafflePart::Face: return "face";
        case BafflePart::TopEdge: return "top edge";
        case BafflePart::BottomEdge: return "bottom edge";
        case BafflePart::SideEdge: return "side edge";
        case BafflePart::Corner: return "corner";
    }
    return "unknown";
}

// X(s, z) = (s cos phi, s sin phi, z).
Eigen::Vector3d HelicoidBaffle::point(double s, double z) const {
    const double phi = angle(z);
    return {s * std::cos(phi), s * std::sin(phi), z};
}

// u = X_s = (cos phi, sin phi, 0).
Eigen::Vector3d HelicoidBaffle::strip_direction(double z) const {
    const double phi = angle(z);
    return {std::cos(phi), std::sin(phi), 0.0};
}

// T = X_z / |X_z|, X_z = (-s k sin phi, s k cos phi, 1), |X_z| = sqrt(1 + s^2 k^2).
Eigen::Vector3d HelicoidBaffle::rise_direction(double s, double z) const {
    const double phi = angle(z);
    const double sk = s * k_;
    return Eigen::Vector3d(-sk * std::sin(phi), sk * std::cos(phi), 1.0) / std::sqrt(1.0 + sk * sk);
}

// N = X_z x X_s / |X_z| = (-sin phi, cos phi, -s k) / sqrt(1 + s^2 k^2).
Eigen::Vector3d HelicoidBaffle::face_normal(double s, double z) const {
    const double phi = angle(z);
    const double sk = s * k_;
    return Eigen::Vector3d(-std::sin(phi), std::cos(phi), -sk) / std::sqrt(1.0 + sk * sk);
}

}  // namespace tribo::geometry
