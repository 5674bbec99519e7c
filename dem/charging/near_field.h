#pragma once
// The near field of Eq. 22 with the paper's modified direct truncation (Section 2.3, Fig. 3):
// the Coulomb field of the particles within r_cutoff that the grounded baffle does not hide (the
// segment between the two centres does not cross it), plus the image charges of those particles
// in the baffle's local tangent plane. A particle's own charge and own image are never part of
// its near field (reading notes). Pure functions, SI units.
//
// The evaluation is split in two so that the geometry is computed once for every charge
// channel: near_field_terms gives, for each source within r_cutoff of x, the separations
// x - s and |x - s|^3 of the charge and its images and whether the baffle hides it;
// near_field_sum dots them with one channel's charges. The sum visits the sources in the
// order given (ascending index) and evaluates each term with the same arithmetic as
// point_charge_field, so the field is bit-identical to the one-loop form near_field.
#include "dem/geometry/baffle_stack.h"
#include "dem/geometry/helicoid_baffle.h"
#include "dem/geometry/tube.h"

#include <Eigen/Core>

#include <vector>

namespace tribo::charging {

using Vec3 = Eigen::Vector3d;

struct NearFieldSettings {
    bool enabled = true;
    double cutoff_m = 0.045 / 4.0;  // 1/4 of the baffle length (Section 2.3)
    bool baffle_screening = true;
    bool baffle_images = true;
    bool tube_images = false;  // images in the tube wall's local tangent plane (an option, off by default)
};

// x - s and |x - s|^3 [m, m^3] for a charge at s seen from x; coincident: no field.
struct Separation {
    Vec3 d = Vec3::Zero();
    double r3 = 0.0;
    bool coincident = true;
};
Separation separation(const Vec3& x, const Vec3& s);

// Coulomb field q (x - s) / (4 pi eps0 |x - s|^3) [V/m] of a point charge q [C] (Eq. 22).
Vec3 point_charge_field(const Separation& sep, double q);
Vec3 point_charge_field(const Vec3& x, const Vec3& s, double q);

// True if the segment a-b crosses the baffle's mid-surface within 0 <= z <= H, judged on
// samples: the sign of g(p) = p_x sin phi(z) - p_y cos phi(z) (zero on the helicoid) changes
// between two of n + 1 equally spaced samples, n such that the strip turns by less than 0.05 rad
// between samples. segment_crosses_baffle evaluates g at those samples only where a bound on
// |dg/dt| cannot prove that their sign is that of a sample already evaluated, and returns the same
// answer as segment_crosses_baffle_sampled, which evaluates every sample.
bool segment_crosses_baffle(const geometry::HelicoidBaffle& baffle, const Vec3& a, const Vec3& b);
bool segment_crosses_baffle_sampled(const geometry::HelicoidBaffle& baffle, const Vec3& a, const Vec3& b);

// sin and cos of the strip's angle phi(z) at the height of a: computed once for the screening
// tests of every segment from a (the same answer as without it).
struct StripAngle {
    double sin_phi = 0.0, cos_phi = 1.0;
};
StripAngle strip_angle(const geometry::HelicoidBaffle& baffle, const Vec3& a);
bool segment_crosses_baffle(const geometry::HelicoidBaffle& baffle, const Vec3& a, const Vec3& b, const StripAngle& at_a);

// A stack of segments: the segment a-b crosses ANY segment (each tested as above in its own
// frame; one segment: exactly the test above).
bool segment_crosses_baffle(const geometry::BaffleStack& baffle, const Vec3& a, const Vec3& b);

// Image of a charge at s in the tangent plane of the baffle's face nearest to it (of a stack:
// the nearest segment's face).
Vec3 baffle_image(const geometry::HelicoidBaffle& baffle, const Vec3& s);
Vec3 baffle_image(const geometry::BaffleStack& baffle, const Vec3& s);

// Image of a charge at s in the tangent plane of the tube wall nearest to it: s + 2 (R - rho) rho_hat.
Vec3 tube_image(const geometry::Tube& tube, const Vec3& s);

// One source k of the near field at x: the separations of its charge and images from x, and
// whether the baffle leaves its charge in view (its images always count).
struct NearFieldTerm {
    int source = -1;
    bool in_view = true;
    Separation charge, baffle_image, tube_image;
    bool has_baffle_image = false, has_tube_image = false;
};

// The terms at x of the sources `candidates` (indices into positions, ascending; skip_self left
// out) that lie within r_cutoff, into `terms` (replaced). The images of source k are images[k] and
// tube_images[k] when those are given, else computed here. baffle and tube may be null.
void near_field_terms(const Vec3& x, const std::vector<Vec3>& positions, const std::vector<int>& candidates,
                      int skip_self, const geometry::BaffleStack* baffle, const NearFieldSettings& s,
                      const geometry::Tube* tube, const std::vector<Vec3>* images,
                      const std::vector<Vec3>* tube_images, std::vector<NearFieldTerm>& terms);

// Eq. 22 from the terms, with charges[k] the charge of source k [C]: the charges in view except
// skip_partner's (whose field is E_ij, Eq. 21), and the images of all.
Vec3 near_field_sum(const std::vector<NearFieldTerm>& terms, const std::vector<double>& charges, int skip_partner);

// Near field at x: sources k (positions, charges) except skip_self and skip_partner (whose field
// is E_ij); images of all sources except skip_self. baffle and tube may be null. Every source is
// a candidate (the reference the cell list of near_field_sources.h is checked against).
Vec3 near_field(const Vec3& x, const std::vector<Vec3>& positions, const std::vector<double>& charges, int skip_self,
                int skip_partner, const geometry::BaffleStack* baffle, const NearFieldSettings& s,
                const geometry::Tube* tube = nullptr);

}  // namespace tribo::charging
