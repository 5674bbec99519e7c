#pragma once
// Grade and recovery of a separation (the mineral-processing definitions, e.g. Wills' Mineral
// Processing Technology, 8th ed., Section 1.7): for a product (a set of collection bins) and a
// species s,
//   recovery_s = mass of s in the product / mass of s fed
//   grade_s    = mass of s in the product / mass of all species in the product
// The two products of a two-way separator: the bins on the positive electrode's side (bin centre
// x > 0, where negatively charged particles are pushed) and those on the negative electrode's
// side (x < 0); a bin centred on x = 0 belongs to neither. Particles left on a plate or outside
// the bins are in no product (their masses are reported).
#include "separator/free_fall.h"

#include <string>
#include <vector>

namespace tribo::separator {

enum class Side { positive_electrode, negative_electrode };

struct SpeciesSplit {
    double fed_kg = 0.0;
    std::vector<double> bin_kg;  // per bin
    double positive_plate_kg = 0.0, negative_plate_kg = 0.0, outside_kg = 0.0;
    double product_kg(Side side, const std::vector<double>& edges_m) const;
};

// Mass per species and bin: particle k of species species[k] (0 .. n_species-1), mass mass_kg[k],
// landed at landings[k].
std::vector<SpeciesSplit> split_by_species(int n_species, const std::vector<int>& species, const std::vector<double>& mass_kg,
                                           const std::vector<Landing>& landings, const std::vector<double>& edges_m);

// recovery of species s in the product of `side` (NaN if none of s was fed), and the product's
// grade in s (NaN for an empty product).
double recovery(const std::vector<SpeciesSplit>& split, int s, Side side, const std::vector<double>& edges_m);
double grade(const std::vector<SpeciesSplit>& split, int s, Side side, const std::vector<double>& edges_m);

}  // namespace tribo::separator
