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

StripAngle strip_angle(const geometry::HelicoidBaffle& b, const Vec3& a) {
    const double phi = b.angle(a.z());
    return {std::sin(phi), std::cos(phi)};
}

namespace {

// The part pa-pb of a segment a-c within 0 <= z <= H (from_a: pa is a), the distances of its
// ends from the axis, and its number of sample intervals n (0 until sample_count sets it).
struct SampledSegment {
    bool empty = true, from_a = false;
    Vec3 pa, pb;
    int n = 0;
};

SampledSegment clipped_segment(const geometry::HelicoidBaffle& b, const Vec3& a, const Vec3& c) {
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
    SampledSegment s;
    s.empty = false;
    s.from_a = t0 == 0.0;
    s.pa = a + t0 * (c - a);
    s.pb = a + t1 * (c - a);
    return s;
}

// The strip turns by k dz along the segment, and the azimuth of the segment changes too:
// sample so that both change by under 0.05 rad per sample.
int sample_count(const geometry::HelicoidBaffle& b, const SampledSegment& s) {
    const double turn = std::abs(b.twist_rate() * (s.pb.z() - s.pa.z()));
    const double rho = std::max({std::hypot(s.pa.x(), s.pa.y()), std::hypot(s.pb.x(), s.pb.y()), 1e-4});
    const double sweep = (s.pb - s.pa).norm() / rho;
    return 2 + static_cast<int>(std::ceil((turn + sweep) / 0.05));
}

// g at sample k of n, g = p_x sin phi - p_y cos phi, and dg/dt there (t from pa to pb). Sample 0
// is pa itself (pa + 0 D differs from it at most in the sign of a zero, which changes neither
// g > 0 nor |g|); `angle`, when given, holds sin and cos of phi at pa.
struct SideSample {
    double g, slope;
};
SideSample side_at(const geometry::HelicoidBaffle& b, const SampledSegment& s, int k, const StripAngle* angle = nullptr) {
    const Vec3 D = s.pb - s.pa;
    const Vec3 p = k == 0 ? s.pa : Vec3(s.pa + (static_cast<double>(k) / s.n) * D);
    double sn, cs;
    if (angle) {
        sn = angle->sin_phi;
        cs = angle->cos_phi;
    } else {
        const double phi = b.angle(p.z());
        sn = std::sin(phi);
        cs = std::cos(phi);
    }
    const double g = p.x() * sn - p.y() * cs;
    const double slope = D.x() * sn - D.y() * cs + b.twist_rate() * D.z() * (p.x() * cs + p.y() * sn);  // D . n + w p . u
    return {g, slope};
}

double side(const geometry::HelicoidBaffle& b, const Vec3& p) {
    const double phi = b.angle(p.z());
    return p.x() * std::sin(phi) - p.y() * std::cos(phi);
}

}  // namespace

bool segment_crosses_baffle_sampled(const geometry::HelicoidBaffle& b, const Vec3& a, const Vec3& c) {
    const SampledSegment s = clipped_segment(b, a, c);
    if (s.empty) return false;
    const int n = sample_count(b, s);
    double prev = side(b, s.pa);
    for (int k = 1; k <= n; ++k) {
        const double g = side(b, s.pa + (static_cast<double>(k) / n) * (s.pb - s.pa));
        if ((g > 0.0) != (prev > 0.0)) return true;
        prev = g;
    }
    return false;
}

bool segment_crosses_baffle(const geometry::HelicoidBaffle& b, const Vec3& a, const Vec3& c) {
    return segment_crosses_baffle(b, a, c, strip_angle(b, a));
}

bool segment_crosses_baffle(const geometry::HelicoidBaffle& b, const Vec3& a, const Vec3& c, const StripAngle& at_a) {
    SampledSegment s = clipped_segment(b, a, c);
    if (s.empty) return false;
    // The samples change sign between two neighbours iff one of them differs in sign from the
    // first. Along p(t) = pa + t D with u = (cos phi, sin phi), n = (sin phi, -cos phi) and
    // w = k D_z (the strip's turn over the segment), g = p . n and
    //   g'  = D . n + w (p . u),                  |g'|  <= L = |D_xy| + |w| rho_max,
    //   g'' = 2 w (D . u) - w^2 g,                |g''| <= M = 2 |w| |D_xy| + w^2 rho_max,
    // rho_max = max(rho_a, rho_b) (rho is convex along the segment). From an evaluated sample i,
    // with h = sign(g_i) g, h(t_i + d) >= |g_i| - L d and >= |g_i| + h'_i d - M d^2 / 2; while
    // that stays above the rounding error eps of an evaluated sample, the samples there have the
    // sign of sample i and are not evaluated. eps and eps_slope are a million times the worst
    // rounding of g and g' (a few ulp of the coordinates, of phi times rho, and of the sample
    // point times |grad g| <= 1 + |k| rho). The next sample no bound settles is evaluated, as the
    // dense sampling evaluates it, until one differs in sign or none is left. The number of
    // samples is needed only once the first sample does not settle the whole segment.
    const Vec3 D = s.pb - s.pa;
    const double k = b.twist_rate(), w = k * D.z();
    const double rho_max = std::sqrt(std::max(s.pa.x() * s.pa.x() + s.pa.y() * s.pa.y(), s.pb.x() * s.pb.x() + s.pb.y() * s.pb.y()));
    const double d_xy = std::sqrt(D.x() * D.x() + D.y() * D.y());
    const double L = d_xy + std::abs(w) * rho_max;
    const double M = 2.0 * std::abs(w) * d_xy + w * w * rho_max;
    const double reach = s.pa.cwiseAbs().maxCoeff() + D.cwiseAbs().maxCoeff();
    const double phi_scale = std::abs(b.angle(0.0)) + std::abs(k) * (std::abs(s.pa.z()) + std::abs(s.pb.z()));
    const double eps = 1e-9 * (reach * (1.0 + std::abs(k) * rho_max) + rho_max * (1.0 + phi_scale));
    const double eps_slope = 1e-9 * (L * (1.0 + phi_scale) + std::abs(w) * reach);
    // The reach in t of the two bounds from a sample of value g and slope g'.
    const auto settled_reach = [&](const SideSample& g) {
        const double margin = std::abs(g.g) - 2.0 * eps;
        if (margin <= 0.0) return 0.0;
        const double slope = (g.g > 0.0 ? g.slope : -g.slope) - eps_slope;  // lower bound of h'
        double d = L > 0.0 ? margin / L : 1.0;
        if (M > 0.0) d = std::max(d, (slope + std::sqrt(slope * slope + 2.0 * M * margin)) / M);
        else if (slope >= 0.0) d = 1.0;
        return d;
    };
    SideSample g = side_at(b, s, 0, s.from_a ? &at_a : nullptr);
    const bool positive = g.g > 0.0;
    double d = settled_reach(g);
    if (d >= 1.0) return false;
    s.n = sample_count(b, s);
    for (int i = 0;;) {
        // Samples i + 1 .. i + m, with m / n < d, share the sign of sample i.
        const double x = d * s.n;
        const int m = x >= s.n ? s.n : (x > 0.0 ? static_cast<int>(std::ceil(x)) - 1 : 0);
        i += m + 1;
        if (i > s.n) return false;
        g = side_at(b, s, i);
        if ((g.g > 0.0) != positive) return true;
        d = settled_reach(g);
    }
}

Vec3 baffle_image(const geometry::HelicoidBaffle& b, const Vec3& s) {
    const geometry::BaffleClosestPoint c = b.closest_point(s);
    const Vec3 surface = c.point + 0.5 * b.thickness() * c.normal;  // the face the charge looks at
    const double d = (s - surface).dot(c.normal);
    return s - 2.0 * d * c.normal;
}

bool segment_crosses_baffle(const geometry::BaffleStack& b, const Vec3& a, const Vec3& c) {
    if (b.size() == 1) return segment_crosses_baffle(b.segment(0), a, c);
    const double H = b.segment(0).height(), z_lo = std::min(a.z(), c.z()), z_hi = std::max(a.z(), c.z());
    for (int k = 0; k < b.size(); ++k) {
        const double z0 = b.z_offset(k);
        if (z_hi < z0 || z_lo > z0 + H) continue;  // the segment misses this one's height
        const Vec3 shift(0.0, 0.0, z0);
        if (segment_crosses_baffle(b.segment(k), a - shift, c - shift)) return true;
    }
    return false;
}

Vec3 baffle_image(const geometry::BaffleStack& b, const Vec3& s) {
    if (b.size() == 1) return baffle_image(b.segment(0), s);
    const geometry::StackClosestPoint c = b.closest_point(s);
    const Vec3 surface = c.point + 0.5 * b.thickness() * c.normal;  // the nearest segment's face
    const double d = (s - surface).dot(c.normal);
    return s - 2.0 * d * c.normal;
}

Vec3 tube_image(const geometry::Tube& tube, const Vec3& s) {
    const double rho = std::hypot(s.x(), s.y());
    if (rho == 0.0) return s + Vec3(2.0 * tube.radius(), 0.0, 0.0);
    const Vec3 radial(s.x() / rho, s.y() / rho, 0.0);
    return s + 2.0 * (tube.radius() - rho) * radial;
}

void near_field_terms(const Vec3& x, const std::vector<Vec3>& pos, const std::vector<int>& candidates, int skip_self,
                      const geometry::BaffleStack* baffle, const NearFieldSettings& s, const geometry::Tube* tube,
                      const std::vector<Vec3>* images, const std::vector<Vec3>* tube_images,
                      std::vector<NearFieldTerm>& terms) {
    terms.clear();
    const double cut2 = s.cutoff_m * s.cutoff_m;
    const bool screening = baffle && s.baffle_screening;
    // One segment: its strip angle at x once for every source; a stack tests each segment.
    const geometry::HelicoidBaffle* single = baffle && baffle->size() == 1 ? &baffle->segment(0) : nullptr;
    const StripAngle at_x = screening && single ? strip_angle(*single, x) : StripAngle{};
    for (int k : candidates) {
        if (k == skip_self) continue;
        if ((pos[k] - x).squaredNorm() > cut2) continue;
        NearFieldTerm t;
        t.source = k;
        const bool hidden = screening && (single ? segment_crosses_baffle(*single, x, pos[k], at_x)
                                                 : segment_crosses_baffle(*baffle, x, pos[k]));
        t.in_view = !hidden;  // Fig. 3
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
                int skip_partner, const geometry::BaffleStack* baffle, const NearFieldSettings& s,
                const geometry::Tube* tube) {
    if (!s.enabled) return Vec3::Zero();
    std::vector<int> all(pos.size());
    for (std::size_t k = 0; k < pos.size(); ++k) all[k] = static_cast<int>(k);
    std::vector<NearFieldTerm> terms;
    near_field_terms(x, pos, all, skip_self, baffle, s, tube, nullptr, nullptr, terms);
    return near_field_sum(terms, q, skip_partner);
}

}  // namespace tribo::charging
