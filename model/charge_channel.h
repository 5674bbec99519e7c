#pragma once
// The charging parameters of one set (the paper's min, avg or max; Tables 3-6) per species and per
// pair of species, in SI units. Plain data: the DEM's charge tracker and the population balance
// both run on it.
#include <string>
#include <vector>

namespace tribo::model {

struct SpeciesCharging {
    double kappa_pw = 0.0;       // kappa_c,PW (Eq. 16) [-]
    double sigma_sat_pw = 0.0;   // eps0 Gamma_PW (Eq. 13) [C/m^2]
    double kappa_pp_self = 0.0;  // kappa_c,PP between two particles of this species (Eq. 18) [-]
    double initial_charge = 0.0; // q0 per particle [C]
};

struct PairCharging {
    double kappa_pp = 0.0;    // kappa_c,PP (Eq. 17) [-]
    double eps0_gamma = 0.0;  // eps0 Gamma_ab of species a relative to b (Eq. 14) [C/m^2]
};

struct ChargeChannel {
    std::string name;                     // "min", "avg", "max"
    std::vector<SpeciesCharging> species; // [s]
    std::vector<PairCharging> pairs;      // [a * n + b]; a == b is ignored (kappa_pp_self, Gamma = 0)
};

}  // namespace tribo::model
