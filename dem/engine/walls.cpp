#include "dem/engine/walls.h"

#include <algorithm>
#include <cmath>

namespace tribo::engine {

WallQuery query_tube(const geometry::Tube& tube, const Vec3& p) {
    const geometry::TubeClosestPoint c = tube.closest_point(p);
    return {c.surface_distance, c.point, c.normal, static_cast<int>(c.part), true};
}

WallQuery WallSet::query(int w, const Vec3& p, double horizon) const {
    int index = w;
    if (tube) {
        if (index == 0) return query_tube(*tube, p);
        --index;
    }
    if (index < static_cast<int>(planes.size())) {
        const geometry::Plane& pl = planes[index];
        const double s = pl.signed_distance(p);
        return {s, Vec3(p - s * pl.normal()), pl.normal(), 0, true};
    }
    if (baffle_mesh) return query_baffle_mesh(p, horizon);
    // The baffle: the solid is within t/2 of the mid-surface, so its surface lies t/2 closer.
    const double half_t = 0.5 * baffle->thickness();
    const geometry::BaffleClosestPoint c = baffle->closest_point(p, horizon + half_t);
    const bool exact = c.distance <= horizon + half_t;
    return {exact ? c.distance - half_t : horizon, Vec3(c.point + half_t * c.normal), c.normal,
            static_cast<int>(c.part), exact};
}

WallQuery WallSet::query_baffle_mesh(const Vec3& p, double horizon) const {
    // The mesh's nearest point; its normal is the direction from there to the centre, as for
    // LIGGGHTS' face, edge and corner contacts alike (the face normal where the point is inside a face).
    const geometry::MeshPoint mp = baffle_mesh->nearest(p);
    const double reach = std::min(horizon, baffle_mesh->horizon());
    if (!(mp.distance <= reach) || mp.distance <= 0.0) return {reach, p, Vec3::UnitZ(), 0, false};
    // Only a contact needs the part, and a contact is within the largest radius, half the mesh's
    // horizon (run::baffle_mesh_distance); the helicoid names it, as for the exact surface.
    const int part = mp.distance <= 0.5 * baffle_mesh->horizon() ? static_cast<int>(baffle->closest_point(p).part) : 0;
    return {mp.distance, mp.point, Vec3((p - mp.point) / mp.distance), part, true};
}

std::string WallSet::part_name(int w, int part) const {
    int index = w;
    if (tube) {
        if (index == 0) return part == static_cast<int>(geometry::TubePart::Wall) ? "tube" : "tube-rim";
        --index;
    }
    if (index < static_cast<int>(planes.size())) return "plane" + std::to_string(index);
    std::string name = std::string("baffle-") + geometry::to_string(static_cast<geometry::BafflePart>(part));
    for (char& ch : name)
        if (ch == ' ') ch = '-';
    return name;
}

int WallSet::curvature_class(int w, int part) const {
    if (tube && w == 0) return part == static_cast<int>(geometry::TubePart::Wall) ? concave_tube : flat;
    if (is_baffle(w)) return part == static_cast<int>(geometry::BafflePart::Face) ? flat : convex_edge;
    return flat;
}

}  // namespace tribo::engine
