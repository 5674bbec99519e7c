#pragma once
// Lanes: numbers written once over a lane type T, either `double` (one value) or `Lanes2`,
// `Lanes4`, `Lanes8` (two, four or eight values side by side in an SSE2, AVX2 or AVX-512
// register; the wide ones only inside functions compiled for that instruction set), with the
// GCC/Clang vector extension. No physics here: the contact law (dem/contact/law.h) and the
// tube's closest point (dem/geometry/tube.h) are written over these types.
//
// The vector extension gives + - * / (also with a double on either side), unary minus, and the
// comparisons < <= == (a mask: all ones or zero per lane), and in C++ the mask operators !, &&
// and ||; double gives the same with bool masks. This header adds what the extension lacks, so
// that code over T reads like the equations whatever T is:
//   sqrt(x), abs(x), where(mask, a, b) (a where the mask holds, else b), hypot_common(x, y, ok),
//   and V3<T>, a 3-vector of lanes with + - * /, dot, cross, squared_norm.
// Bit-identity: every operation is the same IEEE operation in every lane, and V3's operations
// are evaluated in the order of Eigen's scalar code for 3-vectors (dot products and squared
// norms left to right, the cross product's usual terms), so one value gives bit-identical results
// in a lane and alone. Files with arithmetic over lanes are compiled with -ffp-contract=off:
// AVX-512 has fused multiply-adds, and a contraction would round differently from the one-value
// code. Branches become masks and where(): both sides are computed, and a masked-out side may
// hold inf or NaN.
#include <cmath>
#include <cstdint>
#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

namespace tribo::numerics {

using Lanes2 = double __attribute__((vector_size(16)));
using Mask2 = std::int64_t __attribute__((vector_size(16)));  // all ones (true) or zero per lane
using Lanes4 = double __attribute__((vector_size(32)));
using Mask4 = std::int64_t __attribute__((vector_size(32)));
using Lanes8 = double __attribute__((vector_size(64)));
using Mask8 = std::int64_t __attribute__((vector_size(64)));
#define TRIBO_AVX2 __attribute__((target("avx2")))
#define TRIBO_AVX512 __attribute__((target("avx512f")))

// The mask type of a lane type: bool for double, Mask2 for Lanes2, ...
template <class T> struct LaneTraits;
template <> struct LaneTraits<double> { using Mask = bool; };
template <> struct LaneTraits<Lanes2> { using Mask = Mask2; };
template <> struct LaneTraits<Lanes4> { using Mask = Mask4; };
template <> struct LaneTraits<Lanes8> { using Mask = Mask8; };
template <class T> using MaskOf = typename LaneTraits<T>::Mask;

// x in every lane (where a T is needed and a double will not do, e.g. to start a sum).
template <class T> inline T broadcast(double x);
template <> inline double broadcast<double>(double x) { return x; }
template <> inline Lanes2 broadcast<Lanes2>(double x) { return Lanes2{x, x}; }
template <> TRIBO_AVX2 inline Lanes4 broadcast<Lanes4>(double x) { return Lanes4{x, x, x, x}; }
template <> TRIBO_AVX512 inline Lanes8 broadcast<Lanes8>(double x) { return Lanes8{x, x, x, x, x, x, x, x}; }

// Correctly rounded square root in every lane (IEEE), as std::sqrt.
inline double sqrt(double x) { return std::sqrt(x); }
inline Lanes2 sqrt(Lanes2 x) {
#if defined(__SSE2__)
    return _mm_sqrt_pd(x);
#else
    return Lanes2{std::sqrt(x[0]), std::sqrt(x[1])};
#endif
}
#if defined(__x86_64__) || defined(__i386__)
TRIBO_AVX2 inline Lanes4 sqrt(Lanes4 x) { return _mm256_sqrt_pd(x); }
// The zero-masking form with every lane on: GCC 12 warns about the plain form's undefined source.
TRIBO_AVX512 inline Lanes8 sqrt(Lanes8 x) { return _mm512_maskz_sqrt_pd(0xFF, x); }
#endif

// where(m, a, b): a where m holds, else b (bit for bit: a NaN or -0.0 passes unchanged).
inline double where(bool m, double a, double b) { return m ? a : b; }
inline Lanes2 where(Mask2 m, Lanes2 a, Lanes2 b) {
    return reinterpret_cast<Lanes2>((reinterpret_cast<Mask2>(a) & m) | (reinterpret_cast<Mask2>(b) & ~m));
}
TRIBO_AVX2 inline Lanes4 where(Mask4 m, Lanes4 a, Lanes4 b) {
    return reinterpret_cast<Lanes4>((reinterpret_cast<Mask4>(a) & m) | (reinterpret_cast<Mask4>(b) & ~m));
}
TRIBO_AVX512 inline Lanes8 where(Mask8 m, Lanes8 a, Lanes8 b) {
    return reinterpret_cast<Lanes8>((reinterpret_cast<Mask8>(a) & m) | (reinterpret_cast<Mask8>(b) & ~m));
}
// A mask true in every lane.
template <class T> inline MaskOf<T> all_true() { return T{} == T{}; }

inline double abs(double x) { return std::fabs(x); }
template <class T> inline T abs(const T& x) {
    return where(x < 0.0, -x, x);  // -0.0 keeps its sign: only its square is used
}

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

// hypot(x, y) as glibc 2.35 and later computes it without fused multiply-adds (Debian 12's
// libm; sysdeps/ieee754/dbl-64/e_hypot.c): h = sqrt(ax^2 + ay^2) for ax >= ay, then one
// correction step h -= (t1 + t2) / (2 h), so that lanes give std::hypot's result bit for bit.
// Only the common range (2^-511 <= ay, ax <= 2^511, ay > 2^-54 ax; libm scales or returns
// ax + ay outside it): `ok` is false in the other lanes, whose caller must call std::hypot.
// x and y by reference: a Lanes8 by value outside an AVX-512 function draws GCC's -Wpsabi note.
template <class T> inline T hypot_common(const T& x_in, const T& y_in, MaskOf<T>& ok) {
    const T x = abs(x_in), y = abs(y_in);
    const MaskOf<T> y_larger = x < y;
    const T ax = where(y_larger, y, x), ay = where(y_larger, x, y);
    ok = 0x1p-511 <= ay && ax <= 0x1p+511 && 0x1p-54 * ax < ay;
    T h = sqrt(ax * ax + ay * ay);
    // h <= 2 ay: delta = h - ay, t1 = ax (2 delta - ax), t2 = (delta - 2 (ax - ay)) delta;
    // else:      delta = h - ax, t1 = 2 delta (ax - 2 ay), t2 = (4 delta - ay) ay + delta^2.
    const MaskOf<T> near = h <= 2.0 * ay;
    const T delta_near = h - ay, delta_far = h - ax;
    const T t_near = ax * (2.0 * delta_near - ax) + (delta_near - 2.0 * (ax - ay)) * delta_near;
    const T t_far = 2.0 * delta_far * (ax - 2.0 * ay) + ((4.0 * delta_far - ay) * ay + delta_far * delta_far);
    h = h - where(near, t_near, t_far) / (2.0 * h);
    return h;
}

// A 3-vector of lanes, a plain aggregate (constructors would cost the lane kernels register
// spills). A V3<double> converts to any 3-vector type with a constructor from three components
// (Eigen's Vector3d), and to_v3 reads one from any type with x(), y(), z(), so that the
// one-value code (T = double) takes and gives the caller's vectors without field-by-field copies.
template <class T> struct V3 {
    T x, y, z;
    template <class E>
        requires(!requires(const E& e) { e.x; }) && requires(T a) { E(a, a, a); }
    constexpr operator E() const { return E(x, y, z); }
};
template <class E> constexpr V3<double> to_v3(const E& e) { return {e.x(), e.y(), e.z()}; }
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
template <class T> inline V3<T> where(const MaskOf<T>& m, const V3<T>& a, const V3<T>& b) {
    return {where(m, a.x, b.x), where(m, a.y, b.y), where(m, a.z, b.z)};
}
template <class T> inline V3<T> zero_vector() { return {T{}, T{}, T{}}; }

}  // namespace tribo::numerics
