#pragma once
// From a case to the things an Engine needs: species, pair tables (Eqs. 3, 4, 8, 10 per pair of
// species and per species on the wall) and the charger's walls. The time step is chosen by the
// caller (verify/time_step.h) and handed to the run: the DEM never calls its oracle.
#include "dem/engine/engine.h"
#include "dem/geometry/baffle_mesh.h"
#include "input/material_library.h"
#include "model/dem_case.h"

#include <string>

namespace tribo::run {

struct ChargerModel {
    std::vector<model::Species> species;
    std::vector<model::Material> species_material;  // [si]
    std::vector<contact::PairParameters> pair_table;  // [si * n + sj]
    std::vector<contact::PairParameters> wall_table;  // [si]; [c * n + si] with curved walls (engine.h)
    engine::WallSet walls;
    double tube_radius = 0.0;
    double z_inlet = 0.0;   // insertion height of the centres [m]
    double z_exit = 0.0;    // a particle has left once z + r < z_exit (the tube's open bottom) [m]
    double z_top = 0.0;     // top of the collar [m] (raised for a region feed that needs it, insertion.h)
};

// With charger.baffle_surface = "mesh", walls.baffle_mesh is the baffle's mesh (baffle_mesh_of).
ChargerModel build_charger(const model::DemCase& c, const input::MaterialLibrary& lib);

// The baffle's triangle mesh (all its segments) at charger.baffle_mesh_step_deg (slices and face segments) and 30-degree
// steps round its rounded edges: the one the LIGGGHTS engine gives LIGGGHTS, and the contact surface
// of ours with baffle_surface = "mesh".
geometry::BaffleMeshOptions baffle_mesh_options(const model::ChargerSpec& ch);
geometry::TriangleMesh baffle_mesh_of(const ChargerModel& m, const model::ChargerSpec& ch);
// The distance structure on it for spheres up to the largest radius of the case (its horizon
// is twice that: a wall query beyond the horizon needs only a lower bound).
std::shared_ptr<const geometry::MeshDistance> baffle_mesh_distance(const ChargerModel& m, const model::ChargerSpec& ch);

}  // namespace tribo::run
