#include "dem/charging/near_field.h"

#include "dem/charging/calibration.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace tribo::charging {

Separation separation(const Vec3& x, const Vec3& s) {
    Separation out;
    out.d = x - s;
    const double r2 = out.d.squaredNorm();
    out.coincident = r2 == 0.0;
    out.r3 = r2 * std::sqrt(r2);
    return out;
}

Vec3 point_charge_field(const Separation& sep, double q) {
    if (sep.coincident) return Vec3::Zero();
    return q / (4.0 * std::numbers::pi * epsilon0) * sep.d / sep.r3;  // Eq. 22
}

Vec3 point_charge_field(const Vec3& x, const Vec3& s, double q) { return point_charge_field(separation(x, s), q); }

namespace {

double side(const geometry::HelicoidBaffle& b, const Vec3& p) {
    const double phi = b.angle(p.z());
    return p.x() * std::sin(phi) - p.y() * std::cos(phi);
}

// The part pa-pb of a segment within 0 <= z <= H and its number of sample intervals n.
struct SampledSegment {
    bool empty = true;
    Vec3 pa, pb;
    double rho_a = 0.0, rho_b = 0.0;  // distances of pa and pb from the axis
    int n = 0;
};

SampledSegment sampled_segment(const geometry::HelicoidBaffle& b, const Vec3& a, const Vec3& c) {
    const double H = b.height();
    double t0 = 0.0, t1 = 1.0;
    const double dz = c.z() - a.z();
    // Clip the segment to the baffle's height.
    if (dz != 0.0) {
        double ta = (0.0 - a.z()) / dz, tb = (H - a.z()) / dz;
        if (ta > tb) std::swap(ta, tb);
        t0 = std::max(t0, ta);
        t1 = std::min(t1, tb);
        if (t0 > t1) return {};
    } else if (a.z() < 0.0 || a.z() > H) {
        return {};
    }
    // The strip turns by k dz along the segment, and the azimuth of the segment changes too:
    // sample so that both change by under 0.05 rad per sample.
    SampledSegment s;
    s.empty = false;
    s.pa = a + t0 * (c - a);
    s.pb = a + t1 * (c - a);
    const double turn = std::abs(b.twist_rate() * (s.pb.z() - s.pa.z()));
    s.rho_a = std::hypot(s.pa.x(), s.pa.y());
    s.rho_b = std::hypot(s.pb.x(), s.pb.y());
    const double rho = std::max({s.rho_a, s.rho_b, 1e-4});
    const double sweep = (s.pb - s.pa).norm() / rho;
    s.n = 2 + static_cast<int>(std::ceil((turn + sweep) / 0.05));
    return s;
}

// g at sample k of n.
double side_at(const geometry::HelicoidBaffle& b, const SampledSegment& s, int k) {
    return side(b, s.pa + (static_cast<double>(k) / s.n) * (s.pb - s.pa));
}

}  // namespace

bool segment_crosses_baffle_sampled(const geometry::HelicoidBaffle& b, const Vec3& a, const Vec3& c) {
    const SampledSegment s = sampled_segment(b, a, c);
    if (s.empty) return false;
    double prev = side_at(b, s, 0);
    for (int k = 1; k <= s.n; ++k) {
        const double g = side_at(b, s, k);
        if ((g > 0.0) != (prev > 0.0)) return true;
        prev = g;
    }
    return false;
}

bool segment_crosses_baffle(const geometry::HelicoidBaffle& b, const Vec3& a, const Vec3& c) {
    const SampledSegment s = sampled_segment(b, a, c);
    if (s.empty) return false;
    // The samples change sign between two neighbours iff one of them differs in sign from the
    // first. Along p(t) = pa + t D, phi(t) = phi(pa_z) + k D_z t:
    //   dg/dt = D_x sin phi - D_y cos phi + k D_z (p_x cos phi + p_y sin phi),
    //   |dg/dt| <= L = |D_xy| + |k D_z| max(rho_a, rho_b)     (rho is convex along the segment).
    // So if |g(t_j)| > |g(t_i)| - L |t_j - t_i| exceeds the rounding error eps of an evaluated
    // sample, g(t_j) has the sign of g(t_i) and need not be evaluated. eps is taken a million
    // times the worst rounding of side() (a few ulp of the coordinates, of phi times rho, and of
    // the sample point times |grad g| <= 1 + |k| rho).
    const Vec3 D = s.pb - s.pa;
    const double k = b.twist_rate();
    const double rho_max = std::max(s.rho_a, s.rho_b);
    const double L = std::sqrt(D.x() * D.x() + D.y() * D.y()) + std::abs(k * D.z()) * rho_max;
    const double reach = s.pa.cwiseAbs().maxCoeff() + D.cwiseAbs().maxCoeff();
    const double phi_scale = std::abs(b.angle(0.0)) + std::abs(k) * (std::abs(s.pa.z()) + std::abs(s.pb.z()));
    const double eps = 1e-9 * (reach * (1.0 + std::abs(k) * rho_max) + rho_max * (1.0 + phi_scale));
    const double first = side_at(b, s, 0);
    const bool positive = first > 0.0;
    double g = first;
    for (int i = 0; i < s.n;) {
        // Samples i + 1 .. i + m are proven to share the sign of sample i: m / n < (|g| - 2 eps) / L.
        int m = 0;
        const double margin = std::abs(g) - 2.0 * eps;
        if (margin > 0.0) {
            const double x = L > 0.0 ? margin / L * s.n : static_cast<double>(s.n);
            m = x >= s.n ? s.n : static_cast<int>(std::ceil(x)) - 1;
        }
        i += m + 1;
        if (i > s.n) return false;
        g = side_at(b, s, i);
        if ((g > 0.0) != positive) return true;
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

std::vector<NearFieldTerm> near_field_terms(const Vec3& x, const std::vector<Vec3>& pos, const std::vector<int>& candidates,
                                            int skip_self, const geometry::HelicoidBaffle* baffle,
                                            const NearFieldSettings& s, const geometry::Tube* tube,
                                            const std::vector<Vec3>* images, const std::vector<Vec3>* tube_images) {
    std::vector<NearFieldTerm> terms;
    const double cut2 = s.cutoff_m * s.cutoff_m;
    for (int k : candidates) {
        if (k == skip_self) continue;
        if ((pos[k] - x).squaredNorm() > cut2) continue;
        NearFieldTerm t;
        t.source = k;
        t.in_view = !(baffle && s.baffle_screening && segment_crosses_baffle(*baffle, x, pos[k]));  // Fig. 3
        t.charge = separation(x, pos[k]);
        if (baffle && s.baffle_images) {
            t.has_baffle_image = true;
            t.baffle_image = separation(x, images ? (*images)[k] : baffle_image(*baffle, pos[k]));
        }
        if (tube && s.tube_images) {
            t.has_tube_image = true;
            t.tube_image = separation(x, tube_images ? (*tube_images)[k] : tube_image(*tube, pos[k]));
        }
        terms.push_back(t);
    }
    return terms;
}

Vec3 near_field_sum(const std::vector<NearFieldTerm>& terms, const std::vector<double>& q, int skip_partner) {
    Vec3 e = Vec3::Zero();
    for (const NearFieldTerm& t : terms) {
        const double qk = q[t.source];
        if (qk == 0.0) continue;
        if (t.source != skip_partner && t.in_view) e += point_charge_field(t.charge, qk);  // Eq. 22
        if (t.has_baffle_image) e += point_charge_field(t.baffle_image, -qk);               // image in the baffle
        if (t.has_tube_image) e += point_charge_field(t.tube_image, -qk);                   // image in the tube
    }
    return e;
}

Vec3 near_field(const Vec3& x, const std::vector<Vec3>& pos, const std::vector<double>& q, int skip_self,
                int skip_partner, const geometry::HelicoidBaffle* baffle, const NearFieldSettings& s,
                const geometry::Tube* tube) {
    if (!s.enabled) return Vec3::Zero();
    std::vector<int> all(pos.size());
    for (std::size_t k = 0; k < pos.size(); ++k) all[k] = static_cast<int>(k);
    return near_field_sum(near_field_terms(x, pos, all, skip_self, baffle, s, tube), q, skip_partner);
}

}  // namespace tribo::charging
