// Closest point of the bounded helicoid mid-surface to a point p (HelicoidBaffle::closest_point).
//
// Reduction to one variable. At height z the mid-surface is the segment s u(z), |s| <= R. With
// p = (px, py, pz):
//   s*(z) = px cos phi + py sin phi      projection of p on u: the unclamped closest s
//   w(z)  = -px sin phi + py cos phi     offset of p across the strip (along v)
//   s_c   = clamp(s*, -R, R)             closest s at this height
//   f(z)  = |p - X(s_c, z)|^2 = w^2 + (s* - s_c)^2 + (z - pz)^2.
// With ds*/dz = k w and dw/dz = -k s*:
//   f'(z)/2  = g(z)  = (z - pz) - k s_c w                    stationarity condition g = 0
//   f''(z)/2 = g'(z) = 1 + k^2 (s*^2 - w^2)   if |s*| < R    (unclamped)
//                    = 1 + k^2 R |s*|         if |s*| >= R   (clamped, always > 0)
//   g''(z)           = 4 k^3 s* w             if |s*| < R
//                    = k^3 R sign(s*) w       if |s*| >= R
// f is C^1 and piecewise C^2 (C^infinity on each side of |s*| = R).
//
// Global structure. In polar form p = (rho cos theta, rho sin theta, pz), let
// alpha(z) = theta - phi(z), so s* = rho cos alpha and w = rho sin alpha. The in-plane term
// w^2 + (s* - s_c)^2 has period pi in alpha: "valleys" centred on alpha = n pi (the strip passes
// under p) separated by ridges at alpha = n pi + pi/2. In valley n, with beta = alpha - n pi:
//   clamped part (|beta| < beta_t, cos beta_t = R / rho, exists only if rho > R): f'' > 0;
//   unclamped part: f''/2 = 1 + k^2 rho^2 cos(2 beta), decreasing in |beta|, so f'' >= 0 iff
//     |beta| <= beta_c = acos(-1 / (k^2 rho^2)) / 2    (beta_c = pi/2 when k rho <= 1).
// So f is convex on the "core" |beta| <= beta_core = max(beta_t, beta_c) of each valley and
// concave between cores. A core holds at most one local minimum, found by a bracketed
// (safeguarded) Halley/Newton iteration on its nondecreasing g; on a concave stretch the
// minimum is at an end, i.e. at a core end (never below that core's minimum) or at an end of
// the search window. The global minimum over a window is therefore the least of the core minima and the
// window ends: no local minimum can be missed, and no sampling is needed.
//
// Fast path: when the whole window lies within |beta| <= pi/4 of one valley bottom, f is convex
// there (beta_core >= pi/4) and a single solve is the answer; this is the usual case for a
// sphere near a face, and skips the acos of beta_c.
//
// Search window. f(z) >= (z - pz)^2, so for any candidate value f_c the minimiser satisfies
// |z - pz| <= sqrt(f_c). The first candidate is z = clamp(pz, 0, H) (cheap and close for a
// sphere near a face); the window is [pz - W, pz + W] clipped to [0, H] (this clipping is what
// produces the top and bottom edges), W = min(max_distance, sqrt(f_c)). A core is skipped when
// its lower bound (z-distance from pz)^2 + (rho - R)_+^2 is not below the best value so far.
#include "dem/geometry/helicoid_baffle.h"

#include <algorithm>
#include <cmath>
#include <numbers>
#include <stdexcept>

namespace tribo::geometry {

namespace {

constexpr double kPi = std::numbers::pi;
constexpr double kStepTolerance = 1e-15;  // [m] Newton step below which z is converged
constexpr int kMaxIterations = 200;       // bisection alone needs ~60 to go below 1e-15 m
constexpr double kTinyDistance = 1e-15;   // [m] below this p - X has no usable direction

// f, g = f'/2 and g' = f''/2 at one height z, with what is needed to rebuild X(s_c, z).
struct Sample {
    double z;
    double cos_phi;
    double sin_phi;
    double s_proj;  // s*
    double s_c;     // clamp(s*, -R, R)
    double f;       // squared distance from p to the segment at height z
    double g;       // f'/2 = (z - pz) - k s_c w
    double dg;      // g' = f''/2
    double d2g;     // g''
};

// The fixed data of one query: p and the baffle constants.
class Query {
public:
    Query(const HelicoidBaffleParams& prm, double k, const Eigen::Vector3d& p)
        : px_(p.x()), py_(p.y()), pz_(p.z()), phi0_(prm.phi0), k_(k), R_(prm.radius), H_(prm.height) {}

    Sample at(double z) const {
        const double phi = phi0_ + k_ * z;
        const double c = std::cos(phi);
        const double sn = std::sin(phi);
        const double s_proj = px_ * c + py_ * sn;  // s* = p . u
        const double w = py_ * c - px_ * sn;       // w = p . v
        const double s_c = std::clamp(s_proj, -R_, R_);
        const double dz = z - pz_;
        const double ds = s_proj - s_c;
        Sample out;
        out.z = z;
        out.cos_phi = c;
        out.sin_phi = sn;
        out.s_proj = s_proj;
        out.s_c = s_c;
        out.f = w * w + ds * ds + dz * dz;  // f = w^2 + (s* - s_c)^2 + (z - pz)^2
        out.g = dz - k_ * s_c * w;          // g = (z - pz) - k s_c w
        const double k2 = k_ * k_;
        if (ds == 0.0) {
            out.dg = 1.0 + k2 * (s_proj * s_proj - w * w);  // 1 + k^2 (s*^2 - w^2)
            out.d2g = 4.0 * k2 * k_ * s_proj * w;            // 4 k^3 s* w
        } else {
            out.dg = 1.0 + k2 * R_ * std::abs(s_proj);       // 1 + k^2 R |s*|
            out.d2g = k2 * k_ * s_c * w;                     // k^3 R sign(s*) w
        }
        return out;
    }

    double pz() const { return pz_; }
    double rho() const { return std::sqrt(px_ * px_ + py_ * py_); }
    double radius() const { return R_; }
    double height() const { return H_; }
    double twist_rate() const { return k_; }

private:
    double px_, py_, pz_, phi0_, k_, R_, H_;
};

// Minimiser of f over [a, b] on which g = f'/2 is nondecreasing: a if g(a) >= 0, b if g(b) <= 0,
// else the root of g. Safeguarded iteration: Halley's step z - 2 g g' / (2 g'^2 - g g'') (cubic
// convergence) near the root, Newton's z - g / g' further out; the step is kept inside the
// bracket [lo, hi] known to hold the answer, the ends a and b are evaluated only when a step
// points at them, and a bisection replaces any step that leaves the bracket.
// `cur` is the sample at the starting height, in [a, b].
Sample core_minimum(const Query& q, double a, double b, Sample cur) {
    double lo = a;
    double hi = b;
    bool lo_checked = false;  // g(lo) < 0 verified
    bool hi_checked = false;  // g(hi) > 0 verified
    for (int iteration = 0; iteration < kMaxIterations; ++iteration) {
        if (cur.g == 0.0) return cur;
        if (cur.g < 0.0) {
            if (cur.z >= b) return cur;  // f still decreasing at b
            lo = cur.z;
            lo_checked = true;
        } else {
            if (cur.z <= a) return cur;  // f already increasing at a
            hi = cur.z;
            hi_checked = true;
        }
        double next;
        if (cur.dg > 0.0) {
            // Converged when the Newton step |g / g'| is below tolerance (tested before the
            // bracket check: a tiny step may land on the bracket end that z has just become).
            if (std::abs(cur.g) <= kStepTolerance * cur.dg) return cur;
            // Halley step -2 g g' / (2 g'^2 - g g'') = (Newton step) / (1 - g g'' / (2 g'^2)),
            // used only while |g g''| <= g'^2 (factor in [2/3, 2]): far from the root it can
            // shrink the step without converging. Otherwise the Newton step -g / g'.
            const double g_d2g = cur.g * cur.d2g;
            const double dg2 = cur.dg * cur.dg;
            next = cur.z + (std::abs(g_d2g) <= dg2 ? -2.0 * cur.g * cur.dg / (2.0 * dg2 - g_d2g)
                                                   : -cur.g / cur.dg);
        } else {
            next = cur.g < 0.0 ? hi : lo;
        }
        if (!(next > lo && next < hi)) {
            if (next >= hi && !hi_checked) next = hi;
            else if (next <= lo && !lo_checked) next = lo;
            else next = 0.5 * (lo + hi);
        }
        if (std::abs(next - cur.z) <= kStepTolerance) return cur;
        cur = q.at(next);
    }
    return cur;
}

// The general search over [zlo, zhi]: the window ends that are real baffle edges, then the
// core of every valley meeting the window, walking outwards from valley n0 (which holds
// first.z); valleys further up or down in n lie further from pz, so the first pruned one ends
// the walk in that direction.
void search_valleys(const Query& query, const Sample& first, Sample& best, double zlo, double zhi,
                    double A, double alpha_min, double alpha_max, double n0) {
    const auto consider = [&best](const Sample& c) {
        if (c.f < best.f) best = c;
    };
    const double H = query.height();
    const double R = query.radius();
    const double k = query.twist_rate();
    const double pz = query.pz();
    // Real ends of the window (the baffle's top and bottom edges) are candidates.
    if (zlo == 0.0 && first.z != 0.0) consider(query.at(0.0));
    if (zhi == H && first.z != H) consider(query.at(H));

    const double rho = query.rho();
    const double kr2 = k * k * rho * rho;
    const double beta_c = kr2 <= 1.0 ? 0.5 * kPi : 0.5 * std::acos(-1.0 / kr2);
    const double beta_t = rho > R ? std::acos(R / rho) : 0.0;
    const double beta_core = std::max(beta_c, beta_t);
    const double h_min = rho > R ? (rho - R) * (rho - R) : 0.0;  // in-plane distance^2 >= this
    const double z_at_alpha_min = k > 0.0 ? zhi : zlo;
    const double z_at_alpha_max = k > 0.0 ? zlo : zhi;

    enum class Outcome { Empty, Pruned, Solved };
    // Core of valley n: alpha in [n pi - beta_core, n pi + beta_core], z = (A - alpha) / k.
    const auto solve_valley = [&](double n) {
        const double a_lo = n * kPi - beta_core;
        const double a_hi = n * kPi + beta_core;
        if (a_hi < alpha_min || a_lo > alpha_max) return Outcome::Empty;
        const double z1 = a_lo <= alpha_min ? z_at_alpha_min : (A - a_lo) / k;
        const double z2 = a_hi >= alpha_max ? z_at_alpha_max : (A - a_hi) / k;
        const double a = std::clamp(std::min(z1, z2), zlo, zhi);
        const double b = std::clamp(std::max(z1, z2), zlo, zhi);
        const double gap = pz < a ? a - pz : (pz > b ? pz - b : 0.0);
        if (gap * gap + h_min >= best.f) return Outcome::Pruned;
        const double z_start = std::clamp(pz, a, b);
        consider(core_minimum(query, a, b, z_start == first.z ? first : query.at(z_start)));
        return Outcome::Solved;
    };

    solve_valley(n0);
    for (double n = n0 + 1.0; n * kPi - beta_core <= alpha_max; n += 1.0)
        if (solve_valley(n) == Outcome::Pruned) break;
    for (double n = n0 - 1.0; n * kPi + beta_core >= alpha_min; n -= 1.0)
        if (solve_valley(n) == Outcome::Pruned) break;
}

}  // namespace

BaffleClosestPoint HelicoidBaffle::closest_point(const Eigen::Vector3d& p, double max_distance) const {
    if (!p.allFinite()) throw std::invalid_argument("HelicoidBaffle::closest_point: p must be finite");
    if (!(max_distance >= 0.0))
        throw std::invalid_argument("HelicoidBaffle::closest_point: max_distance must be >= 0");
    const double R = params_.radius;
    const double H = params_.height;
    const double pz = p.z();
    const Query query(params_, k_, p);

    const Sample first = query.at(std::clamp(pz, 0.0, H));
    Sample best = first;

    // Window [zlo, zhi]: |z - pz| <= W = min(max_distance, sqrt(f_c)), clipped to [0, H].
    const double W = std::min(max_distance, std::sqrt(best.f));
    const double zlo = std::max(0.0, pz - W);
    const double zhi = std::min(H, pz + W);
    if (zlo < zhi) {
        const double A = std::atan2(p.y(), p.x()) - params_.phi0;  // alpha(z) = A - k z
        const double alpha_lo_end = A - k_ * zlo;
        const double alpha_hi_end = A - k_ * zhi;
        const double alpha_min = std::min(alpha_lo_end, alpha_hi_end);
        const double alpha_max = std::max(alpha_lo_end, alpha_hi_end);
        // Valley n0 holds clamp(pz, zlo, zhi) = first.z.
        const double n0 = std::round((A - k_ * first.z) / kPi);
        if (alpha_min >= n0 * kPi - 0.25 * kPi && alpha_max <= n0 * kPi + 0.25 * kPi) {
            // Fast path: |beta| <= pi/4 over the whole window, where cos(2 beta) >= 0 makes f convex
            // (beta_core >= beta_c >= pi/4), and no other core reaches it (they start beyond
            // |beta| >= pi - beta_core >= pi/2). One convex stretch: one Halley/Newton solve.
            const Sample c = core_minimum(query, zlo, zhi, first);
            if (c.f < best.f) best = c;
        } else {
            search_valleys(query, first, best, zlo, zhi, A, alpha_min, alpha_max, n0);
        }
    }

    BaffleClosestPoint out;
    out.s = best.s_c;
    out.z = best.z;
    out.point = Eigen::Vector3d(best.s_c * best.cos_phi, best.s_c * best.sin_phi, best.z);
    const Eigen::Vector3d diff = p - out.point;
    out.distance = diff.norm();
    out.normal = out.distance > kTinyDistance ? Eigen::Vector3d(diff * (1.0 / out.distance))
                                              : face_normal(out.s, out.z);
    const bool side = std::abs(best.s_proj) >= R;
    const bool end = best.z <= 0.0 || best.z >= H;
    if (side && end) out.part = BafflePart::Corner;
    else if (side) out.part = BafflePart::SideEdge;
    else if (best.z >= H) out.part = BafflePart::TopEdge;
    else if (best.z <= 0.0) out.part = BafflePart::BottomEdge;
    else out.part = BafflePart::Face;
    return out;
}

}  // namespace tribo::geometry
