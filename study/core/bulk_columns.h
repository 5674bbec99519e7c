#pragma once
// The columns of the DEM's bulk charge at the exit per parameter set (min, avg, max) beside the
// experiment of Tables 8-9, as tribo dem --all, the bare tube and the report's comparison write
// them: CSV in C with 7 significant digits, text with 4 (3 for the CI).
#include "io/table.h"

#include <array>
#include <vector>

namespace tribo::study {

inline std::vector<io::Column> bulk_columns() {
    const io::Format e6 = io::spec_format("{:.6e}");
    return {io::Column("dem_min_C", "DEM min [C]", e6, io::sci_format(3)),
            io::Column("dem_avg_C", "DEM avg [C]", e6, io::sci_format(3)),
            io::Column("dem_max_C", "DEM max [C]", e6, io::sci_format(3)),
            io::Column("experiment_C", "experiment [C]", e6, io::sci_format(3)),
            io::Column("experiment_ci95_C", "+- 95% CI [C]", e6, io::sci_format(2))};
}

// The cells of bulk_columns(): an experiment without a published number is "not published" and
// "-" in text, empty in CSV.
inline std::vector<io::Cell> bulk_cells(const std::array<double, 3>& dem_C, bool has_experiment, double experiment_C,
                                        double ci95_C) {
    return {dem_C[0], dem_C[1], dem_C[2], has_experiment ? io::Cell(experiment_C) : io::differ("not published", io::Cell()),
            has_experiment ? io::Cell(ci95_C) : io::differ("-", io::Cell())};
}

}  // namespace tribo::study
