#pragma once
// Particle state in slots (structure of arrays). A slot keeps its index for the particle's whole
// stay, so contact histories can refer to slots; freed slots are reused by later insertions.
#include "dem/engine/contact_event.h"
#include "dem/engine/verlet.h"

#include <vector>

namespace tribo::engine {

struct ParticleStats {
    int id = -1;
    int species = -1;
    double t_insert = 0.0, t_exit = -1.0;  // [s]; t_exit < 0 while inside
    int n_wall_contacts = 0, n_particle_contacts = 0;
    double area_wall = 0.0, area_particle = 0.0;  // accumulated dA [m^2]
    double max_impact_speed = 0.0;                // [m/s]
};

struct ParticleStore {
    std::vector<SphereMotion> motion;
    std::vector<Vec3> force, torque;
    std::vector<int> species;
    std::vector<double> radius, inv_mass, inv_inertia;
    std::vector<Vec3> weight;                   // m g [N], from the insertion (each step's first force)
    std::vector<Vec3> position_at_build;        // for the neighbour-list skin test
    // Per slot and wall, flattened [slot * walls + w]: the contact state, and where the wall was
    // last found clear of the sphere and by how much (clearance <= 0: query at the next step;
    // always so while touching). The checks are apart from the states so that the scan for
    // walls to query reads 32 bytes per slot and wall.
    struct WallCheck {
        Vec3 position;            // centre at the last query [m]
        double clearance = -1.0;  // free distance then [m]
    };
    std::vector<ContactState> wall_contact;
    std::vector<WallCheck> wall_check;
    std::vector<ParticleStats> stats;
    std::vector<int> contacts_now;              // contacts touching now
    std::vector<char> active;
    std::vector<int> active_slots;              // ascending slot order (deterministic loops)
    std::vector<int> free_slots;

    int size() const { return static_cast<int>(motion.size()); }
};

}  // namespace tribo::engine
