#pragma once
// The per-atom properties the deck declares (deck.h), found by their fix id.
#include "fix_property_atom.h"
#include "lammps.h"
#include "modify.h"

#include <stdexcept>
#include <string>

namespace tribo::liggghts {

// Throws std::logic_error if the deck did not declare it (a programming error, not bad input).
inline LAMMPS_NS::FixPropertyAtom* property_fix(LAMMPS_NS::LAMMPS* lmp, const char* id) {
    const int k = lmp->modify->find_fix(id);
    auto* f = k >= 0 ? dynamic_cast<LAMMPS_NS::FixPropertyAtom*>(lmp->modify->fix[k]) : nullptr;
    if (!f) throw std::logic_error(std::string("LIGGGHTS deck: no fix property/atom ") + id);
    return f;
}

}  // namespace tribo::liggghts
