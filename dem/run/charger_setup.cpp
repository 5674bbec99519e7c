#include "dem/run/charger_setup.h"

#include "dem/run/insertion.h"

#include <algorithm>
#include <cmath>
#include <numbers>

namespace tribo::run {

ChargerModel build_charger(const model::DemCase& c, const input::MaterialLibrary& lib) {
    ChargerModel m;
    const model::Material& wall = lib.material(c.charger.wall_material);
    for (const model::SpeciesSpec& s : c.species) {
        const model::Material& mat = lib.material(s.material);
        model::Species sp;
        sp.name = s.name;
        sp.material = s.material;
        sp.radius_m = s.radius_m;
        sp.mass_kg = contact::sphere_mass(s.radius_m, mat.density_kg_m3);
        sp.inertia_kg_m2 = contact::sphere_inertia(sp.mass_kg, s.radius_m);
        m.species.push_back(sp);
        m.species_material.push_back(mat);
    }
    const std::size_t n = c.species.size();
    m.pair_table.resize(n * n);
    for (std::size_t i = 0; i < n; ++i) {
        const auto& si = c.species[i];
        const auto pw = lib.pair(si.material, c.charger.wall_material);
        m.wall_table.push_back(contact::particle_wall(lib.material(si.material), si.radius_m, wall, pw.friction, pw.restitution));
        for (std::size_t j = 0; j < n; ++j) {
            const auto& sj = c.species[j];
            const auto pp = lib.pair(si.material, sj.material);
            m.pair_table[i * n + j] = contact::particle_pair(lib.material(si.material), si.radius_m,
                                                             lib.material(sj.material), sj.radius_m, pp.friction,
                                                             pp.restitution);
        }
    }
    const model::ChargerSpec& ch = c.charger;
    if (c.contact.wall_curvature == "curved") {
        // Three classes (engine::WallSet::CurvatureClass): flat, the concave tube, the convex edges.
        const double R_tube = ch.tube_inner_diameter_m / 2, R_edge = ch.baffle_thickness_m / 2;
        for (double R : {-R_tube, R_edge})
            for (std::size_t i = 0; i < n; ++i) {
                const auto& si = c.species[i];
                const auto pw = lib.pair(si.material, c.charger.wall_material);
                m.wall_table.push_back(contact::particle_curved_wall(lib.material(si.material), si.radius_m, wall, pw.friction,
                                                                     pw.restitution, R));
            }
    }
    m.tube_radius = ch.tube_inner_diameter_m / 2;
    m.z_inlet = ch.baffle_height_m + ch.inlet_height_above_baffle_m;
    m.z_top = m.z_inlet + ch.collar_height_above_inlet_m;
    // The region feed generates the sample inside the collar; a collar too short for it at the
    // stated solid fraction is extended upwards (insertion.h).
    if (c.feed.mode == model::FeedMode::region) m.z_top = std::max(m.z_top, region_of(c).z_top);
    // The tube runs on below the lowest segment, whose bottom edge is at -(N - 1)(H + g)
    // (dem/geometry/baffle_stack.h): the exit plane follows the stack, the inlet stays above its top.
    const int n_seg = ch.baffle_segments;
    m.z_exit = n_seg == 1 ? -ch.tube_length_below_baffle_m
                          : -(n_seg - 1) * (ch.baffle_height_m + ch.segment_gap_m) - ch.tube_length_below_baffle_m;
    m.walls.tube.emplace(m.tube_radius, m.z_exit, m.z_top);  // tube and collar: one aluminium cylinder
    if (ch.baffle) {
        geometry::HelicoidBaffleParams b;
        b.twist = ch.pitch_angle_deg * std::numbers::pi / 180.0;
        b.radius = m.tube_radius;
        b.height = ch.baffle_height_m;
        b.thickness = ch.baffle_thickness_m;
        if (n_seg == 1) {
            m.walls.baffle.emplace(b);
        } else {
            geometry::BaffleStackParams stack;
            stack.segment = b;
            stack.segments = n_seg;
            stack.segment_angle = ch.segment_angle_deg * std::numbers::pi / 180.0;
            stack.gap = ch.segment_gap_m;
            m.walls.baffle.emplace(stack);
        }
        if (ch.baffle_surface == "mesh") m.walls.baffle_mesh = baffle_mesh_distance(m, ch);
    }
    return m;
}

geometry::BaffleMeshOptions baffle_mesh_options(const model::ChargerSpec& ch) {
    geometry::BaffleMeshOptions o;
    o.angle_step_deg = ch.baffle_mesh_step_deg;
    o.edge_step_deg = 30.0;  // the rounded edges: finer steps change no booked area measured (docs/performance.md)
    return o;
}

geometry::TriangleMesh baffle_mesh_of(const ChargerModel& m, const model::ChargerSpec& ch) {
    return geometry::mesh_baffle_stack(*m.walls.baffle, baffle_mesh_options(ch));
}

std::shared_ptr<const geometry::MeshDistance> baffle_mesh_distance(const ChargerModel& m, const model::ChargerSpec& ch) {
    double r_max = 0.0;
    for (const model::Species& s : m.species) r_max = std::max(r_max, s.radius_m);
    return std::make_shared<const geometry::MeshDistance>(baffle_mesh_of(m, ch), 2.0 * r_max);
}

}  // namespace tribo::run
