#pragma once
// A species: one material and one radius (MercuryDPM's idea: parameters live with the species).
#include <string>

namespace tribo::model {

struct Species {
    std::string name;      // e.g. "PTFE-1.59"
    std::string material;  // a name of the materials file
    double radius_m = 0.0;
    double mass_kg = 0.0;
    double inertia_kg_m2 = 0.0;  // (2/5) m r^2
};

}  // namespace tribo::model
