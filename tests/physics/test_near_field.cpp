// The fast evaluation of the near field (Eq. 22, Section 2.3) against its direct forms: the
// sources from the cell list against every particle, the field from shared terms against the
// one-loop sum, and the screening test that evaluates only the samples no bound settles against
// the dense sampling. Each comparison is exact (bit for bit): the fast forms keep the order of
// the sums and evaluate each sample they need with the same arithmetic.
#define BOOST_TEST_MODULE near_field
#include <boost/test/unit_test.hpp>

#include "dem/charging/near_field_sources.h"

#include <cmath>
#include <limits>
#include <numbers>
#include <random>

using namespace tribo;
using namespace tribo::charging;

namespace {

geometry::HelicoidBaffle baffle_of(double pitch_deg, double phi0 = 0.0) {
    geometry::HelicoidBaffleParams p;
    p.twist = pitch_deg * std::numbers::pi / 180.0;
    p.phi0 = phi0;
    return geometry::HelicoidBaffle(p);
}

// A point in the charger's tube (radius 9.5 mm) from 5 mm below the baffle to 15 mm above it.
Vec3 point_in_tube(std::mt19937_64& rng) {
    std::uniform_real_distribution<double> u(-1.0, 1.0), z(-5e-3, 60e-3);
    for (;;) {
        const double x = 9.5e-3 * u(rng), y = 9.5e-3 * u(rng);
        if (x * x + y * y <= 9.5e-3 * 9.5e-3) return Vec3(x, y, z(rng));
    }
}

}  // namespace

BOOST_AUTO_TEST_SUITE(near_field_sources)

BOOST_AUTO_TEST_CASE(cell_list_sources_and_fields_equal_the_all_particle_loop) {
    // Random configurations of up to 200 particles, a random subset active, with screening,
    // baffle images and tube images in every combination and three cutoffs (one below the
    // particle spacing, the paper's H/4 and one spanning the charger). For every active particle
    // and a random partner: the same sources as testing every particle, and the same field to
    // the last bit as near_field() over the active particles. Inactive slots carry NaN charges,
    // so reading one would show.
    std::mt19937_64 rng(28);
    const geometry::Tube tube(9.5e-3, -30e-3, 75e-3);
    long compared = 0, sources_seen = 0, screened_seen = 0;
    for (const double pitch : {270.0, 540.0}) {
        const geometry::BaffleStack baffle(baffle_of(pitch, 0.3).params());
        for (const int n : {6, 60, 200}) {
            for (int options = 0; options < 8; ++options) {
                NearFieldSettings s;
                s.baffle_screening = options & 1;
                s.baffle_images = options & 2;
                s.tube_images = options & 4;
                for (const double cutoff : {2e-3, 0.045 / 4.0, 0.1}) {
                    s.cutoff_m = cutoff;
                    std::vector<Vec3> positions(n);
                    std::vector<double> charges(n);
                    std::vector<int> active;
                    std::uniform_real_distribution<double> q(-2e-12, 2e-12), unit(0.0, 1.0);
                    for (int k = 0; k < n; ++k) {
                        positions[k] = point_in_tube(rng);
                        const bool on = unit(rng) < 0.8;
                        if (on) active.push_back(k);
                        charges[k] = !on ? std::numeric_limits<double>::quiet_NaN() : (unit(rng) < 0.1 ? 0.0 : q(rng));
                    }
                    // The direct form's inputs: the active particles only, in ascending slot.
                    std::vector<Vec3> pos_active;
                    std::vector<double> q_active;
                    for (int k : active) pos_active.push_back(positions[k]), q_active.push_back(charges[k]);
                    NearFieldSources sources(0);  // the cell list even for a handful of particles
                    sources.reset(positions, active, &baffle, &tube, s);
                    for (std::size_t a = 0; a < active.size(); ++a) {
                        const int self = active[a];
                        const std::size_t b = std::uniform_int_distribution<std::size_t>(0, active.size())(rng);
                        const int partner = b < active.size() ? active[b] : -1;
                        std::vector<int> near, brute;
                        sources.sources_near(positions[self], self, near);
                        for (int k : active)
                            if (k != self && (positions[k] - positions[self]).squaredNorm() <= cutoff * cutoff) brute.push_back(k);
                        BOOST_TEST(near == brute, boost::test_tools::per_element());
                        const Vec3 fast = near_field_sum(sources.terms_at(self), charges, partner);
                        const Vec3 direct = near_field(positions[self], pos_active, q_active, static_cast<int>(a),
                                                       b < active.size() ? static_cast<int>(b) : -1, &baffle, s, &tube);
                        BOOST_TEST(fast.x() == direct.x());
                        BOOST_TEST(fast.y() == direct.y());
                        BOOST_TEST(fast.z() == direct.z());
                        ++compared;
                        sources_seen += static_cast<long>(near.size());
                        for (const NearFieldTerm& t : sources.terms_at(self)) screened_seen += t.in_view ? 0 : 1;
                    }
                }
            }
        }
    }
    BOOST_TEST_MESSAGE(compared << " fields compared over " << sources_seen << " sources, " << screened_seen
                                << " of them hidden by the baffle");
    BOOST_TEST(screened_seen > 1000);  // the screening was exercised, not only open pairs
}

BOOST_AUTO_TEST_SUITE_END()

BOOST_AUTO_TEST_SUITE(screening_test)

namespace {
// Counts of the two answers and of disagreements between the fast and the dense test.
struct Tally {
    long segments = 0, crossing = 0, mismatches = 0;
    void add(const geometry::HelicoidBaffle& b, const Vec3& a, const Vec3& c) {
        const bool dense = segment_crosses_baffle_sampled(b, a, c);
        const bool fast = segment_crosses_baffle(b, a, c);
        const bool shared = segment_crosses_baffle(b, a, c, strip_angle(b, a));
        ++segments;
        crossing += dense ? 1 : 0;
        if (fast != dense || shared != dense) {
            if (mismatches == 0)
                BOOST_TEST_MESSAGE("first disagreement: a = " << a.transpose() << ", c = " << c.transpose() << ", dense "
                                                               << dense << ", fast " << fast);
            ++mismatches;
        }
    }
};
}  // namespace

BOOST_AUTO_TEST_CASE(bounded_sampling_gives_the_dense_answer_on_random_segments) {
    // Segments of up to 25 mm with ends anywhere in and around the baffle (above and below it
    // too), at four pitches, of every direction including vertical and horizontal ones, and
    // zero-length ones: the same answer as evaluating every sample.
    std::mt19937_64 rng(2803);
    std::uniform_real_distribution<double> u(-1.0, 1.0), len(0.0, 25e-3);
    for (const double pitch : {180.0, 270.0, 540.0, 1080.0}) {
        const geometry::HelicoidBaffle b = baffle_of(pitch, 0.7);
        Tally t;
        for (int k = 0; k < 100000; ++k) {
            const Vec3 a = point_in_tube(rng);
            Vec3 d(u(rng), u(rng), u(rng));
            if (k % 10 == 1) d.x() = d.y() = 0.0;  // vertical
            if (k % 10 == 2) d.z() = 0.0;          // horizontal
            const Vec3 c = k % 100 == 3 ? a : Vec3(a + len(rng) * d.normalized());
            t.add(b, a, c);
        }
        BOOST_TEST_MESSAGE(pitch << " deg: " << t.crossing << " of " << t.segments << " segments cross");
        BOOST_TEST(t.mismatches == 0);
        BOOST_TEST(t.crossing > t.segments / 10);  // both answers are well represented
        BOOST_TEST(t.crossing < t.segments * 9 / 10);
    }
}

BOOST_AUTO_TEST_CASE(bounded_sampling_gives_the_dense_answer_next_to_the_surface) {
    // The hard cases: segments in the tangent plane of the mid-surface, shifted off it by 1e-10 to
    // 1e-4 m to either side. On the concave side such a chord dips through the surface and back
    // (two crossings close together, which the dense samples may or may not see), on the other
    // side it grazes it; lengths from 0.01 to 10 mm, so that the dip spans from less than one
    // sample interval to many. The fast test must see exactly what the samples see.
    std::mt19937_64 rng(2804);
    std::uniform_real_distribution<double> unit(0.0, 1.0), u(-1.0, 1.0);
    for (const double pitch : {270.0, 540.0}) {
        const geometry::HelicoidBaffle b = baffle_of(pitch, 0.2);
        Tally t;
        for (int k = 0; k < 100000; ++k) {
            const double s = 9.5e-3 * u(rng), z = 45e-3 * unit(rng);
            const Vec3 X = b.point(s, z), N = b.face_normal(s, z);
            const double angle = std::numbers::pi * unit(rng);
            const Vec3 dir = std::cos(angle) * b.strip_direction(z) + std::sin(angle) * b.rise_direction(s, z);
            const double offset = (u(rng) < 0.0 ? -1.0 : 1.0) * std::pow(10.0, -10.0 + 6.0 * unit(rng));
            const double half = 0.5 * std::pow(10.0, -5.0 + 3.0 * unit(rng));
            const double before = half * (0.2 + 1.8 * unit(rng));  // the touching point off the middle too
            const Vec3 centre = X + offset * N;
            t.add(b, centre - before * dir, centre + half * dir);
        }
        BOOST_TEST_MESSAGE(pitch << " deg, tangent chords: " << t.crossing << " of " << t.segments << " cross");
        BOOST_TEST(t.mismatches == 0);
        BOOST_TEST(t.crossing > t.segments / 20);  // crossings and near misses both occur
        BOOST_TEST(t.crossing < t.segments * 19 / 20);
    }
}

BOOST_AUTO_TEST_SUITE_END()
