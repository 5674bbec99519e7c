#include "bench/contact_samples.h"

#include <random>

namespace tribo::engine {

namespace {

struct Draw {
    std::mt19937_64 rng;
    std::uniform_real_distribution<double> u{-1.0, 1.0};
    explicit Draw(std::uint64_t seed) : rng(seed) {}
    Vec3 vec(double scale) {
        const double x = u(rng), y = u(rng), z = u(rng);  // in this order
        return Vec3(x, y, z) * scale;
    }
    void motion(SphereMotion& m) {
        m.velocity = vec(0.1);
        m.angular_velocity = vec(50.0);
        m.acceleration = vec(10.0);
        m.angular_acceleration = vec(1e4);
    }
    // Fresh contacts, sticking springs and springs beyond the Coulomb limit (sliding).
    contact::ContactHistory history(int c) {
        if (c % 3 == 1) return {vec(1e-3), 1e-5 * (1.0 + u(rng)), 1e-6};
        if (c % 3 == 2) return {vec(1.0), 1e-5 * (1.0 + u(rng)), 1e-6};
        return {};
    }
    // Overlap of contact c: 1 nm for one in five, else 0 to 40 um.
    double overlap(int c) { return c % 5 == 0 ? 1e-9 : 2e-5 * (1.0 + u(rng)); }
};

}  // namespace

PairSamples pair_samples(int n, double r, double r_odd, std::uint64_t seed) {
    Draw draw(seed);
    PairSamples s{std::vector<SphereMotion>(2 * n), std::vector<double>(2 * n), std::vector<contact::ContactHistory>(n)};
    for (int c = 0; c < n; ++c) {
        SphereMotion& a = s.motion[2 * c];
        SphereMotion& b = s.motion[2 * c + 1];
        s.radius[2 * c] = r;
        s.radius[2 * c + 1] = c % 2 ? r_odd : r;
        a.position = draw.vec(1e-2);
        const double gap = s.radius[2 * c] + s.radius[2 * c + 1] - draw.overlap(c);
        const Vec3 direction = draw.vec(1.0).normalized();
        b.position = a.position - gap * direction;
        draw.motion(a);
        draw.motion(b);
        s.history[c] = draw.history(c);
    }
    return s;
}

WallSamples wall_samples(int n, double r, double r_odd, std::uint64_t seed) {
    Draw draw(seed);
    WallSamples s{std::vector<SphereMotion>(n), std::vector<double>(n), std::vector<contact::ContactHistory>(n),
                  std::vector<Vec3>(n), std::vector<Vec3>(n)};
    for (int c = 0; c < n; ++c) {
        SphereMotion& a = s.motion[c];
        s.radius[c] = c % 2 ? r_odd : r;
        a.position = draw.vec(1e-2);
        s.normal[c] = draw.vec(1.0).normalized();
        const double gap = s.radius[c] - draw.overlap(c);
        s.point[c] = a.position - gap * s.normal[c];
        draw.motion(a);
        s.history[c] = draw.history(c);
    }
    return s;
}

}  // namespace tribo::engine
