#pragma once
// The files of a DEM result folder that the reduced model reads, each loaded and checked once:
// every number finite and in its physical range, the cells that go together consistent, and at
// least the rows a run always writes. Refusals are InputErrors naming the file, "row R (line L),
// COLUMN" and the cell (input/csv_table.h).
#include "input/csv_table.h"
#include "model/contact_statistics.h"
#include "model/dem_case.h"

#include <string>

namespace tribo::reduced {

// particles.csv (dem/records/run_summary.cpp): one row at least; species of the case;
// t_insert_s >= 0; t_exit_s and residence_s both empty (still inside) or both set, with
// t_exit_s >= t_insert_s and residence_s > 0; counts whole and >= 0; dA_*_m2 and
// max_impact_speed_m_s >= 0; q_exit_*_C finite or empty.
input::CsvTable load_particles(const std::string& path, const model::DemCase& c);

// contact_stats.csv (dem/records/contact_stats.cpp): species of the case, partner "wall" or a
// species; t_since_entry_lo_s >= 0; t_since_entry_hi_s > t_since_entry_lo_s, or "inf" on the
// all-times row (lo = 0); exposure_particle_s >= 0; events whole and >= 0; rate_per_s >= 0,
// empty only with no exposure; dA_*_m2 >= 0 or empty. At least one rate row (a bin of time since
// entry) for every species of the case; the bins of one width, following each other from 0 in each
// group.
model::ContactStatistics load_contact_stats(const std::string& path, const model::DemCase& c);

// dA_distribution.csv (dem/records/contact_stats.cpp): species of the case, partner "wall" or a
// species; events whole and >= 0; level in [0, 1]; dA_m2 >= 0. May hold no rows (a run without
// events); read_dem_statistics then refuses any rate without a distribution.
input::CsvTable load_dA_distribution(const std::string& path, const model::DemCase& c);

// True on contact_stats.csv's all-times rows (t_since_entry_hi_s = inf).
bool all_times_row(const input::CsvTable& stats, std::size_t row);

// Position of `name` among the case's species; an InputError for that cell otherwise.
int species_of(const input::CsvTable& t, std::size_t row, const std::string& column, const model::DemCase& c);
// -1 for "wall", else as species_of.
int partner_of(const input::CsvTable& t, std::size_t row, const std::string& column, const model::DemCase& c);

}  // namespace tribo::reduced
