#include "study/calibration/area_consistent_kappa_case.h"

#include "input/csv_formats.h"
#include "model/input_error.h"
#include "study/calibration/area_consistent_kappa_tables.h"

#include <fmt/format.h>

#include <cmath>

namespace tribo::study {

model::DemCase with_pp_area_ratios(model::DemCase c, const input::MaterialLibrary& lib) {
    c.charging.pp_self_area_ratio.clear();
    if (!c.charging.enabled || c.charging.pp_kappa != "area_consistent") return c;
    const std::vector<SpeciesRow> rows = species_rows(input::load_species_parameters(c.charging.species_parameters));
    const verify::ApparatusSettings apparatus;  // the documented PP impact, as tribo calibrate's default
    for (const model::SpeciesSpec& s : c.species) {
        const SpeciesRow* row = nullptr;
        for (const SpeciesRow& r : rows)
            if (r.material == s.material && std::abs(r.radius_m - s.radius_m) <= 1e-12) row = &r;
        if (!row)
            throw InputError(c.charging.species_parameters, "material/radius_mm", fmt::format("{}/{}", s.material, s.radius_m * 1e3),
                             "no row for species " + s.name + ": its area ratio is unknown (needed by " + c.path + ")");
        c.charging.pp_self_area_ratio[s.name] = self_areas(lib, *row, apparatus).self_ratio;
    }
    return c;
}

}  // namespace tribo::study
