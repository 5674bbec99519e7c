#include "dem/charging/near_field.h"

#include "dem/charging/calibration.h"

#include <cmath>
#include <numbers>

namespace tribo::charging {

Vec3 point_charge_field(const Vec3& x, const Vec3& s, double q) {
    const Vec3 d = x - s;
    const double r2 = d.squaredNorm();
    if (r2 == 0.0) return Vec3::Zero();
    return q / (4.0 * std::numbers::pi * epsilon0) * d / (r2 * std::sqrt(r2));
}

namespace {
double side(const geometry::HelicoidBaffle& b, const Vec3& p) {
    const double phi = b.angle(p.z());
    return p.x() * std::sin(phi) - p.y() * std::cos(phi);
}
}  // namespace

bool segment_crosses_baffle(const geometry::HelicoidBaffle& b, const Vec3& a, const Vec3& c) {
    const double H = b.height();
    double t0 = 0.0, t1 = 1.0;
    const double dz = c.z() - a.z();
    // Clip the segment to the baffle's height.
    if (dz != 0.0) {
        double ta = (0.0 - a.z()) / dz, tb = (H - a.z()) / dz;
        if (ta > tb) std::swap(ta, tb);
        t0 = std::max(t0, ta);
        t1 = std::min(t1, tb);
        if (t0 > t1) return false;
    } else if (a.z() < 0.0 || a.z() > H) {
        return false;
    }
    // The strip turns by k dz along the segment, and the azimuth of the segment changes too:
    // sample so that both change by under 0.05 rad per sample.
    const Vec3 pa = a + t0 * (c - a), pb = a + t1 * (c - a);
    const double turn = std::abs(b.twist_rate() * (pb.z() - pa.z()));
    const double rho = std::max({std::hypot(pa.x(), pa.y()), std::hypot(pb.x(), pb.y()), 1e-4});
    const double sweep = (pb - pa).norm() / rho;
    const int n = 2 + static_cast<int>(std::ceil((turn + sweep) / 0.05));
    double prev = side(b, pa);
    for (int k = 1; k <= n; ++k) {
        const double g = side(b, pa + (static_cast<double>(k) / n) * (pb - pa));
        if ((g > 0.0) != (prev > 0.0)) return true;
        prev = g;
    }
    return false;
}

Vec3 baffle_image(const geometry::HelicoidBaffle& b, const Vec3& s) {
    const geometry::BaffleClosestPoint c = b.closest_point(s);
    const Vec3 surface = c.point + 0.5 * b.thickness() * c.normal;  // the face the charge looks at
    const double d = (s - surface).dot(c.normal);
    return s - 2.0 * d * c.normal;
}

Vec3 tube_image(const geometry::Tube& tube, const Vec3& s) {
    const double rho = std::hypot(s.x(), s.y());
    if (rho == 0.0) return s + Vec3(2.0 * tube.radius(), 0.0, 0.0);
    const Vec3 radial(s.x() / rho, s.y() / rho, 0.0);
    return s + 2.0 * (tube.radius() - rho) * radial;
}

Vec3 near_field(const Vec3& x, const std::vector<Vec3>& pos, const std::vector<double>& q, int skip_self,
                int skip_partner, const geometry::HelicoidBaffle* baffle, const NearFieldSettings& s,
                const geometry::Tube* tube) {
    Vec3 e = Vec3::Zero();
    if (!s.enabled) return e;
    const double cut2 = s.cutoff_m * s.cutoff_m;
    for (std::size_t k = 0; k < pos.size(); ++k) {
        if (static_cast<int>(k) == skip_self || q[k] == 0.0) continue;
        if ((pos[k] - x).squaredNorm() > cut2) continue;
        if (static_cast<int>(k) != skip_partner) {
            if (!(baffle && s.baffle_screening && segment_crosses_baffle(*baffle, x, pos[k])))
                e += point_charge_field(x, pos[k], q[k]);  // Eq. 22
        }
        if (baffle && s.baffle_images) e += point_charge_field(x, baffle_image(*baffle, pos[k]), -q[k]);
        if (tube && s.tube_images) e += point_charge_field(x, tube_image(*tube, pos[k]), -q[k]);
    }
    return e;
}

}  // namespace tribo::charging
