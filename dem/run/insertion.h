#pragma once
// Where and when the particles of a charger run enter (the case's [feed], model/dem_case.h).
// Pure: positions and velocities are drawn from the run's GSL generator (seeded from the case's
// seed); whether a place is free is asked of the caller (the engine's overlap query), so that the
// run stays the only owner of the engine and these functions can be tested on their own.
//
// plane (a stream, after LIGGGHTS insert/stream): particle k is due at t = k / rate. It is first
//   tried at the inlet plane exactly as before this file existed (50 centres uniform over the
//   disc of radius R - r - 1 nm at z_inlet). Only when all 50 fail is it placed in the slab
//   z_inlet .. min(z_inlet + h, z_top - r) extruded upwards from the plane (h = stream_height,
//   default the whole collar), with up to 200 centres uniform over that cylinder; if those fail
//   too, it waits for the next step (a delayed insertion). Honesty of the fallback: a particle
//   found in the slab is one that, in a real stream, entered the inlet's cross-section earlier
//   and higher up; it reaches the plane up to h / v_inlet later than due (less under gravity), so
//   the mean flux over the feed is the rate while the arrival times at the plane are smeared over
//   that interval, and its residence time (from t_insert, its time in the slab) includes the fall
//   through the slab. A run whose plane always has room (the 46/s runs of the paper) never uses the
//   slab; a saturated plane (1500/s at 0.08 m/s would need a solid fraction above 1 in one layer)
//   does not hold the feed back.
// region (the PFC / LIGGGHTS habit of generating the sample, then releasing it): every particle
//   is generated at t = 0 without overlap by random sequential addition in the cylinder of radius
//   R above the baffle, from z = baffle top + r_max to the collar top, largest spheres first;
//   released from rest. The collar is extended upwards (charger_setup.cpp) when the sample does
//   not fit that cylinder at the case's region_solid_fraction phi, to the height
//   H = sum_s N_s (4/3 pi r_s^3) / (phi pi (R - r_s)^2) (each species' solid volume against the
//   cylinder its centres can reach).
// holdup: a particle is due whenever fewer than target_holdup are inside, until the sample is
//   used up; placed as in plane (plane, then slab, else it waits).
// Lateral spread: with inlet_lateral_speed_m_s = sigma > 0 each horizontal velocity component of
//   a plane/slab particle is drawn from N(0, sigma^2) after its place; sigma = 0 draws nothing.
#include "model/dem_case.h"

#include <Eigen/Core>
#include <gsl/gsl_rng.h>

#include <functional>
#include <optional>
#include <vector>

namespace tribo::run {

// The inlet disc and the slab above it [m].
struct InletGeometry {
    double tube_radius = 0.0;
    double z_inlet = 0.0;
    double z_top = 0.0;          // top of the collar
    double stream_height = 0.0;  // slab height above the plane; 0: the plane only
};

// True if a sphere of the particle's radius centred at x would overlap a particle or a wall.
using IsOccupied = std::function<bool(const Eigen::Vector3d& x)>;

inline constexpr int plane_attempts = 50;   // draws at the plane (the count the feed always had)
inline constexpr int slab_attempts = 200;   // draws in the slab once the plane is full
inline constexpr double wall_clearance_m = 1e-9;  // centres this far inside R - r: never touching the tube

// Uniform by area over the disc of radius `radius`: rho = radius sqrt(u1), theta = 2 pi u2.
Eigen::Vector2d uniform_in_disc(gsl_rng* rng, double radius);

// The place of a due stream particle of radius r (plane, then slab), or none if both are full.
std::optional<Eigen::Vector3d> place_stream_particle(gsl_rng* rng, const InletGeometry& g, double r,
                                                     const IsOccupied& occupied);

// The velocity of a stream particle: (N(0, s^2), N(0, s^2), -inlet_speed), s = the lateral spread;
// exactly (0, 0, -inlet_speed) without a draw when s = 0.
Eigen::Vector3d inlet_velocity(gsl_rng* rng, const model::FeedSpec& feed);

// Whether the next particle (index `next` of the feed order) is due at time t with `inside`
// particles in the charger. Region mode inserts everything before the first step: never due.
bool particle_due(const model::FeedSpec& feed, int next, double t_s, int inside);

// The region mode's cylinder for the centres' bounds [m].
struct Region {
    double radius = 0.0;    // the tube's inner radius
    double z_bottom = 0.0;  // lowest sphere surface (baffle top + largest radius)
    double z_top = 0.0;     // highest sphere surface (the collar top, or the extended collar)
};
// The region a case needs: its bottom above the baffle, its top the collar's or the height H above.
Region region_of(const model::DemCase& c);

// Random sequential addition of spheres of the given radii (index = particle id) in the region:
// largest first, each at the first of up to `attempts` uniform draws that overlaps nothing
// placed before. Throws std::runtime_error naming the particle if one finds no place.
std::vector<Eigen::Vector3d> fill_region(gsl_rng* rng, const std::vector<double>& radii, const Region& region,
                                         int attempts = 100000);

}  // namespace tribo::run
