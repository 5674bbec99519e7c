#pragma once
// The reduced model's inputs read from a DEM result folder (tribo dem --out DIR, or the shipped
// cases/dem-results/): residence times and feed order from particles.csv, the wall and particle
// event rates per second of residence in bins of time since entry from contact_stats.csv, and
// the distribution of dA per event from dA_distribution.csv, per species and partner. Each file is
// read and checked by reduced/dem_files.h: missing or malformed files are InputErrors naming the
// file, the row and column, and the cell.
#include "model/dem_case.h"
#include "reduced/population.h"

#include <string>

namespace tribo::reduced {

struct DemBulk {
    std::vector<std::string> channels;  // from the q_exit_<channel>_C columns
    std::vector<double> bulk_exit_C;    // sum over the particles that left
    // The bulk charge of a parameter set by name; NaN if the run did not carry it.
    double of(const std::string& channel) const;
};

// Position of `name` in `names`, or -1.
int channel_index(const std::vector<std::string>& names, const std::string& name);
// True when the names are exactly min, avg, max in that order (the paper's corners).
bool are_corners(const std::vector<std::string>& names);

PopulationInput read_dem_statistics(const std::string& dir, const model::DemCase& c);
// From particles.csv, checked against the case's species like read_dem_statistics.
DemBulk read_dem_bulk(const std::string& dir, const model::DemCase& c);

}  // namespace tribo::reduced
