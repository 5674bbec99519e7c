#pragma once
// Lanes: the contact kernels are written once over a lane type T, either `double` (one contact),
// `Lanes2` (two contacts side by side in one SSE2 register), `Lanes4` (four in an AVX2 register)
// or `Lanes8` (eight in an AVX-512 register; the wide ones only inside functions compiled for
// that instruction set, see engine/pair_batch.cpp), with the GCC/Clang vector extension.
// Files that use them are compiled with -ffp-contract=off: AVX-512 has fused multiply-adds, and
// a contraction would round differently from the one-contact code.
// Every operation is the same IEEE operation in every lane and is evaluated in the order of
// Eigen's scalar code for 3-vectors (dot products and squared norms left to right, the cross
// product's usual terms), so a contact gives bit-identical results either way. Branches become
// masks and selects: both sides are computed, and a masked-out side may hold inf or NaN.
// No physics here.
#include <cmath>
#include <cstdint>
#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

namespace tribo::contact {

using Lanes2 = double __attribute__((vector_size(16)));
using Mask2 = std::int64_t __attribute__((vector_size(16)));  // all ones (true) or zero per lane
using Lanes4 = double __attribute__((vector_size(32)));
using Mask4 = std::int64_t __attribute__((vector_size(32)));
using Lanes8 = double __attribute__((vector_size(64)));
using Mask8 = std::int64_t __attribute__((vector_size(64)));
#define TRIBO_AVX2 __attribute__((target("avx2")))
#define TRIBO_AVX512 __attribute__((target("avx512f")))

// The mask type of a lane type: bool for double, Mask2 for Lanes2.
template <class T> struct LaneTraits;
template <> struct LaneTraits<double> { using Mask = bool; };
template <> struct LaneTraits<Lanes2> { using Mask = Mask2; };
template <> struct LaneTraits<Lanes4> { using Mask = Mask4; };
template <> struct LaneTraits<Lanes8> { using Mask = Mask8; };
template <class T> using MaskOf = typename LaneTraits<T>::Mask;

template <class T> inline T broadcast(double x);
template <> inline double broadcast<double>(double x) { return x; }
template <> inline Lanes2 broadcast<Lanes2>(double x) { return Lanes2{x, x}; }
template <> TRIBO_AVX2 inline Lanes4 broadcast<Lanes4>(double x) { return Lanes4{x, x, x, x}; }
template <> TRIBO_AVX512 inline Lanes8 broadcast<Lanes8>(double x) { return Lanes8{x, x, x, x, x, x, x, x}; }

inline double lane_sqrt(double x) { return std::sqrt(x); }
inline Lanes2 lane_sqrt(Lanes2 x) {
#if defined(__SSE2__)
    return _mm_sqrt_pd(x);
#else
    return Lanes2{std::sqrt(x[0]), std::sqrt(x[1])};
#endif
}
#if defined(__x86_64__) || defined(__i386__)
TRIBO_AVX2 inline Lanes4 lane_sqrt(Lanes4 x) { return _mm256_sqrt_pd(x); }
// The zero-masking form with every lane on: GCC 12 warns about the plain form's undefined source.
TRIBO_AVX512 inline Lanes8 lane_sqrt(Lanes8 x) { return _mm512_maskz_sqrt_pd(0xFF, x); }
#endif

#if defined(__x86_64__) || defined(__i386__)
// The 4x4 transpose of rows a0..a3: out[k] holds element k of each row. Two unpacks and two
// lane permutes per output vector. Its own inverse.
TRIBO_AVX2 inline void transpose4(__m256d a0, __m256d a1, __m256d a2, __m256d a3, Lanes4 out[4]) {
    const __m256d t0 = _mm256_unpacklo_pd(a0, a1), t1 = _mm256_unpackhi_pd(a0, a1);
    const __m256d t2 = _mm256_unpacklo_pd(a2, a3), t3 = _mm256_unpackhi_pd(a2, a3);
    out[0] = _mm256_permute2f128_pd(t0, t2, 0x20);
    out[1] = _mm256_permute2f128_pd(t1, t3, 0x20);
    out[2] = _mm256_permute2f128_pd(t0, t2, 0x31);
    out[3] = _mm256_permute2f128_pd(t1, t3, 0x31);
}
// Four rows of four consecutive doubles in memory (one row per lane) into four lane vectors.
TRIBO_AVX2 inline void transpose4(const double* r0, const double* r1, const double* r2, const double* r3,
                                  Lanes4 out[4]) {
    transpose4(_mm256_loadu_pd(r0), _mm256_loadu_pd(r1), _mm256_loadu_pd(r2), _mm256_loadu_pd(r3), out);
}
#endif

// select(m, a, b): a where m holds, else b.
inline double select(bool m, double a, double b) { return m ? a : b; }
inline Lanes2 select(Mask2 m, Lanes2 a, Lanes2 b) {
    return reinterpret_cast<Lanes2>((reinterpret_cast<Mask2>(a) & m) | (reinterpret_cast<Mask2>(b) & ~m));
}
TRIBO_AVX2 inline Lanes4 select(Mask4 m, Lanes4 a, Lanes4 b) {
    return reinterpret_cast<Lanes4>((reinterpret_cast<Mask4>(a) & m) | (reinterpret_cast<Mask4>(b) & ~m));
}
TRIBO_AVX512 inline Lanes8 select(Mask8 m, Lanes8 a, Lanes8 b) {
    return reinterpret_cast<Lanes8>((reinterpret_cast<Mask8>(a) & m) | (reinterpret_cast<Mask8>(b) & ~m));
}
inline bool mask_not(bool m) { return !m; }
TRIBO_AVX512 inline Mask8 mask_not(Mask8 m) { return ~m; }
TRIBO_AVX512 inline Mask8 mask_and(Mask8 a, Mask8 b) { return a & b; }
TRIBO_AVX512 inline Mask8 less(Lanes8 a, Lanes8 b) { return a < b; }
TRIBO_AVX512 inline Mask8 less_equal(Lanes8 a, Lanes8 b) { return a <= b; }
TRIBO_AVX512 inline Mask8 equal(Lanes8 a, Lanes8 b) { return a == b; }
TRIBO_AVX2 inline Mask4 mask_not(Mask4 m) { return ~m; }
inline Mask2 mask_not(Mask2 m) { return ~m; }
inline bool mask_and(bool a, bool b) { return a && b; }
inline Mask2 mask_and(Mask2 a, Mask2 b) { return a & b; }
TRIBO_AVX2 inline Mask4 mask_and(Mask4 a, Mask4 b) { return a & b; }
// Comparisons written as functions, so that double and Lanes2 read alike.
inline bool less(double a, double b) { return a < b; }
inline Mask2 less(Lanes2 a, Lanes2 b) { return a < b; }
TRIBO_AVX2 inline Mask4 less(Lanes4 a, Lanes4 b) { return a < b; }
inline bool less_equal(double a, double b) { return a <= b; }
inline Mask2 less_equal(Lanes2 a, Lanes2 b) { return a <= b; }
TRIBO_AVX2 inline Mask4 less_equal(Lanes4 a, Lanes4 b) { return a <= b; }
inline bool equal(double a, double b) { return a == b; }
inline Mask2 equal(Lanes2 a, Lanes2 b) { return a == b; }
TRIBO_AVX2 inline Mask4 equal(Lanes4 a, Lanes4 b) { return a == b; }

inline double lane_abs(double x) { return std::fabs(x); }
template <class T> inline T lane_abs(T x) {
    return select(less(x, broadcast<T>(0.0)), -x, x);  // -0.0 keeps its sign: only its square is used
}

// hypot(x, y) as glibc 2.35 and later computes it without fused multiply-adds (Debian 12's
// libm; sysdeps/ieee754/dbl-64/e_hypot.c): h = sqrt(ax^2 + ay^2) for ax >= ay, then one
// correction step h -= (t1 + t2) / (2 h), so that lanes give std::hypot's result bit for bit.
// Only the common range (2^-511 <= ay, ax <= 2^511, ay > 2^-54 ax; libm scales or returns
// ax + ay outside it): `ok` is false in the other lanes, whose caller must call std::hypot.
template <class T> inline T lane_hypot_common(T x, T y, MaskOf<T>& ok) {
    x = lane_abs(x);
    y = lane_abs(y);
    const MaskOf<T> y_larger = less(x, y);
    const T ax = select(y_larger, y, x), ay = select(y_larger, x, y);
    const T two = broadcast<T>(2.0);
    ok = mask_and(mask_and(less_equal(broadcast<T>(0x1p-511), ay), less_equal(ax, broadcast<T>(0x1p+511))),
                  less(broadcast<T>(0x1p-54) * ax, ay));
    T h = lane_sqrt(ax * ax + ay * ay);
    // h <= 2 ay: delta = h - ay, t1 = ax (2 delta - ax), t2 = (delta - 2 (ax - ay)) delta;
    // else:      delta = h - ax, t1 = 2 delta (ax - 2 ay), t2 = (4 delta - ay) ay + delta^2.
    const MaskOf<T> near = less_equal(h, two * ay);
    const T delta_near = h - ay, delta_far = h - ax;
    const T t_near = ax * (two * delta_near - ax) + (delta_near - two * (ax - ay)) * delta_near;
    const T t_far = two * delta_far * (ax - two * ay) + ((broadcast<T>(4.0) * delta_far - ay) * ay + delta_far * delta_far);
    h = h - select(near, t_near, t_far) / (two * h);
    return h;
}

// A 3-vector of lanes.
template <class T> struct V3 {
    T x, y, z;
};
template <class T> inline V3<T> operator+(const V3<T>& a, const V3<T>& b) { return {a.x + b.x, a.y + b.y, a.z + b.z}; }
template <class T> inline V3<T> operator-(const V3<T>& a, const V3<T>& b) { return {a.x - b.x, a.y - b.y, a.z - b.z}; }
template <class T> inline V3<T> operator-(const V3<T>& a) { return {-a.x, -a.y, -a.z}; }
template <class T> inline V3<T> operator*(const T& s, const V3<T>& a) { return {s * a.x, s * a.y, s * a.z}; }
template <class T> inline V3<T> operator*(const V3<T>& a, const T& s) { return {a.x * s, a.y * s, a.z * s}; }
template <class T> inline V3<T> operator/(const V3<T>& a, const T& s) { return {a.x / s, a.y / s, a.z / s}; }
template <class T> inline T dot(const V3<T>& a, const V3<T>& b) { return a.x * b.x + a.y * b.y + a.z * b.z; }
template <class T> inline T squared_norm(const V3<T>& a) { return a.x * a.x + a.y * a.y + a.z * a.z; }
template <class T> inline V3<T> cross(const V3<T>& a, const V3<T>& b) {
    return {a.y * b.z - a.z * b.y, a.z * b.x - a.x * b.z, a.x * b.y - a.y * b.x};
}
template <class T> inline V3<T> select(const MaskOf<T>& m, const V3<T>& a, const V3<T>& b) {
    return {select(m, a.x, b.x), select(m, a.y, b.y), select(m, a.z, b.z)};
}

}  // namespace tribo::contact
