#include "dem/engine/pair_scan.h"

#include "dem/contact/lane_math.h"

#if defined(__x86_64__) || defined(__i386__)
#include <immintrin.h>
#endif

namespace tribo::engine {

namespace {

static_assert(sizeof(SphereCentre) == 4 * sizeof(double));

// Pair k's entry at booked[nb]: kept (nb advances) if the spheres overlap or the pair has a
// contact state; written either way, without a branch on the overlap (about half the pairs
// overlap, unpredictably).
inline void take(int* booked, int& nb, int k, bool overlaps, bool has_state) {
    booked[nb] = overlaps ? k : -1 - k;
    nb += overlaps | has_state;
}

// Overlap as the contact kernels see it: |d|^2 = dx^2 + dy^2 + dz^2 (left to right) below
// (r_i + r_j)^2; NaN counts as overlapping, as !(a >= b) does.
std::size_t scan_scalar(const PairIndex* pairs, std::size_t k, std::size_t n_pairs, const SphereCentre* centre,
                        int* booked, int capacity, int& nb) {
    for (; k < n_pairs && nb < capacity; ++k) {
        const SphereCentre& ci = centre[pairs[k].i];
        const SphereCentre& cj = centre[pairs[k].j];
        const double dx = ci.position.x() - cj.position.x(), dy = ci.position.y() - cj.position.y(),
                     dz = ci.position.z() - cj.position.z();
        const double reach = ci.radius + cj.radius;
        const bool overlaps = !(dx * dx + dy * dy + dz * dz >= reach * reach);
        take(booked, nb, static_cast<int>(k), overlaps, pairs[k].state >= 0);
    }
    return k;
}

#if defined(__x86_64__) || defined(__i386__)
// Rows (x y z r) of four centres into x, y, z, r lanes.
TRIBO_AVX2 inline void load_centres(const SphereCentre* c0, const SphereCentre* c1, const SphereCentre* c2,
                                    const SphereCentre* c3, contact::Lanes4 out[4]) {
    contact::transpose4(c0->position.data(), c1->position.data(), c2->position.data(), c3->position.data(), out);
}

// The same entries four pairs at a time (the same IEEE operations in the same order per lane).
TRIBO_AVX2 std::size_t scan_avx2(const PairIndex* pairs, std::size_t k, std::size_t n_pairs, const SphereCentre* centre,
                                 int* booked, int capacity, int& nb) {
    int taken = nb;
    for (; k + 4 <= n_pairs && taken + 4 <= capacity; k += 4) {
        const PairIndex* p = pairs + k;
        contact::Lanes4 ci[4], cj[4];
        load_centres(&centre[p[0].i], &centre[p[1].i], &centre[p[2].i], &centre[p[3].i], ci);
        load_centres(&centre[p[0].j], &centre[p[1].j], &centre[p[2].j], &centre[p[3].j], cj);
        const __m256d dx = _mm256_sub_pd(ci[0], cj[0]), dy = _mm256_sub_pd(ci[1], cj[1]), dz = _mm256_sub_pd(ci[2], cj[2]);
        const __m256d d2 = _mm256_add_pd(_mm256_add_pd(_mm256_mul_pd(dx, dx), _mm256_mul_pd(dy, dy)), _mm256_mul_pd(dz, dz));
        const __m256d reach = _mm256_add_pd(ci[3], cj[3]);
        const int overlap_bits = _mm256_movemask_pd(_mm256_cmp_pd(d2, _mm256_mul_pd(reach, reach), _CMP_NGE_UQ));
        for (int l = 0; l < 4; ++l)
            take(booked, taken, static_cast<int>(k) + l, (overlap_bits >> l) & 1, p[l].state >= 0);
    }
    nb = taken;
    return scan_scalar(pairs, k, n_pairs, centre, booked, capacity, nb);
}
#endif

}  // namespace

std::size_t scan_pairs(const PairIndex* pairs, std::size_t k, std::size_t n_pairs, const SphereCentre* centre,
                       int* booked, int capacity, int& nb, int lanes) {
#if defined(__x86_64__) || defined(__i386__)
    if (lanes >= 4) return scan_avx2(pairs, k, n_pairs, centre, booked, capacity, nb);
#endif
    (void)lanes;
    return scan_scalar(pairs, k, n_pairs, centre, booked, capacity, nb);
}

}  // namespace tribo::engine
