// Tube: closest point on an open finite cylinder.
#include "dem/geometry/tube.h"

#include "dem/geometry/parameter_error.h"

#include <cmath>
#include <sstream>
#include <stdexcept>
#include <string>

namespace tribo::geometry {

namespace {

[[noreturn]] void reject(const std::string& parameter, double value, const std::string& rule) {
    reject_parameter("Tube", parameter, value, rule);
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

TubeClosestPoint Tube::closest_point(const Eigen::Vector3d& p) const {
    const TubeClosestPointLanes<double> c = closest_point(numerics::to_v3(p), std::hypot(p.x(), p.y()));
    return {c.point, c.distance, c.normal, c.radial_gap, c.surface_distance,
            c.below ? TubePart::BottomRim : c.above ? TubePart::TopRim : TubePart::Wall};
}

}  // namespace tribo::geometry
