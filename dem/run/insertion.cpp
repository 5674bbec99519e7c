#include "dem/run/insertion.h"

#include <fmt/format.h>
#include <gsl/gsl_randist.h>

#include <algorithm>
#include <cmath>
#include <numbers>
#include <numeric>
#include <stdexcept>

namespace tribo::run {

Eigen::Vector2d uniform_in_disc(gsl_rng* rng, double radius) {
    // Area-uniform: P(rho < s) = s^2 / radius^2, so rho = radius sqrt(u) (inverse transform).
    const double rho = radius * std::sqrt(gsl_rng_uniform(rng));
    const double theta = 2.0 * std::numbers::pi * gsl_rng_uniform(rng);
    return {rho * std::cos(theta), rho * std::sin(theta)};
}

std::optional<Eigen::Vector3d> place_stream_particle(gsl_rng* rng, const InletGeometry& g, double r,
                                                     const IsOccupied& occupied) {
    const double free_radius = g.tube_radius - r - wall_clearance_m;
    // The plane first, with the draws the feed always made (bit-identity of unsaturated runs).
    for (int attempt = 0; attempt < plane_attempts; ++attempt) {
        const Eigen::Vector2d xy = uniform_in_disc(rng, free_radius);
        const Eigen::Vector3d x(xy.x(), xy.y(), g.z_inlet);
        if (!occupied(x)) return x;
    }
    // Then the slab above it, the centre at most z_top - r (inside the collar).
    const double z_high = std::min(g.z_inlet + g.stream_height, g.z_top - r);
    if (!(z_high > g.z_inlet)) return std::nullopt;
    for (int attempt = 0; attempt < slab_attempts; ++attempt) {
        const Eigen::Vector2d xy = uniform_in_disc(rng, free_radius);
        const double z = g.z_inlet + (z_high - g.z_inlet) * gsl_rng_uniform(rng);
        const Eigen::Vector3d x(xy.x(), xy.y(), z);
        if (!occupied(x)) return x;
    }
    return std::nullopt;
}

Eigen::Vector3d inlet_velocity(gsl_rng* rng, const model::FeedSpec& feed) {
    const double s = feed.inlet_lateral_speed_m_s;
    if (!(s > 0.0)) return {0.0, 0.0, -feed.inlet_speed_m_s};  // no draw: the stream of before
    const double vx = gsl_ran_gaussian(rng, s);
    const double vy = gsl_ran_gaussian(rng, s);
    return {vx, vy, -feed.inlet_speed_m_s};
}

bool particle_due(const model::FeedSpec& feed, int next, double t_s, int inside) {
    switch (feed.mode) {
        case model::FeedMode::plane: return t_s + 1e-12 >= next / feed.rate_per_s;  // k due at k / rate
        case model::FeedMode::holdup: return inside < feed.target_holdup;
        case model::FeedMode::region: return false;
    }
    return false;
}

Region region_of(const model::DemCase& c) {
    const model::ChargerSpec& ch = c.charger;
    Region g;
    g.radius = ch.tube_inner_diameter_m / 2;
    // Height at which each species fills the cylinder its centres can reach (radius R - r_s, the
    // tube wall excludes the rest) at the solid fraction phi:
    //   H = sum_s N_s (4/3) pi r_s^3 / (phi pi (R - r_s)^2).
    // Measured against R - r_s, not R, so that large spheres in a narrow tube (whose random
    // packing the wall limits most) get the room they need.
    double r_max = 0.0, needed = 0.0;
    for (const model::SpeciesSpec& s : c.species) {
        r_max = std::max(r_max, s.radius_m);
        const double reach = g.radius - s.radius_m;
        needed += static_cast<double>(s.count) * 4.0 / 3.0 * std::numbers::pi * std::pow(s.radius_m, 3) /
                  (c.feed.region_solid_fraction * std::numbers::pi * reach * reach);
    }
    g.z_bottom = ch.baffle_height_m + r_max;  // one largest radius of air above the baffle's top edge
    const double collar_top = ch.baffle_height_m + ch.inlet_height_above_baffle_m + ch.collar_height_above_inlet_m;
    g.z_top = std::max({collar_top, g.z_bottom + needed, g.z_bottom + 2.0 * r_max});
    return g;
}

std::vector<Eigen::Vector3d> fill_region(gsl_rng* rng, const std::vector<double>& radii, const Region& region,
                                         int attempts) {
    const int n = static_cast<int>(radii.size());
    std::vector<Eigen::Vector3d> x(n, Eigen::Vector3d::Zero());
    if (n == 0) return x;
    const double r_max = *std::max_element(radii.begin(), radii.end());
    // A cell grid of edge 2 r_max: any overlapping pair lies in the same or adjacent cells.
    const double cell = 2.0 * r_max;
    const int nxy = std::max(1, static_cast<int>(std::ceil(2.0 * region.radius / cell)));
    const int nz = std::max(1, static_cast<int>(std::ceil((region.z_top - region.z_bottom) / cell)));
    std::vector<std::vector<int>> grid(static_cast<std::size_t>(nxy) * nxy * nz);
    auto index = [&](int i, int j, int k) { return (static_cast<std::size_t>(k) * nxy + j) * nxy + i; };
    auto cell_of = [&](double v, double lo, int count) { return std::clamp(static_cast<int>((v - lo) / cell), 0, count - 1); };

    std::vector<int> by_size(n);
    std::iota(by_size.begin(), by_size.end(), 0);
    std::stable_sort(by_size.begin(), by_size.end(), [&](int a, int b) { return radii[a] > radii[b]; });
    for (int id : by_size) {
        const double r = radii[id];
        const double free_radius = region.radius - r - wall_clearance_m;
        const double z_lo = region.z_bottom + r, z_hi = region.z_top - r;
        if (!(free_radius > 0.0 && z_hi >= z_lo))
            throw std::runtime_error(fmt::format("region fill: a sphere of radius {} mm does not fit the region", r * 1e3));
        bool placed = false;
        for (int attempt = 0; attempt < attempts && !placed; ++attempt) {
            const Eigen::Vector2d xy = uniform_in_disc(rng, free_radius);
            const Eigen::Vector3d p(xy.x(), xy.y(), z_lo + (z_hi - z_lo) * gsl_rng_uniform(rng));
            const int ci = cell_of(p.x(), -region.radius, nxy), cj = cell_of(p.y(), -region.radius, nxy);
            const int ck = cell_of(p.z(), region.z_bottom, nz);
            bool free = true;
            for (int k = std::max(0, ck - 1); k <= std::min(nz - 1, ck + 1) && free; ++k)
                for (int j = std::max(0, cj - 1); j <= std::min(nxy - 1, cj + 1) && free; ++j)
                    for (int i = std::max(0, ci - 1); i <= std::min(nxy - 1, ci + 1) && free; ++i)
                        for (int other : grid[index(i, j, k)]) {
                            const double reach = r + radii[other];
                            if ((x[other] - p).squaredNorm() < reach * reach) {
                                free = false;
                                break;
                            }
                        }
            if (!free) continue;
            x[id] = p;
            grid[index(ci, cj, ck)].push_back(id);
            placed = true;
        }
        if (!placed)
            throw std::runtime_error(fmt::format(
                "region fill: particle {} (radius {} mm) found no free place in {} attempts in z = {:.2f}..{:.2f} mm; lower "
                "feed.region_solid_fraction (the region grows to hold the sample)",
                id, r * 1e3, attempts, region.z_bottom * 1e3, region.z_top * 1e3));
    }
    return x;
}

}  // namespace tribo::run
