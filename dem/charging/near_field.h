#pragma once
// The near field of Eq. 22 with the paper's modified direct truncation (Section 2.3, Fig. 3):
// the Coulomb field of the particles within r_cutoff that the grounded baffle does not hide (the
// segment between the two centres does not cross it), plus the image charges of those particles
// in the baffle's local tangent plane. A particle's own charge and own image are never part of
// its near field (reading notes). Pure functions, SI units.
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

// Coulomb field at x of a point charge q at s: q (x - s) / (4 pi eps0 |x - s|^3) [V/m] (Eq. 22).
Vec3 point_charge_field(const Vec3& x, const Vec3& s, double q);

// True if the segment a-b crosses the baffle's mid-surface within 0 <= z <= H: the sign of
// g(p) = p_x sin phi(z) - p_y cos phi(z) (zero on the helicoid) changes along it. Sampled finely
// enough that the strip turns by less than 0.05 rad between samples.
bool segment_crosses_baffle(const geometry::HelicoidBaffle& baffle, const Vec3& a, const Vec3& b);

// Image of a charge at s in the tangent plane of the baffle's face nearest to it.
Vec3 baffle_image(const geometry::HelicoidBaffle& baffle, const Vec3& s);

// Image of a charge at s in the tangent plane of the tube wall nearest to it: s + 2 (R - rho) rho_hat.
Vec3 tube_image(const geometry::Tube& tube, const Vec3& s);

// Near field at x: sources k (positions, charges) except skip_self and skip_partner (whose field
// is E_ij); images of all sources except skip_self. baffle and tube may be null.
Vec3 near_field(const Vec3& x, const std::vector<Vec3>& positions, const std::vector<double>& charges, int skip_self,
                int skip_partner, const geometry::HelicoidBaffle* baffle, const NearFieldSettings& s,
                const geometry::Tube* tube = nullptr);

}  // namespace tribo::charging
