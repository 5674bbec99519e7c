#pragma once
// A case turned into the LIGGGHTS 3.8 input commands of the same charger: the
// species and the wall material as atom types, the pair tables, the tube as a primitive
// cylinder, the baffle as a triangle mesh of our helicoid, gravity, the time step and the
// neighbour skin of our engine. Pure (no LIGGGHTS header): the program builds the commands and
// checks them before any LIGGGHTS call, since LIGGGHTS ends the process on an input error.
//
// The contact model: `pair_style gran model hertz tangential history` is Eqs. 1-10 of the
// paper term by term: k_n = 4/3 Y* sqrt(r* delta) (Eq. 2), S_t = 8 G* sqrt(r* delta) (Eq. 6),
// the dashpots 2 sqrt(5/6) beta sqrt(S m*) with beta = ln e / sqrt(ln^2 e + pi^2) (Eqs. 7, 9),
// Y* and G* from per-type Y and nu as Eqs. 4 and 10, and Coulomb's limit (Eq. 5), over which the
// shear dashpot is cut (our while_sticking reading). What it cannot express is refused
// (check_liggghts_case), never replaced.
#include "dem/run/charger_setup.h"
#include "input/material_library.h"
#include "model/dem_case.h"

#include <string>
#include <vector>

namespace tribo::liggghts {

// Refuses (InputError naming the file and the key) what the LIGGGHTS path cannot express:
// the near field and electrostatic forces (not carried across ranks), the shear-dashpot
// readings other than while_sticking, curved walls (LIGGGHTS' walls take r* = r), rigid
// materials (LIGGGHTS needs a finite modulus).
void check_liggghts_case(const model::DemCase& c, const input::MaterialLibrary& lib);

struct DeckInput {
    double dt_s = 0.0;
    double skin_m = 0.0;            // neighbour skin (our engine's: half the smallest radius)
    std::string baffle_stl;         // path of the baffle mesh file (written by the caller), if a baffle
    int channels = 0;               // charge channels held per atom
    int wall_properties = 0;        // per-atom doubles of the wall bookkeeping
};

struct Deck {
    std::vector<std::string> commands;
    int wall_type = 0;   // LIGGGHTS atom type of the walls' material (species s is type s + 1)
    double z_low = 0.0;  // the box's bottom [m]: a particle below is lost (it has long left)
};

Deck build_deck(const model::DemCase& c, const run::ChargerModel& m, const input::MaterialLibrary& lib,
                const DeckInput& in);

// A particle more than this above the collar's top has escaped (our engine: 0.1 m; here the box
// ends there, so that the ranks share the charger rather than the empty space above it) [m].
inline constexpr double escape_margin_m = 0.02;

// Names of the per-atom properties the deck declares (fix property/atom).
inline constexpr const char* charge_property = "tribo_q";  // [channels] q, then id, exited flag
inline constexpr const char* wall_property = "tribo_w";    // wall bookkeeping, then particle stats

}  // namespace tribo::liggghts
