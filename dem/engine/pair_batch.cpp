// The lane kernels pass 256- and 512-bit vectors between functions inlined into evaluate_avx2
// and evaluate_avx512 only
// (flatten); GCC's note that such calls would change the ABI without AVX does not apply.
#pragma GCC diagnostic ignored "-Wpsabi"

#include "dem/engine/pair_batch.h"

#include "dem/contact/kinematics.h"
#include "dem/engine/contact_step.h"

#include <cstring>

namespace tribo::engine {

namespace {

using contact::LaneBody;
using contact::Lanes2;
using contact::Lanes4;
using contact::Lanes8;
using contact::V3;

// Contacts m, m+1, ..., m+W-1 of the block in the W lanes of T; lanes past the block's end
// repeat its last contact and are not written back.
template <class T, int W>
[[gnu::always_inline]] inline void evaluate_lanes(PairBlock& b, int m, const SphereMotion* motion, const double* radius,
                                                  const contact::ContactOptions& options, double dt,
                                                  contact::DashpotVelocity mode) {
    int c[W];
    for (int l = 0; l < W; ++l) c[l] = m + l < b.n ? m + l : b.n - 1;
    auto lanes = [&](auto value) {
        T v;
        for (int l = 0; l < W; ++l) v[l] = value(c[l]);
        return v;
    };
    auto vec = [&](auto value) {
        return V3<T>{lanes([&](int k) { return value(k).x(); }), lanes([&](int k) { return value(k).y(); }),
                     lanes([&](int k) { return value(k).z(); })};
    };
    auto body = [&](const int* slot) {
        return LaneBody<T>{vec([&](int k) -> const Vec3& { return motion[slot[k]].position; }),
                           vec([&](int k) -> const Vec3& { return motion[slot[k]].velocity; }),
                           vec([&](int k) -> const Vec3& { return motion[slot[k]].angular_velocity; }),
                           vec([&](int k) -> const Vec3& { return motion[slot[k]].acceleration; }),
                           vec([&](int k) -> const Vec3& { return motion[slot[k]].angular_acceleration; }),
                           lanes([&](int k) { return radius[slot[k]]; })};
    };
    const LaneBody<T> bi = body(b.i), bj = body(b.j);
    const contact::LaneCoefficients<T> p{
        lanes([&](int k) { return b.params[k]->r_eff; }),    lanes([&](int k) { return b.params[k]->hertz_k; }),
        lanes([&](int k) { return b.params[k]->shear_k; }),  lanes([&](int k) { return b.params[k]->normal_c; }),
        lanes([&](int k) { return b.params[k]->shear_c; }),  lanes([&](int k) { return b.params[k]->friction; })};
    contact::LaneHistory<T> h{vec([&](int k) -> const Vec3& { return b.history[k]->shear_spring; }),
                              lanes([&](int k) { return b.history[k]->overlap; }),
                              lanes([&](int k) { return b.history[k]->shear_compliance; })};

    const contact::LaneGeometry<T> g = contact::sphere_sphere_geometry_lanes(bi, bj, h.overlap, dt, mode);
    const LaneStepResult<T> r = finish_contact_lanes(g, p, h, options);

    auto put = [&](double* dst, const T& v) { std::memcpy(dst + m, &v, sizeof(T)); };
    auto put3 = [&](double* x, double* y, double* z, const V3<T>& v) {
        put(x, v.x);
        put(y, v.y);
        put(z, v.z);
    };
    put3(b.fx, b.fy, b.fz, r.forces.on_i);
    put3(b.tix, b.tiy, b.tiz, r.torque_i);
    put3(b.tjx, b.tjy, b.tjz, r.torque_j);
    put3(b.nx, b.ny, b.nz, r.normal);
    put3(b.vx, b.vy, b.vz, r.relative_velocity);
    put(b.overlap, r.overlap);
    put(b.area, r.area);
    put(b.area_increase, r.area_increase);
    put(b.approach_speed, r.approach_speed);
    put(b.damping_power, r.forces.damping_power);
    put(b.friction_work, r.forces.friction_work);
    put(b.stiffness_work, r.forces.stiffness_work);
    for (int l = 0; l < W && m + l < b.n; ++l) {
        contact::ContactHistory& out = *b.history[m + l];
        out.shear_spring = Vec3(h.shear_spring.x[l], h.shear_spring.y[l], h.shear_spring.z[l]);
        out.overlap = h.overlap[l];
        out.shear_compliance = h.shear_compliance[l];
    }
}

[[gnu::flatten]] void evaluate_sse2(PairBlock& b, const SphereMotion* motion, const double* radius,
                                    const contact::ContactOptions& options, double dt, contact::DashpotVelocity mode) {
    for (int m = 0; m < b.n; m += 2) evaluate_lanes<Lanes2, 2>(b, m, motion, radius, options, dt, mode);
}

#if defined(__x86_64__) || defined(__i386__)
__attribute__((target("avx2"), flatten)) void evaluate_avx2(PairBlock& b, const SphereMotion* motion,
                                                              const double* radius,
                                                              const contact::ContactOptions& options, double dt,
                                                              contact::DashpotVelocity mode) {
    for (int m = 0; m < b.n; m += 4) evaluate_lanes<Lanes4, 4>(b, m, motion, radius, options, dt, mode);
}

__attribute__((target("avx512f"), flatten)) void evaluate_avx512(PairBlock& b, const SphereMotion* motion,
                                                                   const double* radius,
                                                                   const contact::ContactOptions& options, double dt,
                                                                   contact::DashpotVelocity mode) {
    for (int m = 0; m < b.n; m += 8) evaluate_lanes<Lanes8, 8>(b, m, motion, radius, options, dt, mode);
}

bool has_avx2() { return __builtin_cpu_supports("avx2"); }
bool has_avx512() { return __builtin_cpu_supports("avx512f"); }
#else
bool has_avx2() { return false; }
bool has_avx512() { return false; }
#endif

}  // namespace

int pair_block_lanes(int requested) {
    if (requested == 2 || !has_avx2()) return 2;
    return requested == 8 && has_avx512() ? 8 : 4;
}

void evaluate_pair_block(PairBlock& b, int lanes, const SphereMotion* motion, const double* radius,
                         const contact::ContactOptions& options, double dt, contact::DashpotVelocity mode) {
    if (b.n == 0) return;
#if defined(__x86_64__) || defined(__i386__)
    if (lanes == 8) {
        evaluate_avx512(b, motion, radius, options, dt, mode);
        return;
    }
    if (lanes == 4) {
        evaluate_avx2(b, motion, radius, options, dt, mode);
        return;
    }
#endif
    evaluate_sse2(b, motion, radius, options, dt, mode);
}

}  // namespace tribo::engine
