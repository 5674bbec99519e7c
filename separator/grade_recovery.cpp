#include "separator/grade_recovery.h"

#include <cmath>
#include <limits>
#include <stdexcept>

namespace tribo::separator {

namespace {

bool on_side(Side side, const std::vector<double>& edges_m, std::size_t bin) {
    const double centre = 0.5 * (edges_m[bin] + edges_m[bin + 1]);
    return side == Side::positive_electrode ? centre > 0.0 : centre < 0.0;
}

}  // namespace

double SpeciesSplit::product_kg(Side side, const std::vector<double>& edges_m) const {
    double m = 0.0;
    for (std::size_t b = 0; b < bin_kg.size(); ++b)
        if (on_side(side, edges_m, b)) m += bin_kg[b];
    return m;
}

std::vector<SpeciesSplit> split_by_species(int n_species, const std::vector<int>& species, const std::vector<double>& mass_kg,
                                           const std::vector<Landing>& landings, const std::vector<double>& edges_m) {
    if (species.size() != mass_kg.size() || species.size() != landings.size() || edges_m.size() < 2)
        throw std::invalid_argument("split_by_species: one species, mass and landing per particle, and two bin edges at least");
    std::vector<SpeciesSplit> out(static_cast<std::size_t>(n_species));
    for (auto& s : out) s.bin_kg.assign(edges_m.size() - 1, 0.0);
    for (std::size_t k = 0; k < species.size(); ++k) {
        SpeciesSplit& s = out.at(static_cast<std::size_t>(species[k]));
        const Landing& l = landings[k];
        s.fed_kg += mass_kg[k];
        switch (l.where) {
            case Landing::Where::bin: s.bin_kg.at(static_cast<std::size_t>(l.bin)) += mass_kg[k]; break;
            case Landing::Where::positive_plate: s.positive_plate_kg += mass_kg[k]; break;
            case Landing::Where::negative_plate: s.negative_plate_kg += mass_kg[k]; break;
            case Landing::Where::outside_bins: s.outside_kg += mass_kg[k]; break;
        }
    }
    return out;
}

double recovery(const std::vector<SpeciesSplit>& split, int s, Side side, const std::vector<double>& edges_m) {
    const SpeciesSplit& x = split.at(static_cast<std::size_t>(s));
    return x.fed_kg > 0.0 ? x.product_kg(side, edges_m) / x.fed_kg : std::numeric_limits<double>::quiet_NaN();
}

double grade(const std::vector<SpeciesSplit>& split, int s, Side side, const std::vector<double>& edges_m) {
    double all = 0.0;
    for (const auto& x : split) all += x.product_kg(side, edges_m);
    return all > 0.0 ? split.at(static_cast<std::size_t>(s)).product_kg(side, edges_m) / all
                     : std::numeric_limits<double>::quiet_NaN();
}

}  // namespace tribo::separator
