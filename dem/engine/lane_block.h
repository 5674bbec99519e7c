#pragma once
// Moving a block's contacts into SIMD lanes and their results back, shared by pair_batch.cpp and
// wall_batch.cpp (internal to those two files). Lanes past the block's end repeat its last
// contact and are not written back. Pure data movement: no arithmetic, so the lane path stays
// bit-identical to the one-contact path.
#include "dem/contact/law.h"
#include "dem/engine/lane_path.h"
#include "dem/engine/verlet.h"

#include <cstddef>
#include <cstring>

namespace tribo::engine::lane_block {

// Doubles 4q..4q+3 of each lane's row into four lane vectors (out[k]: element 4q+k of every row):
// for two lanes, element by element; for four, one 4x4 transpose; for eight, two of them with
// the halves joined.
inline void transpose_rows(const double* const row[2], int q, numerics::Lanes2 out[4]) {
    for (int k = 0; k < 4; ++k) out[k] = numerics::Lanes2{row[0][4 * q + k], row[1][4 * q + k]};
}
#if defined(__x86_64__) || defined(__i386__)
TRIBO_AVX2 inline void transpose_rows(const double* const row[4], int q, numerics::Lanes4 out[4]) {
    numerics::transpose4(row[0] + 4 * q, row[1] + 4 * q, row[2] + 4 * q, row[3] + 4 * q, out);
}
TRIBO_AVX512 inline void transpose_rows(const double* const row[8], int q, numerics::Lanes8 out[4]) {
    numerics::Lanes4 lo[4], hi[4];
    numerics::transpose4(row[0] + 4 * q, row[1] + 4 * q, row[2] + 4 * q, row[3] + 4 * q, lo);
    numerics::transpose4(row[4] + 4 * q, row[5] + 4 * q, row[6] + 4 * q, row[7] + 4 * q, hi);
    for (int k = 0; k < 4; ++k) out[k] = __builtin_shufflevector(lo[k], hi[k], 0, 1, 2, 3, 4, 5, 6, 7);
}
#endif

// SphereMotion as 16 consecutive doubles, read in rows of four:
// (x y z vx) (vy vz wx wy) (wz ax ay az) (alpha_x alpha_y alpha_z pad).
static_assert(sizeof(SphereMotion) == 16 * sizeof(double) && alignof(SphereMotion) == 32);
static_assert(offsetof(SphereMotion, velocity) == 3 * sizeof(double) &&
              offsetof(SphereMotion, angular_velocity) == 6 * sizeof(double) &&
              offsetof(SphereMotion, acceleration) == 9 * sizeof(double) &&
              offsetof(SphereMotion, angular_acceleration) == 12 * sizeof(double));

// The spheres in slots slot[c[l]] of the W lanes, as contact::LaneBody's accessors read them
// (kinematics.h). Each accessor loads and transposes the rows it needs; the compiler merges the
// repeated loads of a row (nothing is stored in between), so each row is read once, when the
// geometry first needs it.
template <class T, int W>
struct RowBody {
    using Lanes = T;
    const double* row[W];
    const double* radius_of;
    const int* slot;
    const int* c;
    [[gnu::always_inline]] RowBody(const SphereMotion* motion, const double* radius, const int* slot_, const int* c_)
        : radius_of(radius), slot(slot_), c(c_) {
        for (int l = 0; l < W; ++l) row[l] = reinterpret_cast<const double*>(&motion[slot[c[l]]]);
    }
    struct Row {
        T e[4];
    };
    [[gnu::always_inline]] Row rows(int q) const {
        Row r;
        transpose_rows(row, q, r.e);
        return r;
    }
    [[gnu::always_inline]] numerics::V3<T> position() const {
        const Row r0 = rows(0);
        return {r0.e[0], r0.e[1], r0.e[2]};
    }
    [[gnu::always_inline]] numerics::V3<T> velocity_half() const {
        const Row r0 = rows(0), r1 = rows(1);
        return {r0.e[3], r1.e[0], r1.e[1]};
    }
    [[gnu::always_inline]] numerics::V3<T> angular_velocity_half() const {
        const Row r1 = rows(1), r2 = rows(2);
        return {r1.e[2], r1.e[3], r2.e[0]};
    }
    [[gnu::always_inline]] numerics::V3<T> acceleration() const {
        const Row r2 = rows(2);
        return {r2.e[1], r2.e[2], r2.e[3]};
    }
    [[gnu::always_inline]] numerics::V3<T> angular_acceleration() const {
        const Row r3 = rows(3);
        return {r3.e[0], r3.e[1], r3.e[2]};
    }
    [[gnu::always_inline]] T radius() const {
        T v;
        for (int l = 0; l < W; ++l) v[l] = radius_of[slot[c[l]]];
        return v;
    }
};
static_assert(sizeof(Vec3) == 3 * sizeof(double));
static_assert(sizeof(contact::ContactHistory) == 5 * sizeof(double) &&
              offsetof(contact::ContactHistory, overlap) == 3 * sizeof(double));

template <class T, int W>
struct Gather {
    int c[W];
    Gather(int m, int n) {
        for (int l = 0; l < W; ++l) c[l] = m + l < n ? m + l : n - 1;
    }
    template <class F>
    [[gnu::always_inline]] T lanes(F value) const {
        T v;
        for (int l = 0; l < W; ++l) v[l] = value(c[l]);
        return v;
    }
    template <class F>
    [[gnu::always_inline]] numerics::V3<T> vec(F value) const {
        return numerics::V3<T>{lanes([&](int k) { return value(k).x(); }), lanes([&](int k) { return value(k).y(); }),
                              lanes([&](int k) { return value(k).z(); })};
    }
    // The sphere in slot slot[k] of each lane.
    [[gnu::always_inline]] RowBody<T, W> body(const SphereMotion* motion, const double* radius, const int* slot) const {
        return RowBody<T, W>(motion, radius, slot, c);
    }
    [[gnu::always_inline]] contact::Coefficients<T> coefficients(const contact::PairParameters* const* params) const {
        bool same = true;  // one pair of species in every lane (the common case): broadcast
        for (int l = 1; l < W; ++l) same = same && params[c[l]] == params[c[0]];
        if (same) {
            const contact::PairParameters& q = *params[c[0]];
            return contact::Coefficients<T>{numerics::broadcast<T>(q.r_eff),    numerics::broadcast<T>(q.hertz_k),
                                                numerics::broadcast<T>(q.shear_k),  numerics::broadcast<T>(q.normal_c),
                                                numerics::broadcast<T>(q.shear_c),  numerics::broadcast<T>(q.friction)};
        }
        return contact::Coefficients<T>{
            lanes([&](int k) { return params[k]->r_eff; }),    lanes([&](int k) { return params[k]->hertz_k; }),
            lanes([&](int k) { return params[k]->shear_k; }),  lanes([&](int k) { return params[k]->normal_c; }),
            lanes([&](int k) { return params[k]->shear_c; }),  lanes([&](int k) { return params[k]->friction; })};
    }
    [[gnu::always_inline]] contact::History<T> history(contact::ContactHistory* const* history) const {
#if defined(__x86_64__) || defined(__i386__)
        if constexpr (W == 4 || W == 8) {
            // Rows (Fx Fy Fz overlap), then the compliance.
            const double* row[W];
            for (int l = 0; l < W; ++l) row[l] = history[c[l]]->shear_spring.data();
            T v[4];
            transpose_rows(row, 0, v);
            return contact::History<T>{{v[0], v[1], v[2]}, v[3], lanes([&](int k) { return history[k]->shear_compliance; })};
        }
#endif
        return contact::History<T>{vec([&](int k) -> const Vec3& { return history[k]->shear_spring; }),
                                       lanes([&](int k) { return history[k]->overlap; }),
                                       lanes([&](int k) { return history[k]->shear_compliance; })};
    }
};

template <class T>
[[gnu::always_inline]] inline void put(double* dst, int m, const T& v) {
    std::memcpy(dst + m, &v, sizeof(T));
}
template <class T>
[[gnu::always_inline]] inline void put3(double* x, double* y, double* z, int m, const numerics::V3<T>& v) {
    put(x, m, v.x);
    put(y, m, v.y);
    put(z, m, v.z);
}

// The results both kinds of block hold (force, contact-point velocity, area bookkeeping, energy
// terms) and the updated histories of the lanes inside the block.
template <class T, int W, class Block>
[[gnu::always_inline]] inline void store_common(Block& b, int m, const contact::ContactResult<T>& r, const contact::History<T>& h) {
    put3(b.fx, b.fy, b.fz, m, r.forces.on_i);
    put3(b.vx, b.vy, b.vz, m, r.relative_velocity);
    put(b.overlap, m, r.overlap);
    put(b.area, m, r.area);
    put(b.area_increase, m, r.area_increase);
    put(b.approach_speed, m, r.approach_speed);
    put(b.damping_power, m, r.forces.damping_power);
    put(b.friction_work, m, r.forces.friction_work);
    put(b.stiffness_work, m, r.forces.stiffness_work);
    for (int l = 0; l < W && m + l < b.n; ++l) {
        contact::ContactHistory& out = *b.history[m + l];
        out.shear_spring = Vec3(h.shear_spring.x[l], h.shear_spring.y[l], h.shear_spring.z[l]);
        out.overlap = h.overlap[l];
        out.shear_compliance = h.shear_compliance[l];
    }
}

// Runs Kernel::run<T, W>(b, m, args...) over the block's contacts W at a time, on the path the
// caller chose (lane_path.h checks the CPU). Each path is compiled for its instruction set and
// everything is inlined into it (flatten). The AVX-512VL path is the AVX2 code given the 32
// vector registers of that encoding; the lane files are compiled with -ffp-contract=off, so that
// no multiply and add fuse there (AVX-512 has FMA) and each lane does the same IEEE operations
// in the same order on every path.
template <class Kernel, class Block, class... Args>
[[gnu::flatten]] void evaluate_sse2(Block& b, const Args&... args) {
    for (int m = 0; m < b.n; m += 2) Kernel::template run<numerics::Lanes2, 2>(b, m, args...);
}
#if defined(__x86_64__) || defined(__i386__)
template <class Kernel, class Block, class... Args>
__attribute__((target("avx2"), flatten)) void evaluate_avx2(Block& b, const Args&... args) {
    for (int m = 0; m < b.n; m += 4) Kernel::template run<numerics::Lanes4, 4>(b, m, args...);
}
template <class Kernel, class Block, class... Args>
__attribute__((target("avx2,avx512f,avx512vl"), flatten)) void evaluate_avx512vl(Block& b, const Args&... args) {
    for (int m = 0; m < b.n; m += 4) Kernel::template run<numerics::Lanes4, 4>(b, m, args...);
}
template <class Kernel, class Block, class... Args>
__attribute__((target("avx512f"), flatten)) void evaluate_avx512(Block& b, const Args&... args) {
    for (int m = 0; m < b.n; m += 8) Kernel::template run<numerics::Lanes8, 8>(b, m, args...);
}
#endif

template <class Kernel, class Block, class... Args>
void evaluate_block(Block& b, LanePath path, const Args&... args) {
    if (b.n == 0) return;
#if defined(__x86_64__) || defined(__i386__)
    switch (path) {
        case LanePath::avx512_8: return evaluate_avx512<Kernel>(b, args...);
        case LanePath::avx512vl_4: return evaluate_avx512vl<Kernel>(b, args...);
        case LanePath::avx2_4: return evaluate_avx2<Kernel>(b, args...);
        case LanePath::sse2_2: break;
    }
#endif
    evaluate_sse2<Kernel>(b, args...);
}

}  // namespace tribo::engine::lane_block
